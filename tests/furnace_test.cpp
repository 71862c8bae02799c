// White-furnace tests of the path tracer (label: furnace).
//
// 1. A diffuse sphere of albedo rho under a constant environment of radiance 1 reflects exactly
//    rho (a convex object sees only the environment): every pixel fully covered by the sphere
//    must estimate rho.
// 2. Inside a closed diffuse sphere of albedo rho whose surface emits Le, every direction sees
//    L = Le * sum_{k=0..D} rho^k for a path depth limit of D bounces (-> Le / (1 - rho)).
// Tolerances come from the spread of the per-pixel estimates (independent per-pixel streams):
// the image mean must lie within 4 standard errors of the truth, and no pixel further than
// 6 per-pixel standard deviations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.h"

namespace tessera::test {
namespace {

struct PixelStats {
  double mean = 0.0, stddev = 0.0;
  std::size_t count = 0;
  double maxDeviation = 0.0;  // max |pixel - truth|
};

template <typename Select>
PixelStats statsOf(const Film& film, double truth, Select&& select) {
  PixelStats s;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < film.beauty.size(); ++i) {
    if (!select(i)) continue;
    const glm::vec3& b = film.beauty[i];
    const double v = (b.x + b.y + b.z) / 3.0;
    sum += v;
    sum2 += v * v;
    s.maxDeviation = std::max(s.maxDeviation, std::abs(v - truth));
    ++s.count;
  }
  s.mean = sum / s.count;
  s.stddev = std::sqrt(std::max(0.0, sum2 / s.count - s.mean * s.mean));
  return s;
}

std::string sphereUnderSky(double rho) {
  return R"({
    "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov_y": 32, "resolution": [64, 64]},
    "render": {"spp": 16, "max_depth": 8, "seed": 7},
    "materials": {"m": {"type": "diffuse", "base_color": )" +
         std::to_string(rho) + R"(}},
    "shapes": [{"type": "sphere", "material": "m", "segments": 96, "rings": 48}],
    "lights": [{"type": "environment", "radiance": [1, 1, 1]}]
  })";
}

class DiffuseSphereFurnace : public ::testing::TestWithParam<double> {};

TEST_P(DiffuseSphereFurnace, EverySpherePixelReflectsItsAlbedo) {
  const double rho = GetParam();
  const Film film = renderJson(sphereUnderSky(rho));
  // Pixels whose every sample hit the sphere have albedo AOV exactly rho.
  const PixelStats s = statsOf(film, rho, [&](std::size_t i) {
    return std::abs(film.vec3(Aov::Albedo, i).x - rho) < 1e-5 && film.plane(Aov::Depth)[i] > 0.0f;
  });
  ASSERT_GT(s.count, 1500u);
  const double standardError = s.stddev / std::sqrt(static_cast<double>(s.count));
  EXPECT_NEAR(s.mean, rho, 4.0 * standardError + 1e-6) << "stddev " << s.stddev;
  EXPECT_LT(s.maxDeviation, 6.0 * s.stddev + 1e-6);
  // The estimator should be far from noise-free-but-wrong: its spread is small at 16 spp.
  EXPECT_LT(s.stddev, 0.1 * rho);
  // Background pixels see the environment directly: radiance exactly 1.
  EXPECT_NEAR(film.beauty[0].x, 1.0f, 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(Albedos, DiffuseSphereFurnace, ::testing::Values(0.2, 0.5, 0.9));

TEST(InteriorFurnace, ClosedEmissiveSphereGivesGeometricSeries) {
  const double rho = 0.5, le = 0.5;
  const int depth = 6;
  const std::string json = R"({
    "camera": {"position": [0, 0, 0], "look_at": [0, 0, -1], "fov_y": 60, "resolution": [48, 48]},
    "render": {"spp": 32, "max_depth": )" +
                           std::to_string(depth) + R"(, "seed": 3},
    "materials": {"m": {"type": "diffuse", "base_color": 0.5, "emission": 0.5}},
    "shapes": [{"type": "sphere", "material": "m", "flip_normals": true, "segments": 64, "rings": 32,
                "transform": {"scale": 3}}]
  })";
  const Film film = renderJson(json);
  // L = Le * sum_{k=0}^{D} rho^k: emission seen directly plus D bounces of reflected light.
  const double truth = le * (1.0 - std::pow(rho, depth + 1)) / (1.0 - rho);
  const PixelStats s = statsOf(film, truth, [](std::size_t) { return true; });
  const double standardError = s.stddev / std::sqrt(static_cast<double>(s.count));
  EXPECT_NEAR(s.mean, truth, 4.0 * standardError) << "stddev " << s.stddev;
  EXPECT_LT(s.maxDeviation, 6.0 * s.stddev);
  // And the depth-corrected value differs from the infinite series by a known amount.
  EXPECT_NEAR(truth, le / (1.0 - rho), le * std::pow(rho, depth + 1) / (1.0 - rho) + 1e-12);
}

}  // namespace
}  // namespace tessera::test
