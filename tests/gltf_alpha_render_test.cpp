// glTF alpha through the whole renderer: MASK cuts the surface out for camera and shadow rays
// alike (exactly where the texture's alpha is below the cutoff), BLEND converges to the alpha
// mix of the surface and what lies behind it, OPAQUE ignores alpha; the scene JSON's alpha keys
// do the same for a scene material.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "gltf_files.h"
#include "tessera/core/error.h"
#include "tessera/renderer/render/render_job.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using test::ImageSource;
using test::TempDir;
using test::TexturedQuad;

// An 8 x 1 RGBA PNG: white, alpha 0 in the left four texels and 1 in the right four. With a
// clamping sampler, bilinear alpha crosses 0.5 exactly at u = 0.5 (the quad's x = 0).
std::vector<unsigned char> halfAlphaPng(const TempDir& dir) {
  std::vector<unsigned char> rgba;
  for (int i = 0; i < 8; ++i) {
    rgba.insert(rgba.end(), {255, 255, 255, static_cast<unsigned char>(i < 4 ? 0 : 255)});
  }
  const std::string path = dir.file("alpha.png");
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(8, 1, 4, OIIO::TypeDesc::UINT8)));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgba.data()));
  out->close();
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The glTF quad ([-1, 1]^2, z = 0, facing +z, u along +x) with one material (JSON) that may
// use texture 0: the half-alpha image with a clamping sampler.
std::string alphaQuad(const TempDir& dir, const std::string& stem, const std::string& material) {
  TexturedQuad q;
  q.images = {halfAlphaPng(dir)};
  q.samplers = {R"({"wrapS": 33071, "wrapT": 33071})"};
  q.textures = {R"({"source": 0, "sampler": 0})"};
  q.materials = {material};
  return q.write(dir.path(), stem, ImageSource::BufferView);
}

Film renderText(const std::string& json) {
  const SceneDesc desc = parseScene(parseJsonText(json, "test.json"), "test.json", "");
  const Scene scene = buildScene(desc, tex::FilterOptions{});
  RenderStats stats;
  return renderScene(scene, stats);
}

constexpr int kSize = 32;

// The shapes of the head-on view: `quad` (a shape's JSON) in front of a red emitter.
std::string inFrontJson(const std::string& quad, int spp) {
  return R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
               "resolution": [32, 32]},
    "render": {"spp": )" +
         std::to_string(spp) + R"(, "max_depth": 1, "seed": 7},
    "textures": {"leaf": {"type": "image", "file": "@LEAF@", "wrap": "clamp"}},
    "materials": {"red": {"type": "emissive", "emission": [1, 0, 0]},
                  "leaf": {"type": "diffuse", "base_color": "leaf", "emission": [0, 1, 0],
                           "alpha_mode": "mask", "alpha_cutoff": 0.5}},
    "shapes": [)" +
         quad + R"(,
      {"type": "quad", "material": "red",
       "transform": {"position": [0, 0, -1], "rotation_deg": [90, 0, 0], "scale": 10}}]
  })";
}

// The glTF quad seen head-on in front of the red emitter; the quad itself emits green. One
// bounce: a pixel is exactly green where the quad is hit and red where rays pass through it.
Film renderInFront(const TempDir& dir, const std::string& quadFile, int spp) {
  return renderText(
      test::substitute(inFrontJson(R"({"type": "mesh", "file": ")" + quadFile + "\"}", spp), "LEAF",
                       dir.file("alpha.png")));
}

// Pixels well inside the quad's left (world x < 0) or right half, away from its edges and the
// middle columns.
template <class Fn>
void forHalves(Fn&& fn) {
  for (int y = 6; y < kSize - 6; ++y) {
    for (int x = 6; x < kSize - 6; ++x) {
      if (x == kSize / 2 - 1 || x == kSize / 2) continue;
      fn(x, y, x < kSize / 2);
    }
  }
}

constexpr const char* kMaterialStart =
    R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0,
        "baseColorTexture": {"index": 0}}, "emissiveFactor": [0, 1, 0])";

TEST(GltfAlpha, MaskCutsOutExactlyTheTransparentHalfForCameraRays) {
  TempDir dir;
  const Film film = renderInFront(
      dir, alphaQuad(dir, "mask", std::string(kMaterialStart) + R"(, "alphaMode": "MASK"})"), 4);
  forHalves([&](int x, int y, bool left) {
    const glm::vec3 c = film.beauty[film.index(x, y)];
    EXPECT_NEAR(c.r, left ? 1.0f : 0.0f, 1e-5f) << x << "," << y;
    EXPECT_NEAR(c.g, left ? 0.0f : 1.0f, 1e-5f) << x << "," << y;
  });
}

TEST(GltfAlpha, OpaqueIgnoresAlpha) {
  TempDir dir;
  const Film film = renderInFront(
      dir, alphaQuad(dir, "opaque", std::string(kMaterialStart) + R"(, "alphaMode": "OPAQUE"})"),
      4);
  forHalves([&](int x, int y, bool) {
    const glm::vec3 c = film.beauty[film.index(x, y)];
    EXPECT_NEAR(c.r, 0.0f, 1e-5f) << x << "," << y;
    EXPECT_NEAR(c.g, 1.0f, 1e-5f) << x << "," << y;
  });
}

// BLEND with alpha 0.25 (the factor's alpha, no texture): each sample sees the green quad with
// probability 0.25 and the red emitter behind it otherwise, so the interior pixels' green mean
// is 0.25 and red 0.75, within 4 standard errors of the mean as the pixels' own spread gives it
// (each pixel is an independent estimate of the same value).
TEST(GltfAlpha, BlendConvergesToTheAlphaMix) {
  TempDir dir;
  const std::string file = alphaQuad(dir, "blend", R"({"pbrMetallicRoughness":
      {"baseColorFactor": [0, 0, 0, 0.25], "metallicFactor": 0},
      "emissiveFactor": [0, 1, 0], "alphaMode": "BLEND"})");
  constexpr int kSpp = 16;
  const Film film = renderInFront(dir, file, kSpp);
  for (int channel : {0, 1}) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    forHalves([&](int x, int y, bool) {
      const double v = film.beauty[film.index(x, y)][channel];
      sum += v;
      sum2 += v * v;
      ++n;
    });
    const double mean = sum / n;
    const double variance = (sum2 - n * mean * mean) / (n - 1);
    const double standardError = std::sqrt(variance / n);
    const double expected = channel == 0 ? 0.75 : 0.25;
    EXPECT_NEAR(mean, expected, 4.0 * standardError) << "channel " << channel;
    // Stochastic, not a fixed blend: the pixels spread as means of kSpp Bernoulli(0.25)
    // samples do, variance 0.25 * 0.75 / kSpp (within +-50 %: the samples are independent).
    const double bernoulli = 0.25 * 0.75 / kSpp;
    EXPECT_NEAR(variance, bernoulli, 0.5 * bernoulli) << "channel " << channel;
  }
}

// The floor under the quad, held horizontally at height 1, lit straight from above by a light
// of irradiance pi: the floor (albedo 0.8) is 0.8 where lit, 0 in shadow. Camera rays all go
// downwards and never meet the quad.
Film renderShadow(const std::string& quadFile) {
  return renderText(R"({
    "camera": {"position": [0, 0.8, 3.5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 20,
               "resolution": [32, 32]},
    "render": {"spp": 2, "max_depth": 1, "seed": 3},
    "materials": {"floor": {"type": "diffuse", "base_color": [0.8, 0.8, 0.8]}},
    "shapes": [
      {"type": "quad", "material": "floor", "transform": {"scale": 60}},
      {"type": "mesh", "file": ")" +
                    quadFile + R"(",
       "transform": {"position": [0, 1, 0], "rotation_deg": [-90, 0, 0]}}],
    "lights": [{"type": "directional", "direction": [0, -1, 0],
                "irradiance": [3.14159265, 3.14159265, 3.14159265]}]
  })");
}

TEST(GltfAlpha, MaskCutsTheShadowOutToo) {
  TempDir dir;
  const std::string material = R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
                                   "alphaMode": )";
  const Film mask = renderShadow(alphaQuad(dir, "mask", material + R"("MASK"})"));
  const Film opaque = renderShadow(alphaQuad(dir, "opaque", material + R"("OPAQUE"})"));
  int shadowLeft = 0, shadowRight = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (x == kSize / 2 - 1 || x == kSize / 2) continue;
      const std::size_t i = mask.index(x, y);
      const float m = mask.beauty[i].g, o = opaque.beauty[i].g;
      const bool opaqueShadow = o < 0.4f;
      if (x < kSize / 2) {
        shadowLeft += opaqueShadow;
        EXPECT_NEAR(m, 0.8f, 1e-4f) << "left half lit " << x << "," << y;
      } else {
        shadowRight += opaqueShadow;
        EXPECT_NEAR(m, o, 1e-5f) << "right half as opaque " << x << "," << y;
      }
    }
  }
  EXPECT_GT(shadowRight, 40);               // the opaque half's shadow is there
  EXPECT_NEAR(shadowLeft, shadowRight, 8);  // the opaque quad shadows both halves alike
}

// The scene JSON's alpha keys on a scene material: the alpha of a masked material's base
// colour texture by default.
TEST(GltfAlpha, SceneMaterialAlphaKeys) {
  TempDir dir;
  const std::string quad = alphaQuad(dir, "plain", R"({"name": "unused"})");
  const std::string json = test::substitute(
      inFrontJson(R"({"type": "mesh", "file": ")" + quad + R"(", "material": "leaf"})", 4), "LEAF",
      dir.file("alpha.png"));
  const SceneDesc desc = parseScene(parseJsonText(json, "test.json"), "test.json", "");
  const Material* leaf = nullptr;
  for (const Material& m : desc.materials) leaf = m.name == "leaf" ? &m : leaf;
  ASSERT_NE(leaf, nullptr);
  EXPECT_EQ(leaf->alpha.mode, AlphaMode::Mask);
  EXPECT_EQ(leaf->alpha.alpha.channel, 3);
  EXPECT_EQ(leaf->alpha.alpha.texture.name, "leaf");
  const Scene scene = buildScene(desc, tex::FilterOptions{});
  RenderStats stats;
  const Film film = renderScene(scene, stats);
  forHalves([&](int x, int y, bool left) {
    const glm::vec3 c = film.beauty[film.index(x, y)];
    EXPECT_NEAR(c.r, left ? 1.0f : 0.0f, 1e-5f) << x << "," << y;
    EXPECT_NEAR(c.g, left ? 0.0f : 1.0f, 1e-5f) << x << "," << y;
  });
}

TEST(GltfAlpha, BadAlphaKeysNameTheirJsonPath) {
  for (const char* material :
       {R"({"alpha_mode": "cutout"})", R"({"alpha_cutoff": 1.5})", R"({"alpha": 2})"}) {
    const std::string json = R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]},
                                 "materials": {"m": )" +
                             std::string(material) + "}}";
    try {
      parseScene(parseJsonText(json, "test.json"), "test.json", "");
      ADD_FAILURE() << "expected an InputError for " << material;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("materials.m.alpha"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tessera
