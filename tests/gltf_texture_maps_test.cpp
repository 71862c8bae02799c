// glTF texture inputs through the whole renderer: a texture on TEXCOORD_1 (and a scene
// material's "uv_set": 1) renders exactly as the same texture on TEXCOORD_0;
// KHR_texture_transform's rotation equals a pre-rotated image, its offset and scale equal
// re-mapped UVs, and its scale reaches the filter's footprint (MIP level); the occlusion map is
// an AOV that leaves the beauty alone, and the input of `ao` masks.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_files.h"
#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_images.h"
#include "test_support.h"

namespace tessera {
namespace {

using test::ImageSource;
using test::TempDir;
using test::TexturedQuad;

constexpr int kPatternSize = 8;

// An 8 x 8 image of distinct colours.
std::array<unsigned char, 3> patternTexel(int x, int y) {
  return {static_cast<unsigned char>(x * 30 + 10), static_cast<unsigned char>(y * 30 + 10),
          static_cast<unsigned char>(((x * 5 + y * 3) % 8) * 30 + 10)};
}

// The camera looks straight at the glTF quad (filling most of the frame), lit by a point
// light; `extra` adds scene keys (textures, materials) and `shapeMaterial` overrides the
// file's materials.
std::string sceneJson(const std::string& meshFile, int resolution = 16,
                      const std::string& extra = "", const std::string& shapeMaterial = "") {
  return R"({
    "camera": {"type": "perspective", "position": [0, 0, 3], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov_y": 45, "resolution": [)" +
         std::to_string(resolution) + ", " + std::to_string(resolution) + R"(]},
    "render": {"spp": 4, "max_depth": 3, "seed": 1},)" +
         extra + R"(
    "shapes": [{"type": "mesh", "file": ")" +
         meshFile + "\"" +
         (shapeMaterial.empty() ? "" : R"(, "material": ")" + shapeMaterial + "\"") + R"(}],
    "lights": [{"type": "point", "position": [0.5, 0.5, 1.5], "intensity": [4, 4, 4]}]
  })";
}

Film renderQuad(const TexturedQuad& q, const TempDir& dir, const std::string& stem,
                int resolution = 16) {
  return test::renderJson(
      sceneJson(q.write(dir.path(), stem, ImageSource::BufferView), resolution));
}

// The quad rendered with the exact EWA filter, continuous in the footprint (the default
// weight-map filter reads a tabulated weight, which a last-bit change of the footprint may
// move to the next table cell).
Film renderQuadExactEwa(const TexturedQuad& q, const TempDir& dir, const std::string& stem) {
  const std::string json = sceneJson(q.write(dir.path(), stem, ImageSource::BufferView));
  const SceneDesc desc = parseScene(parseJsonText(json, "test.json"), "test.json", "");
  tex::FilterOptions filter;
  filter.mode = tex::FilterMode::Ewa;
  const Scene scene = buildScene(desc, filter);
  RenderStats stats;
  return renderScene(scene, stats);
}

// The largest per-channel difference of two beauty images, relative to the largest value.
double maxRelativeDifference(const Film& a, const Film& b) {
  double diff = 0.0, peak = 0.0;
  for (size_t i = 0; i < a.beauty.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      diff = std::max(diff, static_cast<double>(std::abs(a.beauty[i][c] - b.beauty[i][c])));
      peak = std::max(peak, static_cast<double>(a.beauty[i][c]));
    }
  }
  return peak > 0.0 ? diff / peak : diff;
}

TexturedQuad patternQuad(const TempDir& dir, const std::string& baseColorTexture) {
  TexturedQuad q;
  q.images = {test::makePng(dir, kPatternSize, patternTexel)};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": )" + baseColorTexture +
                 R"(, "metallicFactor": 0, "roughnessFactor": 0.6}})"};
  return q;
}

TEST(GltfTextureMaps, SecondUvSetRendersLikeTheFirst) {
  TempDir dir;
  const TexturedQuad first = patternQuad(dir, R"({"index": 0})");
  TexturedQuad second = patternQuad(dir, R"({"index": 0, "texCoord": 1})");
  second.uv1 = first.uv0;
  second.uv0 = {0.3f, 0.7f, 0.3f, 0.7f, 0.3f, 0.7f, 0.3f, 0.7f};  // one texel everywhere
  const Film reference = renderQuad(first, dir, "first");
  EXPECT_EQ(renderQuad(second, dir, "second").beauty, reference.beauty);

  // A scene material names the UV set of its texture input the same way.
  const std::string png = dir.file("pattern.png");
  {
    const auto bytes = test::makePng(dir, kPatternSize, patternTexel);
    std::ofstream(png, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  const auto withSceneMaterial = [&](const std::string& file, int uvSet) {
    const std::string extra = R"(
      "textures": {"pattern": {"file": ")" +
                              png + R"("}},
      "materials": {"m": {"type": "principled", "roughness": 0.6,
                          "base_color": {"texture": "pattern", "uv_set": )" +
                              std::to_string(uvSet) + "}}},";
    return test::renderJson(sceneJson(file, 16, extra, "m"));
  };
  const Film sceneSet0 =
      withSceneMaterial(first.write(dir.path(), "first", ImageSource::BufferView), 0);
  const Film sceneSet1 =
      withSceneMaterial(second.write(dir.path(), "second", ImageSource::BufferView), 1);
  EXPECT_EQ(sceneSet1.beauty, sceneSet0.beauty);
  EXPECT_NE(withSceneMaterial(dir.file("second.glb"), 0).beauty, sceneSet0.beauty);
}

TEST(GltfTextureMaps, TransformRotationEqualsThePreRotatedImage) {
  TempDir dir;
  // KHR_texture_transform rotation r = 90 degrees with offset (0, 1) reads the image at
  // (v, 1 - u): texel (x, y) of what the quad shows is texel (y, n - 1 - x) of the image.
  TexturedQuad rotated = patternQuad(dir, R"({"index": 0, "extensions": {"KHR_texture_transform":
      {"rotation": 1.5707963267948966, "offset": [0, 1]}}})");
  TexturedQuad preRotated = patternQuad(dir, R"({"index": 0})");
  preRotated.images = {test::makePng(
      dir, kPatternSize, [](int x, int y) { return patternTexel(y, kPatternSize - 1 - x); })};
  const Film a = renderQuadExactEwa(rotated, dir, "rotated");
  const Film b = renderQuadExactEwa(preRotated, dir, "prerotated");
  // Equal but for the rounding of cos(pi/2) and of the transformed footprint.
  EXPECT_LT(maxRelativeDifference(a, b), 1e-5);

  // The other direction of rotation (offset (1, 0) keeps it in the unit square) is another
  // image: the test tells the two apart.
  TexturedQuad clockwise = patternQuad(dir, R"({"index": 0, "extensions": {"KHR_texture_transform":
      {"rotation": -1.5707963267948966, "offset": [1, 0]}}})");
  EXPECT_GT(maxRelativeDifference(renderQuadExactEwa(clockwise, dir, "clockwise"), b), 0.1);
}

TEST(GltfTextureMaps, TransformOffsetAndScaleEqualRemappedUvs) {
  TempDir dir;
  TexturedQuad transformed =
      patternQuad(dir, R"({"index": 0, "extensions": {"KHR_texture_transform":
      {"offset": [0.25, -0.125], "scale": [2, 0.5]}}})");
  TexturedQuad remapped = patternQuad(dir, R"({"index": 0})");
  for (size_t i = 0; i < remapped.uv0.size(); i += 2) {
    remapped.uv0[i] = 2.0f * remapped.uv0[i] + 0.25f;
    remapped.uv0[i + 1] = 0.5f * remapped.uv0[i + 1] - 0.125f;
  }
  EXPECT_LT(maxRelativeDifference(renderQuadExactEwa(transformed, dir, "transformed"),
                                  renderQuadExactEwa(remapped, dir, "remapped")),
            1e-5);
}

TEST(GltfTextureMaps, TransformScaleWidensTheFootprint) {
  TempDir dir;
  // A 256 x 256 texture seen at 16 x 16 pixels is minified (about 10 texels per pixel
  // footprint: MIP level 3 of 0..8); scaling the UVs by 4 makes each footprint 4 times wider
  // in both directions: two MIP levels up.
  const auto big = test::makePng(dir, 256, [](int x, int y) {
    return std::array<unsigned char, 3>{static_cast<unsigned char>(x),
                                        static_cast<unsigned char>(y), 128};
  });
  TexturedQuad plain = patternQuad(dir, R"({"index": 0})");
  plain.images = {big};
  TexturedQuad scaled = patternQuad(dir, R"({"index": 0, "extensions": {"KHR_texture_transform":
      {"scale": [4, 4]}}})");
  scaled.images = {big};
  const Film a = renderQuad(plain, dir, "plain"), b = renderQuad(scaled, dir, "scaled");
  const auto mipA = a.plane(Aov::MipLevel), mipB = b.plane(Aov::MipLevel);
  // Pixels inside the quad's image (every sample on the quad).
  for (int y = 3; y < 13; ++y) {
    for (int x = 3; x < 13; ++x) {
      const size_t i = a.index(x, y);
      ASSERT_GT(mipA[i], 2.0f) << x << ", " << y;
      EXPECT_NEAR(mipB[i] - mipA[i], 2.0f, 1e-3f) << x << ", " << y;
    }
  }
}

// A quad with a pattern base colour and, optionally, an occlusion map of one grey level.
TexturedQuad occludedQuad(const TempDir& dir, bool withOcclusion) {
  TexturedQuad q = patternQuad(dir, R"({"index": 0})");
  q.images.push_back(test::makePng(dir, 4, [](int, int) {
    return std::array<unsigned char, 3>{64, 200, 200};
  }));
  q.textures.push_back(R"({"source": 1})");
  if (withOcclusion) {
    q.materials = {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
        "metallicFactor": 0, "roughnessFactor": 0.6},
        "occlusionTexture": {"index": 1, "strength": 0.5}})"};
  }
  return q;
}

TEST(GltfTextureMaps, OcclusionIsAnAovAndLeavesTheBeauty) {
  TempDir dir;
  const Film with = renderQuad(occludedQuad(dir, true), dir, "occluded");
  const Film without = renderQuad(occludedQuad(dir, false), dir, "plain");
  EXPECT_EQ(with.beauty, without.beauty);  // a path tracer computes its own occlusion
  const size_t centre = with.index(8, 8);
  ASSERT_GT(with.plane(Aov::Depth)[centre], 0.0f);
  // 1 + strength (R - 1), R linear (not sRGB-decoded).
  EXPECT_NEAR(with.plane(Aov::Occlusion)[centre], 1.0f + 0.5f * (64.0f / 255.0f - 1.0f), 1e-5f);
  EXPECT_FLOAT_EQ(without.plane(Aov::Occlusion)[centre], 1.0f);
}

TEST(GltfTextureMaps, AoMaskReadsTheMeshFilesOcclusionMap) {
  TempDir dir;
  // Occlusion 0 on the left half of the image, 1 on the right.
  TexturedQuad q;
  q.images = {test::makePng(dir, 8, [](int x, int) {
    const unsigned char v = x < 4 ? 0 : 255;
    return std::array<unsigned char, 3>{v, v, v};
  })};
  q.textures = {R"({"source": 0})"};
  q.materials = {R"({"occlusionTexture": {"index": 0}})"};
  const std::string file = q.write(dir.path(), "ao", ImageSource::BufferView);
  std::ofstream(dir.file("ao.png"), std::ios::binary)
      .write(reinterpret_cast<const char*>(q.images[0].data()),
             static_cast<std::streamsize>(q.images[0].size()));
  // A scene material overriding the file's: white where unoccluded, black where occluded.
  const auto render = [&](const std::string& mask) {
    const std::string extra = R"(
      "textures": {"baked": {"file": ")" +
                              dir.file("ao.png") + R"(", "color_space": "linear"}},
      "materials": {"dirt": {"type": "layered", "layers": [
        {"type": "diffuse", "base_color": [0, 0, 0]},
        {"type": "diffuse", "base_color": [1, 1, 1], "mask": )" +
                              mask + "}]}},";
    return test::renderJson(sceneJson(file, 16, extra, "dirt"));
  };
  const Film mesh = render(R"({"type": "ao", "source": "mesh"})");
  const size_t left = mesh.index(4, 8), right = mesh.index(11, 8);
  EXPECT_LT(mesh.plane(Aov::AmbientOcclusion)[left], 1e-3f);
  EXPECT_GT(mesh.plane(Aov::AmbientOcclusion)[right], 0.999f);
  EXPECT_LT(test::luminance(mesh.beauty[left]), 1e-4);
  EXPECT_GT(test::luminance(mesh.beauty[right]), 0.05);
  // The same image as a scene texture read by a "texture" ao mask gives the same masks (but
  // for the rounding of 1 + strength (t - 1), applied once more to the file's map).
  const Film texture = render(R"({"type": "ao", "texture": "baked"})");
  for (size_t i = 0; i < mesh.beauty.size(); ++i) {
    EXPECT_NEAR(texture.plane(Aov::AmbientOcclusion)[i], mesh.plane(Aov::AmbientOcclusion)[i],
                1e-6f);
  }
  EXPECT_LT(maxRelativeDifference(texture, mesh), 1e-5);
}

}  // namespace
}  // namespace tessera
