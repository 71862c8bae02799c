// The AOV table, a material's texture slots and the layer-mask sources (label: unit): the
// table's layout and names, the parser checking output.aovs and mask types against them, the
// level-of-detail AOVs seeing every texture slot, and mask chains that copy with a material.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

SceneDesc parse(const std::string& text) {
  return parseScene(parseJsonText(text, "s.json"), "s.json", ".");
}

std::string parseError(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AovTable, OffsetsFollowTheRowsAndNameEveryChannel) {
  int offset = 0;
  for (const AovInfo& a : kAovs) {
    EXPECT_EQ(a.offset, offset) << a.name;
    offset += a.floats;
  }
  EXPECT_EQ(kAovFloats, offset);
  EXPECT_EQ(aovInfo(Aov::Mask).floats, mat::kMaxLayers);
  EXPECT_EQ(exrChannel(aovInfo(Aov::Albedo), 2), "albedo.B");
  EXPECT_EQ(exrChannel(aovInfo(Aov::Normal), 0), "normal.X");
  EXPECT_EQ(exrChannel(aovInfo(Aov::Depth), 0), "depth.Z");
  EXPECT_EQ(exrChannel(aovInfo(Aov::Mask), 4), "mask.layer4");
  EXPECT_EQ(exrChannel(aovInfo(Aov::MipLevel), 0), "mip_level.Y");
  EXPECT_EQ(findAov("ao"), &aovInfo(Aov::AmbientOcclusion));
  EXPECT_EQ(findAov("beauty"), nullptr);
  EXPECT_EQ(outputLayerNames(),
            (std::vector<std::string>{"beauty", "albedo", "normal", "depth", "mask", "ao", "cavity",
                                      "mip_level", "anisotropy", "occlusion", "decal"}));
}

TEST(AovTable, TheParserAcceptsAndListsTheTablesNames) {
  const char* camera = R"("camera": {"position": [0, 1, 4], "look_at": [0, 0, 0]})";
  const SceneDesc d = parse(std::string("{") + camera +
                            R"(, "output": {"aovs": ["mask", "beauty", "anisotropy", "mask"]}})");
  EXPECT_EQ(d.output.aovs, (std::vector<std::string>{"mask", "beauty", "anisotropy"}));
  const std::string message =
      parseError(std::string("{") + camera + R"(, "output": {"aovs": ["motion"]}})");
  for (const std::string& name : outputLayerNames())
    EXPECT_NE(message.find(name), std::string::npos) << message;
}

// A grazing textured plane: its far part takes coarse MIP levels.
std::string texturedPlane(const std::string& slot) {
  return R"({
    "camera": {"position": [0, 0.3, 2], "look_at": [0, 0, -4], "fov_y": 50, "resolution": [32, 24]},
    "render": {"spp": 1, "seed": 1},
    "textures": {"c": {"type": "checker", "checks": 64}},
    "materials": {"m": {"type": "principled", )" +
         slot + R"(: "c"}},
    "shapes": [{"type": "quad", "material": "m", "transform": {"scale": 40}}],
    "lights": [{"type": "environment", "radiance": 1}]
  })";
}

float maxOf(std::span<const float> plane) {
  return *std::max_element(plane.begin(), plane.end());
}

TEST(TextureSlots, LevelOfDetailAovsSeeEverySlot) {
  const Film reference = test::renderJson(texturedPlane("\"base_color\""));
  ASSERT_GT(maxOf(reference.plane(Aov::MipLevel)), 1.0f);
  for (const char* slot : {"\"metallic\"", "\"specular\"", "\"roughness\""}) {
    const Film film = test::renderJson(texturedPlane(slot));
    EXPECT_GT(maxOf(film.plane(Aov::MipLevel)), 1.0f) << slot;
    EXPECT_GT(maxOf(film.plane(Aov::Anisotropy)), 1.0f) << slot;
    const auto a = film.plane(Aov::MipLevel), b = reference.plane(Aov::MipLevel);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin())) << slot;  // the same footprints
  }
}

TEST(TextureSlots, OrderIsBaseRoughnessMetallicSpecularMapsThenTheMaskChain) {
  const SceneDesc d = parse(R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0]},
    "textures": {"a": {"type": "checker"}, "b": {"type": "checker"}, "c": {"type": "checker"},
                 "d": {"type": "checker"}, "e": {"type": "checker"}, "f": {"type": "checker"},
                 "g": {"type": "checker"}, "h": {"type": "checker"}, "i": {"type": "checker"},
                 "j": {"type": "checker"}, "k": {"type": "checker"}},
    "materials": {"m": {"type": "layered", "emission_texture": "a", "occlusion": "b",
                        "parallax": {"texture": "c"}, "layers": [
      {"type": "diffuse"},
      {"base_color": "a", "roughness": "b", "metallic": "c", "specular": "d", "normal_map": "e",
       "bump_map": {"texture": "f"}, "specular_tint": "i", "clearcoat": "j",
       "clearcoat_roughness": "k",
       "mask": {"type": "texture", "texture": "g", "multiply": {"type": "cavity",
                "multiply": {"type": "texture", "texture": "h"}}}}]}}
  })");
  const Material& m = d.materials.at(0);
  std::string order;
  forEachTexture(m, [&](const TextureRef& r) { order += r.present() ? r.name : "-"; });
  // Per layer: base, roughness, metallic, specular, normal, bump, specular tint, transmission
  // (glTF only), clear coat, clear-coat roughness, then the mask chain; then the material's
  // alpha (absent here), emission, occlusion and parallax textures, then the layers' own
  // parallax heights (none here).
  EXPECT_EQ(order, "----------abcdefi-jkgh-abc--");
  EXPECT_TRUE(m.usesTextures);
  EXPECT_TRUE(m.usesCurvature);  // the cavity mask, second in the chain
}

TEST(MaskSources, UnknownTypeListsEverySource) {
  const std::string message = parseError(R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0]},
    "materials": {"m": {"type": "layered", "layers": [
      {"type": "diffuse"}, {"type": "diffuse", "mask": {"type": "dirt"}}]}}
  })");
  for (const char* type :
       {"constant", "texture", "vertex_color", "ao", "cavity", "curvature", "normal"})
    EXPECT_NE(message.find(type), std::string::npos) << message;
}

TEST(MaskSources, AChainCopiesWithItsMaterial) {
  const SceneDesc d = parse(R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0]},
    "textures": {"t": {"type": "checker"}},
    "materials": {"m": {"type": "layered", "layers": [{"type": "diffuse"}, {"type": "diffuse",
      "mask": {"type": "normal", "direction": [0, 2, 0],
               "multiply": {"type": "texture", "texture": "t", "channel": "g"}}}]}}
  })");
  const Material& declared = d.materials.at(0);
  Material copy = declared;
  forEachTexture(copy, [](TextureRef& r) { r.index = 7; });
  const MaskInput& mask = declared.layers[1].mask;
  ASSERT_TRUE(mask.multiply);
  const auto* texture = std::get_if<TextureMask>(&(*mask.multiply).source);
  ASSERT_NE(texture, nullptr);
  EXPECT_EQ(texture->texture.index, -1);
  EXPECT_EQ(texture->channel, 1);
  EXPECT_EQ(std::get<NormalDirectionMask>(mask.source).direction, glm::vec3(0, 1, 0));
}

}  // namespace
}  // namespace tessera
