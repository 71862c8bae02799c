// Parallax mapping at a hit: the traced offset and normal on known height fields, the
// self-shadow test of light directions, and shadeSurface reading every texture at the offset
// point.
#include "tessera/renderer/render/parallax.h"

#include <gtest/gtest.h>

#include <vector>

#include "tessera/renderer/render/shading.h"

namespace tessera {
namespace {

std::shared_ptr<const tex::HeightField> field(int w, int h, const std::vector<float>& heights) {
  return std::make_shared<const tex::HeightField>(tex::HeightField::fromHeights(
      w, h, heights.data(), tex::WrapMode::Repeat, tex::WrapMode::Repeat));
}

// Texture space = world: u along +x, v along +y, the height field 0.1 deep below +z.
ParallaxFrame unitFrame() {
  ParallaxFrame f;
  f.dpdu = {1, 0, 0};
  f.dpdv = {0, 1, 0};
  f.normal = {0, 0, 1};
  f.depth = 0.1f;
  return f;
}

TEST(Parallax, FlatFieldOffsetsAlongTheViewRay) {
  for (tex::HeightTraceMethod method :
       {tex::HeightTraceMethod::MaxMip, tex::HeightTraceMethod::Linear,
        tex::HeightTraceMethod::Relief}) {
    ParallaxInput input;
    input.method = method;
    input.field = field(8, 8, std::vector<float>(64, 0.5f));  // the surface 0.05 below
    ParallaxResult r;
    // Seen from 45 degrees above +x: the ray goes 0.05 along -x on its way down.
    ASSERT_TRUE(
        traceParallax(input, unitFrame(), {0.5f, 0.5f}, glm::normalize(glm::vec3(1, 0, 1)), r));
    const float tolerance = method == tex::HeightTraceMethod::MaxMip ? 1e-6f : 0.05f / 32;
    EXPECT_NEAR(r.offset.x, -0.05f, tolerance);
    EXPECT_NEAR(r.offset.y, 0.0f, 1e-6f);
    EXPECT_NEAR(r.point.depth, 0.5, 1.0 / 32);
    EXPECT_LT(glm::distance(r.normal, glm::vec3(0, 0, 1)), 1e-6f);
    // From below the surface plane the ray does not enter: no offset.
    EXPECT_FALSE(traceParallax(input, unitFrame(), {0.5f, 0.5f}, glm::vec3(0, 0, -1), r));
  }
}

TEST(Parallax, NormalTiltsWithTheSlope) {
  std::vector<float> ramp(16 * 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ramp[y * 16 + x] = 0.2f + 0.03f * x;  // rises along +u
  ParallaxInput input;
  input.field = field(16, 16, ramp);
  ParallaxResult r;
  ASSERT_TRUE(traceParallax(input, unitFrame(), {0.5f, 0.5f}, glm::vec3(0, 0, 1), r));
  // Height rises along +x, so the normal leans towards -x: dh/dx = 0.03 * 16 * 0.1 = 0.048.
  EXPECT_LT(r.normal.x, 0.0f);
  EXPECT_NEAR(r.normal.x / r.normal.z, -0.048f, 1e-4f);
}

TEST(Parallax, GrooveIsShadowedFromTheWallSide) {
  // A groove (height 0) at x = 4..7 of 16, walls of height 1 elsewhere.
  std::vector<float> heights(16 * 16, 1.0f);
  for (int y = 0; y < 16; ++y)
    for (int x = 4; x < 8; ++x) heights[y * 16 + x] = 0.0f;
  ParallaxInput input;
  input.field = field(16, 16, heights);
  ParallaxPoint p{&input, unitFrame(), 7.0 / 16, 0.5, 1.0};  // the groove's floor, near x = 8
  // From +x the wall at u = 0.5 is 0.1 high and 0.0625 away: shadowed below 58 degrees.
  EXPECT_TRUE(parallaxShadowed(p, glm::normalize(glm::vec3(1, 0, 0.3f))));
  EXPECT_FALSE(parallaxShadowed(p, glm::normalize(glm::vec3(1, 0, 3.0f))));
  // From -x the wall at u = 0.25 is 0.1875 away: shadowed below 28 degrees.
  EXPECT_FALSE(parallaxShadowed(p, glm::normalize(glm::vec3(-1, 0, 0.8f))));
  EXPECT_TRUE(parallaxShadowed(p, glm::normalize(glm::vec3(-1, 0, 0.4f))));
  // The wall tops are never shadowed by the field.
  const ParallaxPoint top{&input, unitFrame(), 12.0 / 16, 0.5, 0.0};
  EXPECT_FALSE(parallaxShadowed(top, glm::normalize(glm::vec3(1, 0, 0.05f))));
  EXPECT_FALSE(parallaxShadowed(ParallaxPoint{}, glm::vec3(0, 0, 1)));
}

// shadeSurface of a material whose base colour is a gradient along u: the colour read at the
// hit moves by the parallax offset, and without a view direction it does not.
TEST(Parallax, ShadingReadsTexturesAtTheOffsetPoint) {
  Scene scene;
  Shape shape;
  shape.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  shape.mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
  shape.mesh.triangles = {{0, 1, 2}};
  shape.triangleMaterial = {0};
  scene.shapes.push_back(shape);
  std::vector<float> gradient(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) gradient[y * 64 + x] = (x + 0.5f) / 64;
  tex::TextureDesc desc;
  desc.colorSpace = tex::ColorSpace::Linear;
  tex::FilterOptions point;
  point.mode = tex::FilterMode::Point;
  scene.textures.push_back(
      {"g", "", tex::Texture::fromPixels(64, 64, 1, gradient.data(), desc), point});
  Material m;
  m.kind = MaterialKind::Principled;
  m.usesTextures = true;
  m.layers.resize(1);
  m.layers[0].baseColor.texture = TextureRef{"g", 0};
  m.layers[0].baseColor.value = glm::vec3(1.0f);
  m.parallax.texture = TextureRef{"flat", 0};
  m.parallax.depth = 0.1f;
  m.parallax.field = field(8, 8, std::vector<float>(64, 0.5f));
  scene.materials = {m};
  RayHit rh;
  rh.shape = 0;
  rh.triangle = 0;
  rh.b1 = 0.25f;
  rh.b2 = 0.25f;
  const SurfaceHit hit = makeSurfaceHit(scene, rh);
  const glm::vec3 n = hit.shadingNormal, ng = hit.geometricNormal;
  const ShadingContext still{scene, hit, n, ng, nullptr, nullptr, nullptr};
  const float u0 = shadeSurface(scene.materials[0], still).bsdf.baseColor.x;
  EXPECT_NEAR(u0, 0.25f, 1.0f / 64);
  const ShadingContext viewed{
      scene, hit, n, ng, nullptr, nullptr, nullptr, {}, glm::normalize(glm::vec3(1, 0, 1))};
  const ShadedSurface s = shadeSurface(scene.materials[0], viewed);
  EXPECT_NEAR(s.bsdf.baseColor.x, 0.25f - 0.05f, 1.0f / 64);
  EXPECT_EQ(s.parallax.input, &scene.materials[0].parallax);
}

}  // namespace
}  // namespace tessera
