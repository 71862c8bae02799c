// A texture input's scene-JSON "transform" (KHR_texture_transform's offset, rotation, scale):
// parsed into the reference's UvTransform, a transformed lookup is the plain lookup at the
// transformed UV with the transformed footprint, the footprint's derivatives scale with it, and
// a reference without the key keeps the identity (lookups untouched).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera {
namespace {

Scene sceneWithBaseColour(const std::string& baseColour) {
  const std::string text = R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0, 0], "resolution": [8, 8]},
    "textures": {"c": {"type": "checker", "checks": 8, "resolution": 64, "filter": "ewa",
                       "color0": [0.1, 0.2, 0.3], "color1": [0.9, 0.7, 0.5]}},
    "materials": {"m": {"base_color": )" +
                           baseColour + R"(}},
    "shapes": [{"type": "quad", "material": "m"}]
  })";
  return buildScene(parseScene(nlohmann::json::parse(text), "scene.json", ""),
                    tex::FilterOptions{});
}

const TextureRef& baseColourRef(const Scene& scene) {
  return scene.materials.at(0).layers.at(0).baseColor.texture;
}

constexpr float kRotation = 0.5f;
const glm::vec2 kOffset(0.1f, 0.2f), kScale(2.0f, 3.0f);

// KHR_texture_transform written out: uv' = T R S uv with S = diag(scale), R = [[c, s], [-s, c]]
// (rows; the extension's rotation, v pointing down) and T the offset.
glm::vec2 transformed(const glm::vec2& uv) {
  const float c = std::cos(kRotation), s = std::sin(kRotation);
  const glm::vec2 scaled = kScale * uv;
  return kOffset + glm::vec2(c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y);
}

const std::string kTransformed =
    R"({"texture": "c", "transform": {"offset": [0.1, 0.2], "rotation": 0.5, "scale": [2, 3]}})";

TEST(TextureTransform, ParsedAsKhrTextureTransform) {
  const Scene scene = sceneWithBaseColour(kTransformed);
  const UvTransform& t = baseColourRef(scene).transform;
  EXPECT_FALSE(t.identity);
  for (const glm::vec2 uv : {glm::vec2(0.0f), glm::vec2(1.0f, 0.0f), glm::vec2(0.3f, 0.7f)}) {
    const glm::vec2 expected = transformed(uv), got = t.apply(uv);
    EXPECT_NEAR(got.x, expected.x, 1e-6f);
    EXPECT_NEAR(got.y, expected.y, 1e-6f);
  }
  // Without the key (or with the identity) nothing is applied.
  EXPECT_TRUE(baseColourRef(sceneWithBaseColour(R"({"texture": "c"})")).transform.identity);
  EXPECT_TRUE(baseColourRef(sceneWithBaseColour(R"({"texture": "c", "transform": {}})"))
                  .transform.identity);
}

TEST(TextureTransform, LookupEqualsThePlainLookupAtTheTransformedUv) {
  const Scene scene = sceneWithBaseColour(kTransformed);
  const TextureRef& ref = baseColourRef(scene);
  TextureRef plain = ref;
  plain.transform = UvTransform{};
  for (const glm::vec2 uv : {glm::vec2(0.13f, 0.41f), glm::vec2(0.77f, 0.05f)}) {
    tex::Footprint fp;
    fp.u = uv.x;
    fp.v = uv.y;
    fp.dudx = 0.004f;
    fp.dvdx = 0.001f;
    fp.dudy = -0.0005f;
    fp.dvdy = 0.003f;
    // The footprint moved by hand: the point transformed, the derivatives by R S.
    tex::Footprint moved = fp;
    const glm::vec2 p = transformed(uv);
    const glm::vec2 dx = transformed(glm::vec2(fp.dudx, fp.dvdx)) - kOffset;
    const glm::vec2 dy = transformed(glm::vec2(fp.dudy, fp.dvdy)) - kOffset;
    moved.u = p.x;
    moved.v = p.y;
    moved.dudx = dx.x;
    moved.dvdx = dx.y;
    moved.dudy = dy.x;
    moved.dvdy = dy.y;
    const glm::vec4 a = lookupTexture(scene, ref, fp, fp);
    const glm::vec4 b = lookupTexture(scene, plain, moved, moved);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-5f) << uv.x << "," << uv.y;
  }
}

TEST(TextureTransform, TheFootprintScalesWithTheTransform) {
  const Scene scene = sceneWithBaseColour(
      R"({"texture": "c", "transform": {"offset": [0.5, -0.25], "scale": [2, 0.5]}})");
  const TextureRef& ref = baseColourRef(scene);
  tex::Footprint fp;
  fp.u = 0.3f;
  fp.v = 0.6f;
  fp.dudx = 0.01f;
  fp.dvdy = 0.02f;
  const tex::Footprint out = ref.footprint(fp, fp);
  EXPECT_FLOAT_EQ(out.u, 0.5f + 2.0f * 0.3f);
  EXPECT_FLOAT_EQ(out.v, -0.25f + 0.5f * 0.6f);
  EXPECT_FLOAT_EQ(out.dudx, 0.02f);
  EXPECT_FLOAT_EQ(out.dvdx, 0.0f);
  EXPECT_FLOAT_EQ(out.dudy, 0.0f);
  EXPECT_FLOAT_EQ(out.dvdy, 0.01f);
  // With a rotation the footprint's area scales by |det R S| = su sv.
  const tex::Footprint turned = baseColourRef(sceneWithBaseColour(kTransformed)).footprint(fp, fp);
  const float area = std::abs(turned.dudx * turned.dvdy - turned.dvdx * turned.dudy);
  EXPECT_NEAR(area, kScale.x * kScale.y * fp.dudx * fp.dvdy, 1e-9f);
}

}  // namespace
}  // namespace tessera
