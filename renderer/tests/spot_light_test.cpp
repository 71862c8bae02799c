// The spot light (KHR_lights_punctual semantics): its radiance through LightSampler (intensity
// / d² on the axis, the smooth falloff between the cones, nothing outside), and a render of a
// spot above a diffuse plane against the closed-form reflected radiance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tessera/core/math.h"
#include "tessera/renderer/render/light_sampler.h"
#include "test_support.h"

namespace tessera {
namespace {

// KHR_lights_punctual's falloff, written out independently of SpotLight::attenuation.
double falloff(double cosTheta, double innerDeg, double outerDeg) {
  const double cosInner = std::cos(innerDeg * kPi / 180.0);
  const double cosOuter = std::cos(outerDeg * kPi / 180.0);
  const double t = std::clamp((cosTheta - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
  return t * t;
}

Scene sceneWithSpot(const SpotLight& spot) {
  Scene scene;
  scene.lights.push_back(LightDecl{spot, "lights[0]"});
  return scene;
}

SpotLight downwardSpot() {
  SpotLight s;
  s.position = glm::vec3(0.0f, 2.0f, 0.0f);
  s.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  s.intensity = glm::vec3(3.0f, 2.0f, 1.0f);
  s.innerConeDegrees = 15.0f;
  s.outerConeDegrees = 30.0f;
  return s;
}

TEST(SpotLight, OnTheAxisItDeliversIntensityOverDistanceSquared) {
  const SpotLight spot = downwardSpot();
  const LightSampler lights(sceneWithSpot(spot));
  LightSample ls;
  ASSERT_TRUE(lights.sample(glm::vec3(0.0f, -0.5f, 0.0f), 0.5f, glm::vec2(0.5f), ls));
  const float d = 2.5f;
  EXPECT_TRUE(ls.delta);
  EXPECT_FLOAT_EQ(ls.pdf, 1.0f);
  EXPECT_NEAR(ls.distance, d, 1e-5f);
  EXPECT_NEAR(ls.direction.y, 1.0f, 1e-6f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(ls.radiance[c], spot.intensity[c] / (d * d), 1e-5f);
}

TEST(SpotLight, OutsideTheOuterConeNothingArrives) {
  const LightSampler lights(sceneWithSpot(downwardSpot()));
  LightSample ls;
  // 31° and 60° off the axis (outer cone 30°), and behind the light.
  for (const float deg : {31.0f, 60.0f}) {
    const float r = 2.0f * std::tan(deg * kPi / 180.0f);
    EXPECT_FALSE(lights.sample(glm::vec3(r, 0.0f, 0.0f), 0.5f, glm::vec2(0.5f), ls)) << deg;
  }
  EXPECT_FALSE(lights.sample(glm::vec3(0.0f, 3.0f, 0.0f), 0.5f, glm::vec2(0.5f), ls));
}

TEST(SpotLight, BetweenTheConesTheFalloffIsKhrLightsPunctual) {
  const SpotLight spot = downwardSpot();
  const LightSampler lights(sceneWithSpot(spot));
  for (const float deg : {0.0f, 10.0f, 15.0f, 18.0f, 22.5f, 27.0f, 29.5f}) {
    const float r = 2.0f * std::tan(deg * kPi / 180.0f);
    const glm::vec3 p(0.0f, 0.0f, r);
    LightSample ls;
    ASSERT_TRUE(lights.sample(p, 0.5f, glm::vec2(0.5f), ls)) << deg;
    const double d2 = 4.0 + double(r) * r;
    const double expected =
        spot.intensity.x / d2 * falloff(std::cos(deg * kPi / 180.0), 15.0, 30.0);
    EXPECT_NEAR(ls.radiance.x, expected, 1e-5 * spot.intensity.x) << deg;
  }
}

// "falloff": "cycles": Cycles 3.4's spot attenuation, cos θ times a smoothstep over the blend
// range (cos inner − cos outer), written out independently.
TEST(SpotLight, TheCyclesFalloffIsCosineTimesSmoothstep) {
  SpotLight spot = downwardSpot();
  spot.falloff = SpotFalloff::Cycles;
  const LightSampler lights(sceneWithSpot(spot));
  const double cosOuter = std::cos(30.0 * kPi / 180.0), cosInner = std::cos(15.0 * kPi / 180.0);
  for (const float deg : {0.0f, 10.0f, 15.0f, 18.0f, 22.5f, 27.0f, 29.5f}) {
    const float r = 2.0f * std::tan(deg * kPi / 180.0f);
    LightSample ls;
    ASSERT_TRUE(lights.sample(glm::vec3(0.0f, 0.0f, r), 0.5f, glm::vec2(0.5f), ls)) << deg;
    const double cosTheta = std::cos(deg * kPi / 180.0);
    const double t = std::clamp((cosTheta - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
    const double expected =
        spot.intensity.x / (4.0 + double(r) * r) * cosTheta * t * t * (3.0 - 2.0 * t);
    EXPECT_NEAR(ls.radiance.x, expected, 1e-5 * spot.intensity.x) << deg;
  }
}

// A spot 2 above a diffuse plane of albedo rho, seen straight down from 4 above. A delta light
// over a single plane (no indirect light) makes each sample's value f(r) = rho/π · I cos/d² ·
// falloff at the point r off the axis it hits, so a pixel's mean lies between f at the pixel's
// farthest and nearest points from the axis (f falls with r); the pixel jitter is the
// estimator's only variance.
TEST(SpotLight, RenderedPlaneMatchesTheClosedForm) {
  const double rho = 0.5, intensity = 8.0, height = 2.0, inner = 10.0, outer = 20.0;
  const int n = 33;
  const double cameraHeight = 4.0, fovY = 40.0;
  const std::string json = R"({
    "camera": {"position": [0, 4, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov_y": 40,
               "resolution": [33, 33]},
    "render": {"spp": 16, "max_depth": 4, "seed": 11},
    "materials": {"plane": {"type": "diffuse", "base_color": 0.5}},
    "shapes": [{"type": "quad", "material": "plane", "transform": {"scale": 8}}],
    "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0],
                "intensity": [8, 8, 8], "inner_cone_angle_deg": 10, "outer_cone_angle_deg": 20}]
  })";
  const Film film = test::renderJson(json);
  const auto f = [&](double r) {
    const double d2 = height * height + r * r, cosTheta = height / std::sqrt(d2);
    return rho / kPi * intensity * cosTheta / d2 * falloff(cosTheta, inner, outer);
  };
  // Plane offset per raster unit (pinhole looking straight down).
  const double step = 2.0 * cameraHeight * std::tan(fovY * kPi / 360.0) / n;
  int inside = 0, outside = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      // Nearest and farthest points of the pixel's footprint from the axis, per coordinate.
      double near2 = 0.0, far2 = 0.0;
      for (const int i : {x, y}) {
        const double a = (i - n / 2.0) * step, b = (i + 1 - n / 2.0) * step;
        const double lo = a <= 0.0 && b >= 0.0 ? 0.0 : std::min(std::abs(a), std::abs(b));
        near2 += lo * lo;
        far2 += std::max(a * a, b * b);
      }
      const double hi = f(std::sqrt(near2)), lo = f(std::sqrt(far2));
      const glm::vec3 v = film.beauty[film.index(x, y)];
      if (hi == 0.0) {
        EXPECT_EQ(v, glm::vec3(0.0f)) << x << "," << y;
        ++outside;
        continue;
      }
      ++inside;
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(v[c], lo * (1.0 - 1e-4)) << x << "," << y;
        EXPECT_LE(v[c], hi * (1.0 + 1e-4)) << x << "," << y;
      }
    }
  }
  // The centre pixel: the closed form at the axis within the pixel's own spread.
  const double centre = rho / kPi * intensity / (height * height);
  EXPECT_NEAR(film.beauty[film.index(n / 2, n / 2)].x, centre, 1e-3 * centre);
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 200);
}

}  // namespace
}  // namespace tessera
