// Per-layer parallax heights in layered materials (the traced blend of the layers' heights by
// their masks) and the offset carried to every lookup: the other UV set through the hit
// triangle, the emission texture and the baked occlusion map.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tessera/renderer/render/parallax.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera {
namespace {

std::shared_ptr<const tex::HeightField> field(int w, int h, const std::vector<float>& heights) {
  return std::make_shared<const tex::HeightField>(tex::HeightField::fromHeights(
      w, h, heights.data(), tex::WrapMode::Repeat, tex::WrapMode::Repeat));
}

std::shared_ptr<const tex::HeightField> constant(float h) {
  return field(16, 16, std::vector<float>(256, h));
}

// Heights rising along +u.
std::shared_ptr<const tex::HeightField> ramp() {
  std::vector<float> r(16 * 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) r[y * 16 + x] = 0.2f + 0.04f * x;
  return field(16, 16, r);
}

// One triangle in the z = 0 plane with UV set 0 = (x, y), a point-filtered grey texture per
// entry of `textures` (w x 1 texels, values given), and the hit at barycentrics (0.25, 0.25)
// unless moved.
struct Fixture {
  Scene scene;
  SurfaceHit hit;
  explicit Fixture(const std::vector<std::vector<float>>& textures,
                   const std::vector<glm::vec2>& uvs1 = {}, glm::vec2 b = {0.25f, 0.25f}) {
    Shape shape;
    shape.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    shape.mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
    shape.mesh.uvs1 = uvs1;
    shape.mesh.triangles = {{0, 1, 2}};
    shape.triangleMaterial = {0};
    scene.shapes.push_back(shape);
    tex::TextureDesc desc;
    desc.colorSpace = tex::ColorSpace::Linear;
    tex::FilterOptions point;
    point.mode = tex::FilterMode::Point;
    for (const std::vector<float>& t : textures) {
      const int w = static_cast<int>(t.size());
      scene.textures.push_back({"t", "", tex::Texture::fromPixels(w, 1, 1, t.data(), desc), point});
    }
    RayHit rh;
    rh.shape = 0;
    rh.triangle = 0;
    rh.b1 = b.x;
    rh.b2 = b.y;
    hit = makeSurfaceHit(scene, rh);
  }
  ShadedSurface shade(const Material& m, const glm::vec3& wo) {
    scene.materials = {m};
    const ShadingContext ctx{
        scene, hit, hit.shadingNormal, hit.geometricNormal, nullptr, nullptr, nullptr, {}, wo};
    return shadeSurface(scene.materials[0], ctx);
  }
};

Material twoLayers(std::shared_ptr<const tex::HeightField> bottom,
                   std::shared_ptr<const tex::HeightField> top, MaskSource mask) {
  Material m;
  m.kind = MaterialKind::Layered;
  m.usesTextures = true;
  m.layers.resize(2);
  m.layers[0].parallaxHeight.field = std::move(bottom);
  m.layers[1].parallaxHeight.field = std::move(top);
  m.layers[1].mask.source = std::move(mask);
  m.parallax.depth = 0.1f;
  m.parallax.layered = true;
  return m;
}

Material single(std::shared_ptr<const tex::HeightField> f) {
  Material m;
  m.kind = MaterialKind::Principled;
  m.usesTextures = true;
  m.layers.resize(1);
  m.parallax.depth = 0.1f;
  m.parallax.field = std::move(f);
  return m;
}

const glm::vec3 kOblique = glm::normalize(glm::vec3(1, 0.3f, 1));

// A mask of 0 everywhere traces the bottom layer's field, 1 the top's: the same offset point
// (to 1e-9 texel) and normal as the single-field material, and the same self-shadowing.
TEST(LayeredParallax, AMaskOfZeroOrOneTracesThatLayer) {
  for (float value : {0.0f, 1.0f}) {
    Fixture f({}), g({});  // each keeps its material, which the results point to
    ConstantMask c;
    c.value = value;
    const ShadedSurface a = f.shade(single(value == 0 ? ramp() : constant(0.6f)), kOblique);
    const ShadedSurface b = g.shade(twoLayers(ramp(), constant(0.6f), c), kOblique);
    ASSERT_NE(a.parallax.input, nullptr);
    ASSERT_NE(b.parallax.input, nullptr);
    EXPECT_NEAR(a.parallax.u * 16, b.parallax.u * 16, 1e-9);
    EXPECT_NEAR(a.parallax.v * 16, b.parallax.v * 16, 1e-9);
    EXPECT_NEAR(a.parallax.depth, b.parallax.depth, 1e-9);
    EXPECT_LT(glm::distance(a.normal, b.normal), 1e-6f);
    for (const glm::vec3& light : {glm::vec3(-1, 0, 0.2f), glm::vec3(1, 0, 0.3f)})
      EXPECT_EQ(parallaxShadowed(a.parallax, glm::normalize(light)),
                parallaxShadowed(b.parallax, glm::normalize(light)));
  }
}

// A texture mask covering the left half (u < 0.5) with a tall top layer (0.8) over a deep
// bottom layer (0.3): a ray coming down from u = 0.55 towards -u meets the top layer's wall at
// u = 0.5, depth 0.5 (alone, the bottom layer would be hit at u = 0.48, depth 0.7). A ramped
// mask against a dense march through the blend computed from the textures here.
TEST(LayeredParallax, TextureMasksBlendTheHeights) {
  std::vector<float> half(64), gradient(64);
  for (int x = 0; x < 64; ++x) {
    half[x] = x < 32 ? 1.0f : 0.0f;
    gradient[x] = (x + 0.5f) / 64;
  }
  const glm::vec3 wo = glm::normalize(glm::vec3(1, 0, 1));  // du = -0.1 per unit of depth
  {
    Fixture f({half}, {}, {0.55f, 0.25f});
    TextureMask mask;
    mask.texture = TextureRef{"t", 0};
    const ShadedSurface s = f.shade(twoLayers(constant(0.3f), constant(0.8f), mask), wo);
    ASSERT_NE(s.parallax.input, nullptr);
    EXPECT_NEAR(s.parallax.u, 0.5, 1e-6);
    EXPECT_NEAR(s.parallax.depth, 0.5, 1e-6);
  }
  Fixture f({gradient}, {}, {0.55f, 0.25f});
  TextureMask mask;
  mask.texture = TextureRef{"t", 0};
  const ShadedSurface s = f.shade(twoLayers(ramp(), constant(0.9f), mask), wo);
  ASSERT_NE(s.parallax.input, nullptr);
  // The blend's column x: the mask at its centre (the gradient, point-sampled) over the ramp.
  const auto column = [&](double u) {
    const int x = static_cast<int>(std::floor(u * 16));
    const double centre = (x + 0.5) / 16;
    const float m = gradient[static_cast<std::size_t>(std::floor(centre * 64))];
    const float bottom = 0.2f + 0.04f * x;
    return static_cast<double>((1.0f - m) * bottom + m * 0.9f);
  };
  double depth = 0;
  for (; depth < 1; depth += 1e-6)
    if (1.0 - depth <= column(0.55 - 0.1 * depth)) break;
  EXPECT_NEAR(s.parallax.depth, depth, 2e-6);
  EXPECT_NEAR(s.parallax.u, 0.55 - 0.1 * depth, 2e-7);
}

// The parallax texture on UV set 0, the base colour on set 1 (uv1 = 0.25 + 0.5 uv): the set-1
// lookup moves by half the set-0 offset; the barycentrics by the set-0 offset (uv0 = (b1, b2)).
// A degenerate set-1 triangle moves nothing there.
TEST(ParallaxOffsets, TheOtherUvSetMovesThroughTheTriangle) {
  std::vector<float> gradient(256);
  for (int x = 0; x < 256; ++x) gradient[x] = (x + 0.5f) / 256;
  const glm::vec3 wo = glm::normalize(glm::vec3(1, 0, 1));
  Material m = single(constant(0.5f));  // the offset: -0.05 along u
  m.layers[0].baseColor.value = glm::vec3(1.0f);
  m.layers[0].baseColor.texture = TextureRef{"t", 0, 1};
  Fixture f({gradient}, {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}});
  EXPECT_NEAR(f.shade(m, glm::vec3(0.0f)).bsdf.baseColor.x, 0.375f, 1.0f / 256);
  const ShadedSurface s = f.shade(m, wo);
  EXPECT_NEAR(s.bsdf.baseColor.x, 0.375f - 0.025f, 1.0f / 256);
  EXPECT_NEAR(s.parallax.barycentricOffset.x, -0.05f, 1e-6f);
  EXPECT_NEAR(s.parallax.barycentricOffset.y, 0.0f, 1e-6f);
  EXPECT_NEAR(s.parallax.uvOffsets[1].x, -0.025f, 1e-6f);
  Fixture degenerate({gradient}, {{0.4f, 0.4f}, {0.4f, 0.4f}, {0.4f, 0.4f}});
  EXPECT_NEAR(degenerate.shade(m, wo).bsdf.baseColor.x, 0.4f, 1.0f / 256);
}

// A self-lit plane seen at an angle through a flat parallax field: its emission (a checker
// texture) and its baked occlusion AOV read the offset point, so the images differ from the
// same plane without parallax wherever the offset crosses a checker edge.
std::string emissivePlane(bool parallax) {
  return std::string(R"({
    "camera": {"position": [0, 1, 1.2], "look_at": [0, 0, 0], "fov_y": 30, "resolution": [24, 24]},
    "render": {"spp": 1, "seed": 1, "max_depth": 1},
    "textures": {"flat": {"type": "checker", "color0": 0.5, "color1": 0.5, "checks": 2,
                          "resolution": 16},
                 "c": {"type": "checker", "color0": 0, "color1": 1, "checks": 8,
                       "resolution": 64}},
    "materials": {"m": {"type": "principled", "base_color": 0, "emission": 1,
                        "emission_texture": "c", "occlusion": "c")") +
         (parallax ? R"(, "parallax": {"texture": "flat", "depth": 0.2})" : "") + R"(}},
    "shapes": [{"type": "quad", "material": "m"}]
  })";
}

TEST(ParallaxOffsets, EmissionAndBakedOcclusionReadTheOffsetPoint) {
  const Film plain = test::renderJson(emissivePlane(false));
  const Film mapped = test::renderJson(emissivePlane(true));
  int emission = 0, occlusion = 0;
  const auto ao0 = plain.plane(Aov::Occlusion), ao1 = mapped.plane(Aov::Occlusion);
  for (std::size_t i = 0; i < plain.beauty.size(); ++i) {
    emission +=
        std::abs(test::luminance(plain.beauty[i]) - test::luminance(mapped.beauty[i])) > 0.5;
    occlusion += std::abs(ao0[i] - ao1[i]) > 0.5f;
  }
  const int n = static_cast<int>(plain.beauty.size());
  EXPECT_GT(emission, n / 20);
  EXPECT_LT(emission, n * 3 / 4);
  EXPECT_GT(occlusion, n / 20);
}

// Per-layer "parallax" in a scene: parsed, built (a blend of the layer's own height and the
// material's for the other layer), and the errors.
TEST(LayeredParallax, SceneKeysAndErrors) {
  const std::string base = R"({
    "camera": {"position": [0, 1, 1.2], "look_at": [0, 0, 0], "resolution": [8, 8]},
    "render": {"spp": 1},
    "textures": {"a": {"type": "checker", "resolution": 16}, "b": {"type": "checker",
                 "resolution": 16}, "big": {"type": "checker", "resolution": 32}},
    "shapes": [{"type": "quad", "material": "m"}],
    "materials": {"m": )";
  const std::string good = R"({"type": "layered", "parallax": {"depth": 0.05, "upsample": 2},
      "layers": [{"type": "diffuse"}, {"type": "diffuse", "parallax": {"texture": "b",
      "channel": "g"}, "mask": {"type": "texture", "texture": "a"}}]}})";
  test::renderJson(base + good + "}");  // renders
  const auto error = [&](const std::string& material) {
    try {
      test::renderJson(base + material + "}");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(R"({"type": "layered", "layers": [{"type": "diffuse"},
      {"type": "diffuse", "parallax": "b"}]}})")
                .find("needs the material's \"parallax\""),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "layered", "parallax": {"texture": "a"}, "layers": [
      {"type": "diffuse", "parallax": "big"}, {"type": "diffuse", "parallax": "b"}]}})")
                .find("same size"),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "layered", "parallax": {"depth": 0.1}, "layers": [
      {"type": "diffuse"}]}})")
                .find("needs a \"texture\""),
            std::string::npos);
  EXPECT_NE(error(R"({"type": "principled", "parallax": {"depth": 0.1}}})").find("texture"),
            std::string::npos);
}

}  // namespace
}  // namespace tessera
