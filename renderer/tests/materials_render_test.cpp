// Materials inside the renderer (labels: furnace, unit).
// - White furnace with a GGX conductor (F0 = 1) sphere under a constant environment of
//   radiance 1 seen by a nearly orthographic camera: each pixel estimates the single-scattering
//   directional albedo E(mu) at its normal (mu = n . view), which the materials library
//   integrates numerically; with energy compensation on, every pixel estimates 1.
// - Layered materials: mask 0 renders the bottom layer exactly, mask 1 the top layer exactly;
//   a vertex-colour mask and an ambient-occlusion mask select the intended regions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "tessera/materials/energy_compensation.h"
#include "test_support.h"

namespace tessera::test {
namespace {

std::string furnaceScene(float roughness, bool compensation) {
  return R"({
    "camera": {"position": [0, 0, 200], "look_at": [0, 0, 0], "fov_y": 0.65, "resolution": [48, 48]},
    "render": {"spp": 32, "max_depth": 12, "seed": 11},
    "materials": {"metal": {"type": "conductor", "base_color": 1, "roughness": )" +
         std::to_string(roughness) + R"(, "energy_compensation": )" +
         (compensation ? "true" : "false") + R"(}},
    "shapes": [{"type": "sphere", "material": "metal", "segments": 256, "rings": 128}],
    "lights": [{"type": "environment", "radiance": 1}]
  })";
}

struct Comparison {
  double meanDifference = 0.0, standardError = 0.0;
  std::size_t pixels = 0;
};

// Mean over sphere pixels of (pixel - expected(mu)), with its standard error.
template <typename Expected>
Comparison compareSphere(const Film& film, Expected&& expected) {
  Comparison c;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    if (!(film.plane(Aov::Depth)[i] > 0.0f) || std::abs(film.vec3(Aov::Albedo, i).x - 1.0f) > 1e-5f)
      continue;  // fully covered only
    const float mu = std::clamp(film.vec3(Aov::Normal, i).z, 0.0f, 1.0f);
    if (mu < 0.2f) continue;  // the rim: mu varies too fast across a pixel
    const double d = film.beauty[i].y - expected(mu);
    sum += d;
    sum2 += d * d;
    ++c.pixels;
  }
  c.meanDifference = sum / c.pixels;
  c.standardError =
      std::sqrt(std::max(0.0, sum2 / c.pixels - c.meanDifference * c.meanDifference) / c.pixels);
  return c;
}

class ConductorFurnace : public ::testing::TestWithParam<float> {};

TEST_P(ConductorFurnace, PixelsMatchSingleScatteringAlbedo) {
  const float r = GetParam();
  const Film film = renderJson(furnaceScene(r, false));
  const Comparison c =
      compareSphere(film, [&](float mu) { return mat::integrateGgxAlbedo(mu, r * r, 256); });
  ASSERT_GT(c.pixels, 600u);
  // Normals vary across a pixel: E(mu) is averaged over it, a second-order effect (< 1e-3 here).
  EXPECT_LT(std::abs(c.meanDifference), 4.0 * c.standardError + 1e-3) << "se " << c.standardError;
}

TEST_P(ConductorFurnace, EnergyCompensationReflectsEverything) {
  const float r = GetParam();
  const Film film = renderJson(furnaceScene(r, true));
  const Comparison c = compareSphere(film, [](float) { return 1.0; });
  ASSERT_GT(c.pixels, 600u);
  EXPECT_LT(std::abs(c.meanDifference), 0.01 + 4.0 * c.standardError) << "se " << c.standardError;
}

INSTANTIATE_TEST_SUITE_P(Roughness, ConductorFurnace, ::testing::Values(0.3f, 0.6f, 1.0f));

// A floor quad lit by a constant sky; `material` is the floor's material JSON.
std::string floorScene(const std::string& material, const std::string& extraShapes = "") {
  return R"({
    "camera": {"position": [0, 3, 3], "look_at": [0, 0, 0], "fov_y": 50, "resolution": [40, 40]},
    "render": {"spp": 4, "max_depth": 3, "seed": 5},
    "output": {"aovs": ["beauty", "albedo", "mask"]},
    "materials": {"floor": )" +
         material + R"(, "grey": {"base_color": 0.5}},
    "shapes": [{"type": "quad", "material": "floor", "transform": {"scale": 4}})" +
         extraShapes + R"(],
    "lights": [{"type": "environment", "radiance": 1}]
  })";
}

const char* kBottom = R"({"type": "conductor", "base_color": [0.9, 0.6, 0.3], "roughness": 0.4})";
const char* kTop = R"({"type": "diffuse", "base_color": [0.1, 0.5, 0.2]})";

std::string twoLayers(const std::string& mask) {
  std::string bottom = kBottom, top = kTop;
  top.insert(top.size() - 1, ", \"mask\": " + mask);
  return std::string(R"({"type": "layered", "layers": [)") + bottom + ", " + top + "]}";
}

bool sameBeauty(const Film& a, const Film& b) {
  return std::memcmp(a.beauty.data(), b.beauty.data(), a.beauty.size() * sizeof(glm::vec3)) == 0;
}

TEST(LayeredMaterial, MaskZeroIsTheBottomLayerAndMaskOneTheTop) {
  const Film bottom = renderJson(floorScene(kBottom));
  const Film top = renderJson(floorScene(kTop));
  EXPECT_TRUE(
      sameBeauty(renderJson(floorScene(twoLayers(R"({"type": "constant", "value": 0})"))), bottom));
  EXPECT_TRUE(
      sameBeauty(renderJson(floorScene(twoLayers(R"({"type": "constant", "value": 1})"))), top));
  EXPECT_FALSE(sameBeauty(bottom, top));
}

TEST(LayeredMaterial, MoreThanFiveLayersIsAnError) {
  std::string layers;
  for (int i = 0; i < 6; ++i) layers += std::string(i ? ", " : "") + R"({"type": "diffuse"})";
  TempDir dir;
  const std::string scene =
      dir.write("s.json", floorScene(R"({"type": "layered", "layers": [)" + layers + "]}"));
  const CommandResult r = runTessera({"render", scene, "-o", dir.file("o.exr"), "--quiet"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("'floor' has 6 layers; at most 5"), std::string::npos) << r.output;
}

TEST(LayeredMaterial, VertexColourMaskSelectsThePaintedHalf) {
  // A quad whose vertex colour's red channel is 1 on the left (x < 0) and 0 on the right.
  TempDir dir;
  dir.write("painted.obj",
            "v -2 0 -2 1 0 0\nv 0 0 -2 1 0 0\nv 0 0 2 1 0 0\nv -2 0 2 1 0 0\n"
            "v 0.01 0 -2 0 0 0\nv 2 0 -2 0 0 0\nv 2 0 2 0 0 0\nv 0.01 0 2 0 0 0\n"
            "f 1 3 2\nf 1 4 3\nf 5 7 6\nf 5 8 7\n");
  std::string json = floorScene(twoLayers(R"({"type": "vertex_color", "channel": "r"})"));
  json.replace(
      json.find(R"({"type": "quad", "material": "floor", "transform": {"scale": 4}})"),
      std::string(R"({"type": "quad", "material": "floor", "transform": {"scale": 4}})").size(),
      R"({"type": "mesh", "file": "painted.obj", "material": "floor"})");
  const Film film = renderJson(json, nullptr, dir.path());
  // Left-half pixels show the top layer's albedo, right-half pixels the bottom layer's.
  const glm::vec3 left = film.vec3(Aov::Albedo, film.index(8, 20)),
                  right = film.vec3(Aov::Albedo, film.index(31, 20));
  EXPECT_NEAR(left.y, 0.5f, 1e-4f);
  EXPECT_NEAR(right.y, 0.6f, 1e-4f);
  EXPECT_NEAR(film.plane(Aov::Mask, 1)[film.index(8, 20)], 1.0f, 1e-5f);
  EXPECT_NEAR(film.plane(Aov::Mask, 1)[film.index(31, 20)], 0.0f, 1e-5f);
}

TEST(LayeredMaterial, AmbientOcclusionMaskDarkensTheContactRegion) {
  // Dirt (top layer, albedo 0.1) where the floor is occluded by a box standing on it.
  const std::string dirt =
      R"({"type": "layered", "layers": [{"type": "diffuse", "base_color": 0.9},
          {"type": "diffuse", "base_color": 0.1, "mask": {"type": "ao", "radius": 0.6, "rays": 16, "invert": true}}]})";
  const Film film = renderJson(floorScene(dirt, R"(, {"type": "box", "material": "grey",
      "transform": {"position": [0, 0.5, 0], "scale": [1, 1, 1]}})"));
  auto isBox = [&](int x, int y) {
    const std::size_t i = film.index(x, y);
    return std::abs(film.vec3(Aov::Albedo, i).x - 0.5f) < 1e-6f &&
           film.plane(Aov::Mask, 1)[i] == 0.0f;
  };
  double near = 0.0, far = 0.0;
  int nearCount = 0, farCount = 0;
  for (int y = 3; y < film.height; ++y) {
    for (int x = 0; x < film.width; ++x) {
      const std::size_t i = film.index(x, y);
      if (isBox(x, y) || !(film.plane(Aov::Depth)[i] > 0.0f)) continue;
      // Floor pixels just below the box's bottom edge in the image (the contact region), and
      // floor pixels with no box within 8 pixels above them.
      const bool nearBox = isBox(x, y - 1) || isBox(x, y - 2) || isBox(x, y - 3);
      bool farFromBox = true;
      for (int k = 1; k <= 8 && y - k >= 0; ++k) farFromBox = farFromBox && !isBox(x, y - k);
      if (!nearBox && !farFromBox) continue;
      (nearBox ? near : far) += film.plane(Aov::Mask, 1)[i];
      (nearBox ? nearCount : farCount) += 1;
    }
  }
  ASSERT_GT(nearCount, 10);
  ASSERT_GT(farCount, 100);
  // Far from the box the floor is open: mask (1 - AO) ~ 0; at the contact it is clearly > 0.
  EXPECT_LT(far / farCount, 0.1);
  ASSERT_GT(nearCount, 10);
  EXPECT_GT(near / nearCount, 0.2) << nearCount << " near pixels, " << farCount << " far";
}

}  // namespace
}  // namespace tessera::test
