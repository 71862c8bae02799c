// Piecewise-constant distributions and the environment light's pdf (label: unit).
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/renderer/render/distribution.h"
#include "tessera/renderer/render/environment_light.h"
#include "tessera/renderer/render/sampler.h"

namespace tessera {
namespace {

TEST(Distribution1D, DiscreteFrequenciesMatchWeights) {
  const Distribution1D d({1.0f, 0.0f, 3.0f});
  PathSampler rng(1, 2, 3);
  int counts[3] = {0, 0, 0};
  const int n = 40000;
  for (int i = 0; i < n; ++i) ++counts[d.sampleDiscrete(rng.uniform())];
  EXPECT_EQ(counts[1], 0);
  // Binomial standard deviation sqrt(n p (1-p)) = 86.6 for p = 1/4: allow 5 sigma.
  EXPECT_NEAR(counts[0], n / 4, 5 * std::sqrt(n * 0.25 * 0.75));
  EXPECT_FLOAT_EQ(d.pmf(2), 0.75f);
}

TEST(Distribution2D, PdfMatchesSampleAndIntegratesToOne) {
  std::vector<float> w(8 * 4);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 1.0f + static_cast<float>(i % 5);
  const Distribution2D d(w, 8, 4);
  PathSampler rng(4, 5, 6);
  for (int i = 0; i < 1000; ++i) {
    float pdf = 0.0f;
    const glm::vec2 p = d.sample(rng.uniform2(), &pdf);
    EXPECT_NEAR(pdf, d.pdf(p), 1e-4f * pdf);
  }
  double integral = 0.0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) integral += d.pdf({(x + 0.5f) / 8, (y + 0.5f) / 4}) / 32.0;
  EXPECT_NEAR(integral, 1.0, 1e-5);
}

TEST(EnvironmentLight, MapSamplingPdfIsConsistentAndNormalised) {
  // A 16x8 map with one bright texel: sampled directions must carry the pdf pdf() reports, and
  // the pdf must integrate to one over the sphere.
  std::vector<float> pixels(16 * 8 * 3, 0.1f);
  for (int c = 0; c < 3; ++c) pixels[(3 * 16 + 5) * 3 + c] = 50.0f;
  tex::TextureDesc desc;
  auto map = tex::Texture::fromPixels(16, 8, 3, pixels.data(), desc);
  const EnvironmentLight env(glm::vec3(1.0f), map, 30.0f);
  PathSampler rng(9, 9, 9);
  for (int i = 0; i < 500; ++i) {
    glm::vec3 dir;
    float pdf = 0.0f;
    const glm::vec3 L = env.sample(rng.uniform2(), &dir, &pdf);
    EXPECT_NEAR(glm::length(dir), 1.0f, 1e-4f);
    EXPECT_NEAR(pdf, env.pdf(dir), 2e-3f * pdf);
    EXPECT_EQ(L, env.radiance(dir));
  }
  // Monte Carlo integral of pdf over the sphere with uniform directions: E[pdf * 4pi] = 1.
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f - 2.0f * rng.uniform();
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 6.2831853f * rng.uniform();
    sum += env.pdf({r * std::cos(phi), z, r * std::sin(phi)}) * 4.0 * 3.14159265358979;
  }
  EXPECT_NEAR(sum / n, 1.0, 0.03);
}

}  // namespace
}  // namespace tessera
