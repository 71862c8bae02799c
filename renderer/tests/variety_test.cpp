// The Variety map (scene/variety.h): the same seed gives the same surface and another seed (or
// another object) a different one; in object space the pattern moves with the object; each tile
// cell's mean colour and roughness shift by at most the amplitudes; zero amplitudes render bit for
// bit as no "variety"; and the per-cell rotation turns the footprint with the lookup, so a
// rotation-invariant filter's MIP level AOV is unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tessera/core/error.h"
#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/scene/variety.h"
#include "test_support.h"

namespace tessera {
namespace {

const glm::vec3 kBase(0.5f, 0.4f, 0.3f);
constexpr float kRoughness = 0.5f;

// Two copies of one unit right triangle (shapes 0 and 1, the same UVs), principled kBase.
Scene twoTriangles(const VarietyInput& v) {
  Scene scene;
  for (int i = 0; i < 2; ++i) {
    Shape shape;
    shape.mesh.positions = {{0, 1, float(i)}, {1, 1, float(i)}, {0, 0, float(i)}};
    shape.mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
    shape.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    shape.mesh.triangles = {{0, 2, 1}};
    shape.triangleMaterial = {0};
    scene.shapes.push_back(shape);
  }
  Material m;
  m.kind = MaterialKind::Principled;
  m.layers.resize(1);
  m.layers[0].baseColor.value = kBase;
  m.layers[0].roughness.value = kRoughness;
  m.variety = v;
  scene.materials = {m};
  return scene;
}

mat::Bsdf shadedAt(const Scene& scene, int shape, float b1, float b2) {
  RayHit rh;
  rh.shape = shape;
  rh.triangle = 0;
  rh.b1 = b1;
  rh.b2 = b2;
  const SurfaceHit hit = makeSurfaceHit(scene, rh);
  const ShadingContext ctx{scene,   hit,    hit.shadingNormal, hit.geometricNormal, nullptr,
                           nullptr, nullptr};
  return shadeSurface(scene.materials[0], ctx).bsdf;
}

VarietyInput shifts(std::uint32_t seed, VarietyInput::Space space) {
  VarietyInput v;
  v.seed = seed;
  v.space = space;
  v.scale = 0.2f;
  v.hue = 0.1f;
  v.value = 0.25f;
  v.roughness = 0.15f;
  return v;
}

// The largest difference of base colour between two scenes' shapes over a grid of hits.
float largestDifference(const Scene& a, int shapeA, const Scene& b, int shapeB) {
  float most = 0.0f;
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; i + j < 16; ++j) {
      const float b1 = (i + 0.25f) / 17.0f, b2 = (j + 0.25f) / 17.0f;
      const glm::vec3 d =
          shadedAt(a, shapeA, b1, b2).baseColor - shadedAt(b, shapeB, b1, b2).baseColor;
      most = std::max({most, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    }
  }
  return most;
}

TEST(Variety, SameSeedSameSurfaceOtherSeedOrObjectDiffers) {
  for (auto space :
       {VarietyInput::Space::World, VarietyInput::Space::Object, VarietyInput::Space::Uv}) {
    const Scene one = twoTriangles(shifts(1, space)), again = twoTriangles(shifts(1, space));
    const Scene other = twoTriangles(shifts(2, space));
    EXPECT_EQ(largestDifference(one, 0, again, 0), 0.0f);
    EXPECT_GT(largestDifference(one, 0, other, 0), 0.02f);
    // The copy (shape 1, the same UVs) has its own seed: different even in UV space.
    EXPECT_GT(largestDifference(one, 0, one, 1), 0.02f);
  }
}

// In object space the pattern moves with the object: the triangle moved by a transform (its
// world positions shifted, worldToObject undoing the shift) is shaded as before; in world space
// it slides through the pattern.
TEST(Variety, ObjectSpaceMovesWithTheObject) {
  const auto moved = [](const VarietyInput& v) {
    Scene scene = twoTriangles(v);
    for (glm::vec3& p : scene.shapes[0].mesh.positions) p += glm::vec3(0.7f, -1.3f, 2.1f);
    scene.shapes[0].worldToObject =
        glm::mat4(1.0f, 0, 0, 0, 0, 1.0f, 0, 0, 0, 0, 1.0f, 0, -0.7f, 1.3f, -2.1f, 1.0f);
    return scene;
  };
  const VarietyInput object = shifts(1, VarietyInput::Space::Object);
  EXPECT_LT(largestDifference(twoTriangles(object), 0, moved(object), 0), 1e-5f);
  const VarietyInput world = shifts(1, VarietyInput::Space::World);
  EXPECT_GT(largestDifference(twoTriangles(world), 0, moved(world), 0), 0.02f);
}

// Pointwise bounds, so every cell's mean obeys them too: value scales each channel by
// 1 + value n, |n| <= 1; the hue rotation moves a colour by at most 2 sin(pi hue) times its
// distance from the grey axis; roughness moves by at most its amplitude.
TEST(Variety, EachCellsMeanShiftsAtMostByTheAmplitude) {
  VarietyInput v = shifts(3, VarietyInput::Space::Uv);
  v.scale = 0.1f;
  for (const float hue : {0.0f, 0.1f}) {
    v.hue = hue;
    const Scene scene = twoTriangles(v);
    constexpr int kCells = 4, kPerSide = 12;  // cells of 0.25 UV units, 12 x 12 points each
    float largest = 0.0f;
    for (int cu = 0; cu < kCells; ++cu) {
      for (int cv = 0; cu + cv < kCells - 1; ++cv) {  // cells inside the triangle u + v < 1
        glm::vec3 colour(0.0f);
        float roughness = 0.0f;
        for (int i = 0; i < kPerSide; ++i) {
          for (int j = 0; j < kPerSide; ++j) {
            const float u = (cu + (i + 0.5f) / kPerSide) / kCells;
            const float w = (cv + (j + 0.5f) / kPerSide) / kCells;
            // Corner 1 has UV (0, 1), corner 2 UV (1, 0): uv = (b2, b1).
            const mat::Bsdf b = shadedAt(scene, 0, w, u);
            colour += b.baseColor;
            roughness += b.roughness;
          }
        }
        colour /= float(kPerSide * kPerSide);
        roughness /= float(kPerSide * kPerSide);
        const glm::vec3 grey(glm::dot(kBase, glm::vec3(1.0f / 3.0f)));
        const float hueBound = 2.0f * std::sin(kPi * hue) * glm::length(kBase - grey);
        for (int c = 0; c < 3; ++c) {
          const float bound = v.value * (kBase[c] + hueBound) + hueBound + 1e-5f;
          EXPECT_LE(std::abs(colour[c] - kBase[c]), bound) << cu << " " << cv << " " << c;
          largest = std::max(largest, std::abs(colour[c] - kBase[c]));
        }
        EXPECT_LE(std::abs(roughness - kRoughness), v.roughness + 1e-6f);
      }
    }
    EXPECT_GT(largest, 0.01f);  // the field does shift the cells
  }
}

const std::string kScene = R"({
  "camera": {"position": [0, 1.2, 1.6], "look_at": [0, 0, 0], "resolution": [24, 16]},
  "render": {"spp": 2, "seed": 4, "threads": 1},
  "output": {"aovs": ["beauty", "mip_level"]},
  "textures": {"c": {"type": "checker", "checks": 16, "resolution": 256, "filter": "ewa"}},
  "materials": {"m": {"type": "principled", "base_color": "c", "roughness": 0.4 VARIETY}},
  "shapes": [{"type": "quad", "material": "m", "transform": {"scale": 2}}],
  "lights": [{"type": "directional", "direction": [0.2, -1, -0.3], "irradiance": [3, 3, 3]}]
})";

Film render(const std::string& variety) {
  std::string text = kScene;
  text.replace(text.find("VARIETY"), 7, variety);
  return test::renderJson(text);
}

TEST(Variety, ZeroAmplitudeIsBitIdenticalToNone) {
  const Film none = render("");
  const Film zero =
      render(R"(, "variety": {"seed": 9, "scale": 0.3, "hue": 0, "value": 0, "roughness": 0,
                              "tile": {"offset": 0, "rotation": 0}})");
  EXPECT_EQ(none.beauty, zero.beauty);
  EXPECT_EQ(none.aovs, zero.aovs);
  const Film shifted = render(R"(, "variety": {"seed": 9, "scale": 0.3, "value": 0.3})");
  EXPECT_NE(none.beauty, shifted.beauty);
}

TEST(Variety, TileRefusedWithParallaxOrTexturedAlpha) {
  EXPECT_THROW(render(R"(, "parallax": {"texture": "c"}, "variety": {"tile": {"offset": 0.5}})"),
               InputError);
  EXPECT_THROW(render(R"(, "alpha": "c", "alpha_mode": "mask", "variety": {"tile": {}})"),
               InputError);
  EXPECT_THROW(render(R"(, "variety": {"hue": 0.7})"), InputError);  // at most half a turn
}

TEST(Variety, TileRotationTurnsTheFootprintKeepingTheMipLevel) {
  VarietyInput v;
  v.tiles = true;
  v.tileSize = glm::vec2(0.25f);
  v.tileOffset = 0.5f;
  v.tileRotationDegrees = 180.0f;
  tex::TextureDesc desc;
  std::vector<float> texels(64 * 64, 0.5f);
  const auto image = tex::Texture::fromPixels(64, 64, 1, texels.data(), desc);
  tex::FilterOptions ewa;
  ewa.mode = tex::FilterMode::Ewa;
  int turned = 0;
  for (int i = 0; i < 40; ++i) {
    tex::Footprint fp;
    fp.u = 0.013f + 0.071f * i;
    fp.v = 0.37f + 0.029f * i;
    fp.dudx = 0.02f;
    fp.dvdx = 0.004f;
    fp.dudy = -0.003f;
    fp.dvdy = 0.009f;
    tex::Footprint moved = fp;
    varyFootprint(v, 77, moved);
    const float before = tex::footprintLod(*image, fp, ewa).mipLevel;
    EXPECT_NEAR(tex::footprintLod(*image, moved, ewa).mipLevel, before, 1e-4f);
    EXPECT_NEAR(std::hypot(moved.dudx, moved.dvdx), std::hypot(fp.dudx, fp.dvdx), 1e-6f);
    turned += std::abs(moved.dudx - fp.dudx) > 1e-3f;
  }
  EXPECT_GT(turned, 30);  // the derivatives did rotate
  // Through the renderer: the MIP-level AOV of the EWA filter is unchanged, the image is not.
  const Film plain = render("");
  const Film tiled =
      render(R"(, "variety": {"tile": {"size": 0.25, "offset": 0.5, "rotation": 180}})");
  const auto a = plain.plane(Aov::MipLevel), b = tiled.plane(Aov::MipLevel);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-3f) << i;
  EXPECT_NE(plain.beauty, tiled.beauty);
}

}  // namespace
}  // namespace tessera
