// The spot light with a radius (a disc facing the receiver, render/lights.h sampleSpotDisk and
// hitSpotDisk): next-event estimation and BSDF (cosine) sampling of the disc give the same
// irradiance, the pdf a BSDF ray's hit reports is the one light sampling gives that direction
// (what MIS needs), a tiny disc is the point spot, and a rendered plane (NEE and BSDF hits
// combined by MIS in the integrator) reflects the irradiance the light sampler integrates.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "tessera/core/frame.h"
#include "tessera/core/math.h"
#include "tessera/core/sampling.h"
#include "tessera/renderer/render/light_sampler.h"
#include "test_support.h"

namespace tessera {
namespace {

// A spot 1 above the plane y = 0 aimed obliquely, with a disc of radius 0.6: the falloff varies
// across the disc seen from the receivers used below.
SpotLight discSpot(float radius = 0.6f, SpotFalloff falloff = SpotFalloff::Gltf) {
  SpotLight s;
  s.position = glm::vec3(0.0f, 1.0f, 0.0f);
  s.direction = glm::normalize(glm::vec3(0.8f, -1.0f, 0.0f));
  s.intensity = glm::vec3(5.0f, 4.0f, 3.0f);
  s.innerConeDegrees = 20.0f;
  s.outerConeDegrees = 60.0f;
  s.radius = radius;
  s.falloff = falloff;
  return s;
}

Scene sceneWith(const SpotLight& spot) {
  Scene scene;
  scene.lights.push_back(LightDecl{spot, "lights[0]"});
  return scene;
}

struct Estimate {
  double mean = 0.0, standardError = 0.0;
};

Estimate meanOf(double sum, double sum2, int n) {
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

// Irradiance (red channel) at p on a surface of normal (0, normalY, 0) by next-event
// estimation.
Estimate irradianceByLightSampling(const LightSampler& lights, const glm::vec3& p, int n,
                                   uint32_t seed, float normalY = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    LightSample ls;
    double value = 0.0;
    const glm::vec2 u(u01(rng), u01(rng));
    if (lights.sample(p, 0.5f, u, ls) && ls.direction.y * normalY > 0.0f)
      value = ls.radiance.x * ls.direction.y * normalY / ls.pdf;
    sum += value;
    sum2 += value * value;
  }
  return meanOf(sum, sum2, n);
}

// The same irradiance by cosine-weighted directions that hit the disc (π · radiance each).
Estimate irradianceByBsdfSampling(const LightSampler& lights, const glm::vec3& p, int n,
                                  uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const Frame frame = Frame::fromNormal(glm::vec3(0.0f, 1.0f, 0.0f));
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const glm::vec3 wi = frame.toWorld(sampleCosineHemisphere({u01(rng), u01(rng)}));
    glm::vec3 le(0.0f);
    float pdf = 0.0f;
    double value = 0.0;
    if (lights.hitSpotDisk(p, wi, std::numeric_limits<float>::infinity(), le, pdf))
      value = kPi * le.x;
    sum += value;
    sum2 += value * value;
  }
  return meanOf(sum, sum2, n);
}

TEST(SpotDisk, LightAndBsdfSamplingAgree) {
  for (const SpotFalloff falloff : {SpotFalloff::Gltf, SpotFalloff::Cycles}) {
    const LightSampler lights(sceneWith(discSpot(0.6f, falloff)));
    ASSERT_TRUE(lights.hasSpotDisks());
    // Receivers on the axis's side, across the blend region and near the disc.
    for (const glm::vec3 p : {glm::vec3(0.8f, 0.0f, 0.0f), glm::vec3(0.2f, 0.0f, 0.3f),
                              glm::vec3(2.0f, 0.0f, -0.5f), glm::vec3(0.5f, 0.6f, 0.0f)}) {
      const int n = 400000;
      const Estimate nee = irradianceByLightSampling(lights, p, n, 7);
      const Estimate bsdf = irradianceByBsdfSampling(lights, p, n, 8);
      ASSERT_GT(nee.mean, 0.0);
      const double tolerance = 4.0 * std::hypot(nee.standardError, bsdf.standardError);
      EXPECT_NEAR(nee.mean, bsdf.mean, tolerance)
          << p.x << "," << p.y << "," << p.z << ": NEE " << nee.mean << " BSDF " << bsdf.mean;
    }
  }
}

TEST(SpotDisk, AHitReportsTheRadianceAndPdfOfLightSampling) {
  const LightSampler lights(sceneWith(discSpot()));
  const glm::vec3 p(0.8f, 0.0f, 0.1f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    LightSample ls;
    if (!lights.sample(p, 0.5f, {u01(rng), u01(rng)}, ls)) continue;
    EXPECT_FALSE(ls.delta);
    glm::vec3 le(0.0f);
    float pdf = 0.0f;
    ASSERT_TRUE(
        lights.hitSpotDisk(p, ls.direction, std::numeric_limits<float>::infinity(), le, pdf));
    EXPECT_NEAR(pdf, ls.pdf, 1e-3f * ls.pdf);
    EXPECT_NEAR(le.x, ls.radiance.x, 1e-3f * ls.radiance.x);
    // A surface nearer than the disc hides it.
    EXPECT_FALSE(lights.hitSpotDisk(p, ls.direction, 0.5f * ls.distance, le, pdf));
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(SpotDisk, ATinyDiscIsThePointSpot) {
  const glm::vec3 p(0.9f, 0.0f, 0.2f);
  SpotLight point = discSpot(0.0f);
  const LightSampler pointLights(sceneWith(point));
  LightSample ls;
  ASSERT_TRUE(pointLights.sample(p, 0.5f, glm::vec2(0.5f), ls));
  EXPECT_TRUE(ls.delta);  // radius 0: the point spot's record
  EXPECT_FALSE(pointLights.hasSpotDisks());
  const double expected = ls.radiance.x * ls.direction.y;
  const LightSampler tiny(sceneWith(discSpot(1e-3f)));
  const Estimate e = irradianceByLightSampling(tiny, p, 2000, 5);
  EXPECT_NEAR(e.mean, expected, 2e-3 * expected);
}

// max_depth 1 with a single surface: direct light only, from the disc's NEE samples and the
// BSDF rays that hit it, MIS-combined. A spot 0.3 below a ceiling points up at it with a disc of
// radius 1, so near the light the disc fills much of the ceiling's lower hemisphere and BSDF
// hits carry a good share of the MIS weight (the test fails without them). A narrow camera to
// the side sees a patch of the ceiling 5 mm wide beside the light (its rays pass beside the
// disc); the image mean must be ρ/π times the irradiance at the patch's centre, which the light
// sampler integrates here. Tolerance: four standard errors of the difference: the rendered
// mean's, from the pixels' spread (which also holds the irradiance's variation over the patch,
// so it over-estimates), and the reference's, from its samples.
TEST(SpotDisk, RenderedCeilingReflectsTheIrradiance) {
  const std::string json = R"({
    "camera": {"position": [3, 0.1, 0], "look_at": [0.3, 0.6, 0], "fov_y": 0.1,
               "resolution": [8, 8]},
    "render": {"spp": 256, "max_depth": 1, "seed": 4},
    "materials": {"ceiling": {"type": "diffuse", "base_color": 0.5}},
    "shapes": [{"type": "quad", "material": "ceiling",
                "transform": {"position": [0, 0.6, 0], "rotation_deg": [180, 0, 0], "scale": 8}}],
    "lights": [{"type": "spot", "position": [0, 0.3, 0], "direction": [0, 1, 0],
                "intensity": [5, 4, 3], "inner_cone_angle_deg": 20, "outer_cone_angle_deg": 60,
                "radius": 1}]
  })";
  const Film film = test::renderJson(json);
  SpotLight spot = discSpot(1.0f);
  spot.position = glm::vec3(0.0f, 0.3f, 0.0f);
  spot.direction = glm::vec3(0.0f, 1.0f, 0.0f);
  const LightSampler lights(sceneWith(spot));
  const Estimate e =
      irradianceByLightSampling(lights, glm::vec3(0.3f, 0.6f, 0.0f), 400000, 11, -1.0f);
  const double expected = 0.5 / kPi * e.mean, expectedError = 0.5 / kPi * e.standardError;
  double sum = 0.0, sum2 = 0.0;
  for (const glm::vec3& v : film.beauty) {
    sum += v.x;
    sum2 += double(v.x) * v.x;
  }
  const Estimate rendered = meanOf(sum, sum2, static_cast<int>(film.beauty.size()));
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(rendered.mean, expected, 4.0 * std::hypot(rendered.standardError, expectedError))
      << "rendered " << rendered.mean << " expected " << expected;
}

}  // namespace
}  // namespace tessera
