// Texture sets: folders of tiny valid images named as public texture libraries name them are
// recognised exactly as the table below says; ambiguous sets warn naming both files; a scene's
// "texture_set" fills a material's inputs (gloss inverted, the ORM file's channels, the normal
// convention from the name or the override) where the material sets none itself; and
// `tessera texture-set` prints the table.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "tessera/renderer/scene/texture_set.h"
#include "test_support.h"

namespace tessera {
namespace {

using test::TempDir;
using K = TextureMapKind;
using C = NormalConvention;

// A 2 x 2 image of one grey value (the file type from the extension); other names are written
// as text.
void writeFile(const std::string& path, float value = 0.5f) {
  namespace OIIO = OIIO_NAMESPACE;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (!isTextureSetImageExtension(ext)) {
    std::ofstream(path) << "not an image\n";
    return;
  }
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << path;
  const bool floats = ext == ".exr" || ext == ".hdr";
  OIIO::ImageSpec spec(2, 2, 3, floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  const std::vector<float> pixels(12, value);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
  out->close();
}

struct Expected {
  const char* folder;
  const char* file;
  std::optional<K> kind;  // nullopt: unrecognised
  C convention = C::Unnamed;
  int resolution = 0;
};

// The table: file names from Poly Haven, ambientCG, Substance, Quixel Megascans and elsewhere.
const std::vector<Expected> kTable = {
    {"polyhaven", "rock_wall_diff_2k.png", K::BaseColor, C::Unnamed, 2048},
    {"polyhaven", "rock_wall_nor_gl_2k.png", K::Normal, C::OpenGl, 2048},
    {"polyhaven", "rock_wall_nor_dx_2k.png", K::Normal, C::DirectX, 2048},
    {"polyhaven", "rock_wall_rough_2k.png", K::Roughness, C::Unnamed, 2048},
    {"polyhaven", "rock_wall_arm_2k.png", K::Orm, C::Unnamed, 2048},
    {"polyhaven", "rock_wall_disp_2k.png", K::Height, C::Unnamed, 2048},
    {"polyhaven", "rock_wall_ao_2k.jpg", K::Occlusion, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_Color.png", K::BaseColor, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_NormalGL.png", K::Normal, C::OpenGl, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_NormalDX.png", K::Normal, C::DirectX, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_Roughness.png", K::Roughness, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_Displacement.png", K::Height, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_AmbientOcclusion.png", K::Occlusion, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_Metalness.png", K::Metallic, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C_2K-PNG_Opacity.png", K::Opacity, C::Unnamed, 2048},
    {"ambientcg", "Bricks076C.png", std::nullopt},  // the preview
    {"substance", "Panel_BaseColor.png", K::BaseColor},
    {"substance", "Panel_Normal_OpenGL.png", K::Normal, C::OpenGl},
    {"substance", "Panel_Normal_DirectX.png", K::Normal, C::DirectX},
    {"substance", "Panel_Height.png", K::Height},
    {"substance", "Panel_Metallic.png", K::Metallic},
    {"substance", "Panel_Roughness.png", K::Roughness},
    {"substance", "Panel_Emissive.png", K::Emission},
    {"substance", "Panel_OcclusionRoughnessMetallic.png", K::Orm},
    {"substance", "Panel_ORM.png", K::Orm},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Albedo.jpg", K::BaseColor, C::Unnamed, 4096},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Gloss.jpg", K::Gloss, C::Unnamed, 4096},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Bump.jpg", K::Height, C::Unnamed, 4096},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Normal.jpg", K::Normal, C::Unnamed, 4096},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Displacement.exr", K::Height, C::Unnamed, 4096},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_AO.jpg", K::Occlusion, C::Unnamed, 4096},
    // A specular-workflow colour map: no input of a metallic-roughness surface takes it.
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Specular.jpg", std::nullopt},
    {"quixel", "Rock_Mossy_tbdlbe0_4K_Cavity.jpg", std::nullopt},
    {"quixel", "Rock_Mossy_tbdlbe0.json", std::nullopt},
    {"odd", "Wood Floor - Base Color.JPG", K::BaseColor},
    {"odd", "brick.diff.1k.png", K::BaseColor, C::Unnamed, 1024},
    {"odd", "metal-plate-metalness-4K.tif", K::Metallic, C::Unnamed, 4096},
    {"odd", "Fabric_ORM_2048.png", K::Orm, C::Unnamed, 2048},
    {"odd", "fabric_glossiness.tga", K::Gloss},
    {"odd", "fabric_emission.exr", K::Emission},
    {"odd", "fabric_mask.png", K::Opacity},
    {"odd", "fabric-alpha.png", K::Opacity},
    {"odd", "leather_nrm.png", K::Normal},
    {"odd", "leather_height.hdr", K::Height},
    {"odd", "leather_col_var1.png", K::BaseColor},
    {"odd", "Tiles_basecolor.PNG", K::BaseColor},
    {"odd", "tiles_normal_directx.png", K::Normal, C::DirectX},
    {"odd", "TilesNormalGL.png", K::Normal, C::OpenGl},
    {"odd", "notes.txt", std::nullopt},
    {"odd", "preview.jpg", std::nullopt},
};

TEST(TextureSet, RecognisesTheTable) {
  ASSERT_GE(kTable.size(), 30u);
  TempDir dir;
  std::vector<std::string> folders;
  for (const Expected& e : kTable) {
    std::filesystem::create_directories(dir.file(e.folder));
    writeFile(dir.file(e.folder) + "/" + e.file);
    if (std::find(folders.begin(), folders.end(), e.folder) == folders.end())
      folders.push_back(e.folder);
  }
  for (const std::string& folder : folders) {
    const TextureSet set = scanTextureSet(dir.file(folder));
    std::size_t rows = 0;
    for (const Expected& e : kTable) {
      if (folder != e.folder) continue;
      ++rows;
      SCOPED_TRACE(e.file);
      const auto f = std::find_if(set.files.begin(), set.files.end(),
                                  [&](const TextureSetFile& x) { return x.name == e.file; });
      const bool unrecognised =
          std::count(set.unrecognised.begin(), set.unrecognised.end(), std::string(e.file)) == 1;
      if (!e.kind) {
        EXPECT_TRUE(unrecognised);
        EXPECT_EQ(f, set.files.end());
        continue;
      }
      ASSERT_NE(f, set.files.end());
      EXPECT_FALSE(unrecognised);
      EXPECT_EQ(f->id.kind, *e.kind);
      EXPECT_EQ(f->id.convention, e.convention);
      EXPECT_EQ(f->id.resolution, e.resolution);
    }
    EXPECT_EQ(set.files.size() + set.unrecognised.size(), rows) << folder;
  }
}

TEST(TextureSet, CommonNameAndPrefixPaths) {
  EXPECT_EQ(classifyTextureFileName("rock_wall_diff_2k.png")->prefix, "rock_wall");
  EXPECT_EQ(classifyTextureFileName("Wood Floor - Base Color.JPG")->prefix, "Wood Floor");
  EXPECT_EQ(classifyTextureFileName("metal-plate-metalness-4K.tif")->prefix, "metal-plate");
  EXPECT_FALSE(classifyTextureFileName("rock_wall_diff_2k.txt"));
  TempDir dir;
  for (const char* f : {"brick_diff.png", "brick_rough.png", "wood_diff.png", "wood_rough.png"})
    writeFile(dir.file(f));
  // A folder holding two sets warns; a prefix selects one.
  const TextureSet both = scanTextureSet(dir.path());
  ASSERT_EQ(both.warnings.size(), 3u);  // two base colours, two roughness maps, two names
  const TextureSet wood = scanTextureSet(dir.file("Wood"));
  EXPECT_TRUE(wood.warnings.empty());
  EXPECT_EQ(wood.prefix, "wood");
  EXPECT_EQ(wood.map(K::BaseColor)->name, "wood_diff.png");
}

TEST(TextureSet, AmbiguousSetWarnsNamingBoth) {
  TempDir dir;
  for (const char* f : {"stone_albedo_1k.jpg", "stone_albedo_2k.jpg", "stone_albedo_1k.png",
                        "stone_nor_gl.png", "stone_nor_dx.png"})
    writeFile(dir.file(f));
  const TextureSet set = scanTextureSet(dir.path());
  // Lossless first, then the higher resolution: the PNG, although 1k.
  EXPECT_EQ(set.map(K::BaseColor)->name, "stone_albedo_1k.png");
  ASSERT_EQ(set.warnings.size(), 2u);  // GL and DX variants of one normal map do not compete
  for (const std::string& w : set.warnings) {
    EXPECT_NE(w.find("stone_albedo_1k.png"), std::string::npos) << w;
    EXPECT_NE(w.find("base_color"), std::string::npos) << w;
  }
  EXPECT_NE(set.warnings[0].find("stone_albedo_2k.jpg"), std::string::npos);
  EXPECT_NE(set.warnings[1].find("stone_albedo_1k.jpg"), std::string::npos);
  EXPECT_EQ(set.map(K::Normal)->name, "stone_nor_gl.png");
  EXPECT_EQ(scanTextureSet(dir.path(), C::DirectX).map(K::Normal)->name, "stone_nor_dx.png");
}

TEST(TextureSet, NothingRecognisedNamesThePath) {
  TempDir dir;
  writeFile(dir.file("readme.txt"));
  writeFile(dir.file("preview.png"));
  try {
    scanTextureSet(dir.path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.path()), std::string::npos) << e.what();
  }
  EXPECT_THROW(scanTextureSet(dir.file("no-such-folder/x")), InputError);
}

// A scene whose material "m" is `material` (JSON), on a quad; paths relative to `dir`.
Scene sceneWith(const TempDir& dir, const std::string& material) {
  const std::string text = R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0], "resolution": [8, 8]},
    "textures": {"own": {"type": "checker"}},
    "materials": {"m": )" + material +
                           R"(},
    "shapes": [{"type": "quad", "material": "m"}]
  })";
  return buildScene(parseScene(nlohmann::json::parse(text), dir.file("scene.json"), dir.path()),
                    tex::FilterOptions{});
}

float texelAt(const Scene& scene, const TextureRef& r, int channel) {
  tex::Footprint fp;
  fp.u = fp.v = 0.5f;
  return lookupTexture(scene, r, fp, fp)[channel];
}

// The "set" folder: albedo 0.5, gloss 0.2, a DirectX normal map, AO 0.7, opacity, emission, height.
void writeSet(const TempDir& dir) {
  std::filesystem::create_directories(dir.file("set"));
  writeFile(dir.file("set/Rock_Albedo.png"), 0.5f);
  writeFile(dir.file("set/Rock_Gloss.png"), 0.2f);
  writeFile(dir.file("set/Rock_Normal_DirectX.png"));
  writeFile(dir.file("set/Rock_AO.png"), 0.7f);
  writeFile(dir.file("set/Rock_Opacity.png"), 1.0f);
  writeFile(dir.file("set/Rock_Emissive.png"), 0.1f);
  writeFile(dir.file("set/Rock_Height.png"));
}

TEST(TextureSet, FillsTheMaterial) {
  TempDir dir;
  writeSet(dir);
  const Scene scene = sceneWith(dir, R"({"texture_set": "set"})");
  const Material& m = scene.materials.at(0);
  const SurfaceInputs& s = m.layers.at(0);
  EXPECT_EQ(m.kind, MaterialKind::Principled);  // the default type with a set
  EXPECT_EQ(s.baseColor.texture.name, "texture_set:set/Rock_Albedo.png");
  // sRGB: the file's 128/255 decodes to 0.2159; the data maps below stay linear.
  EXPECT_NEAR(texelAt(scene, s.baseColor.texture, 0), 0.2159f, 0.001f);
  // Gloss 0.2 is roughness 0.8.
  ASSERT_TRUE(s.roughness.texture.present());
  EXPECT_TRUE(s.roughness.invert);
  EXPECT_NEAR(texelAt(scene, s.roughness.texture, 0), 0.2f, 0.01f);
  EXPECT_NEAR(s.roughness.value * (1.0f - texelAt(scene, s.roughness.texture, 0)), 0.8f, 0.01f);
  EXPECT_TRUE(s.normalMap.texture.present());
  EXPECT_TRUE(s.normalMap.directX);        // from the name
  EXPECT_FALSE(s.bump.texture.present());  // the normal map is taken; height only if asked
  EXPECT_NEAR(texelAt(scene, m.occlusion.texture, 0), 0.7f, 0.01f);
  EXPECT_EQ(m.alpha.mode, AlphaMode::Mask);
  EXPECT_TRUE(m.alpha.alpha.texture.present());
  EXPECT_EQ(m.emission, glm::vec3(1.0f));
  EXPECT_TRUE(m.emissionTexture.present());
  EXPECT_TRUE(m.usesTextures);
}

TEST(TextureSet, ExplicitKeysWin) {
  TempDir dir;
  writeSet(dir);
  const Scene scene = sceneWith(dir, R"({"texture_set": {"path": "set",
      "normal_convention": "opengl", "height": "bump", "bump_strength": 0.05},
    "base_color": "own", "roughness": 0.3, "alpha_mode": "blend", "emission": [2, 2, 2]})");
  const Material& m = scene.materials.at(0);
  const SurfaceInputs& s = m.layers.at(0);
  EXPECT_EQ(s.baseColor.texture.name, "own");
  EXPECT_FALSE(s.roughness.texture.present());
  EXPECT_FLOAT_EQ(s.roughness.value, 0.3f);
  EXPECT_FALSE(s.normalMap.directX);  // the override
  EXPECT_EQ(s.bump.texture.name, "texture_set:set/Rock_Height.png");
  EXPECT_FLOAT_EQ(s.bump.strength, 0.05f);
  EXPECT_EQ(m.alpha.mode, AlphaMode::Blend);
  EXPECT_EQ(m.emission, glm::vec3(2.0f));
}

TEST(TextureSet, OrmChannelsAndLayers) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("a"));
  std::filesystem::create_directories(dir.file("b"));
  writeFile(dir.file("a/metal_diff_1k.png"), 0.9f);
  writeFile(dir.file("a/metal_arm_1k.png"));
  writeFile(dir.file("b/moss_Color.png"), 0.3f);
  writeFile(dir.file("b/moss_Roughness.png"), 0.6f);
  const Scene one = sceneWith(dir, R"({"texture_set": "a"})");
  const SurfaceInputs& s = one.materials.at(0).layers.at(0);
  EXPECT_EQ(s.roughness.texture.name, "texture_set:a/metal_arm_1k.png");
  EXPECT_EQ(s.roughness.channel, 1);
  EXPECT_EQ(s.metallic.channel, 2);
  EXPECT_EQ(one.materials.at(0).occlusion.channel, 0);
  EXPECT_EQ(one.materials.at(0).occlusion.texture.name, "texture_set:a/metal_arm_1k.png");
  const Scene layered = sceneWith(dir, R"({"type": "layered", "layers": [
      {"texture_set": "a"}, {"texture_set": "b", "mask": {"type": "constant", "value": 0.5}}]})");
  const Material& m = layered.materials.at(0);
  EXPECT_EQ(m.layers.at(0).baseColor.texture.name, "texture_set:a/metal_diff_1k.png");
  EXPECT_EQ(m.layers.at(1).baseColor.texture.name, "texture_set:b/moss_Color.png");
  EXPECT_EQ(m.layers.at(1).roughness.texture.name, "texture_set:b/moss_Roughness.png");
  EXPECT_NEAR(texelAt(layered, m.layers.at(1).roughness.texture, 0), 0.6f, 0.01f);
  EXPECT_FALSE(m.occlusion.texture.present());  // a layer's set fills the layer's inputs only
}

TEST(TextureSet, HeightAsParallaxOnTheMaterialOnly) {
  TempDir dir;
  writeSet(dir);
  const Scene scene = sceneWith(dir, R"({"texture_set": {"path": "set", "height": "parallax",
                                        "parallax_depth": 0.05}})");
  const Material& m = scene.materials.at(0);
  EXPECT_EQ(m.parallax.texture.name, "texture_set:set/Rock_Height.png");
  EXPECT_FLOAT_EQ(m.parallax.depth, 0.05f);
  EXPECT_TRUE(m.parallax.active());
  EXPECT_FALSE(m.layers.at(0).bump.texture.present());
  EXPECT_THROW(sceneWith(dir, R"({"type": "layered", "layers": [
      {"texture_set": {"path": "set", "height": "parallax"}}]})"),
               InputError);
}

TEST(TextureSet, SceneErrorNamesKeyAndPath) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("empty"));
  writeFile(dir.file("empty/readme.txt"));
  try {
    sceneWith(dir, R"({"texture_set": "empty"})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("materials.m.texture_set"), std::string::npos) << what;
    EXPECT_NE(what.find("empty"), std::string::npos) << what;
  }
}

TEST(TextureSet, CommandPrintsTheTable) {
  TempDir dir;
  writeSet(dir);
  writeFile(dir.file("set/Rock_Specular.png"));
  const auto table = test::runTessera({"texture-set", dir.file("set")});
  ASSERT_EQ(table.exitCode, 0) << table.output;
  for (const char* row : {"base_color  Rock_Albedo.png", "gloss       Rock_Gloss.png",
                          "normal      Rock_Normal_DirectX.png", "-           Rock_Specular.png"})
    EXPECT_NE(table.output.find(row), std::string::npos) << row << "\n" << table.output;
  EXPECT_NE(table.output.find("inverted"), std::string::npos);
  const auto json = test::runTessera({"texture-set", dir.file("set"), "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["name"], "Rock");
  EXPECT_EQ(j["maps"].size(), 7u);
  EXPECT_EQ(j["unrecognised"], nlohmann::json::array({"Rock_Specular.png"}));
  EXPECT_EQ(test::runTessera({"texture-set", dir.file("nothing-here/")}).exitCode, 2);
}

}  // namespace
}  // namespace tessera
