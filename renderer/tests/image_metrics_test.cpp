// Unit tests of renderer/render/image_metrics: RMSE, the orthonormal DCT and the
// high-frequency error built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tessera/renderer/render/image_metrics.h"

namespace tessera {
namespace {

Film constantFilm(int w, int h, glm::vec3 c) {
  Film f(w, h);
  for (auto& p : f.beauty) p = c;
  return f;
}

Plane randomPlane(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Plane p(w, h);
  for (float& v : p.values) v = u(rng);
  return p;
}

double energy(const Plane& p) {
  double e = 0.0;
  for (float v : p.values) e += static_cast<double>(v) * v;
  return e;
}

TEST(ImageMetrics, RmseOfKnownDifferences) {
  const Film a = constantFilm(4, 3, glm::vec3(1.0f)), b = constantFilm(4, 3, glm::vec3(0.0f));
  EXPECT_DOUBLE_EQ(rmse(a, b), 1.0);
  EXPECT_DOUBLE_EQ(rmse(a, a), 0.0);
  // One channel off by 1 everywhere: mean squared error over three channels is 1/3.
  const Film c = constantFilm(4, 3, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NEAR(rmse(c, b), std::sqrt(1.0 / 3.0), 1e-12);
  EXPECT_THROW(rmse(a, constantFilm(3, 4, glm::vec3(0.0f))), std::invalid_argument);
}

TEST(ImageMetrics, ErrorPlanesAndMagnitude) {
  Film a = constantFilm(2, 2, glm::vec3(0.5f)), b = constantFilm(2, 2, glm::vec3(0.5f));
  a.beauty[a.index(1, 0)] = glm::vec3(0.5f, 1.5f, 0.5f);
  const Plane g = errorPlane(a, b, 1);
  EXPECT_FLOAT_EQ(g.at(1, 0), 1.0f);
  EXPECT_FLOAT_EQ(g.at(0, 0), 0.0f);
  const Plane m = errorMagnitude(a, b);
  EXPECT_NEAR(m.at(1, 0), std::sqrt(1.0f / 3.0f), 1e-6f);
  EXPECT_FLOAT_EQ(m.at(0, 1), 0.0f);
}

// The DCT is orthonormal: energy is preserved (Parseval), also for non-square, odd sizes.
TEST(ImageMetrics, DctPreservesEnergy) {
  for (auto [w, h] : {std::pair{16, 8}, std::pair{13, 7}, std::pair{1, 5}}) {
    const Plane p = randomPlane(w, h, static_cast<unsigned>(w * 31 + h));
    EXPECT_NEAR(energy(dct2(p)), energy(p), 1e-5 * energy(p)) << w << "x" << h;
  }
}

TEST(ImageMetrics, DctOfConstantIsDcOnly) {
  const Plane p(8, 4, 2.0f);
  const Plane c = dct2(p);
  EXPECT_NEAR(c.at(0, 0), 2.0 * std::sqrt(32.0), 1e-5);
  for (int l = 0; l < 4; ++l) {
    for (int k = 0; k < 8; ++k) {
      if (k || l) {
        EXPECT_NEAR(c.at(k, l), 0.0f, 1e-5f);
      }
    }
  }
}

// A DCT basis image lands in exactly one coefficient, at frequency k / 2W.
TEST(ImageMetrics, DctBasisImageIsOneCoefficient) {
  const int w = 32, h = 16, k0 = 5, l0 = 3;
  Plane p(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      p.at(x, y) = static_cast<float>(std::cos(std::numbers::pi * (x + 0.5) * k0 / w) *
                                      std::cos(std::numbers::pi * (y + 0.5) * l0 / h));
  const Plane c = dct2(p);
  EXPECT_NEAR(c.at(k0, l0) * c.at(k0, l0), energy(p), 1e-4 * energy(p));
  EXPECT_NEAR(dctFrequency(k0, l0, w, h), std::hypot(5.0 / 64.0, 3.0 / 32.0), 1e-12);
}

TEST(ImageMetrics, HighFrequencyEnergySplitsBySpectrum) {
  const int w = 40, h = 24;
  Plane pixelChecker(w, h), slowWave(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      pixelChecker.at(x, y) = ((x + y) % 2) ? 1.0f : -1.0f;  // at the Nyquist frequency
      slowWave.at(x, y) = static_cast<float>(std::cos(std::numbers::pi * (x + 0.5) * 2 / w));
    }
  }
  EXPECT_NEAR(highFrequencyEnergy(pixelChecker, -1.0), energy(pixelChecker),
              1e-4 * energy(pixelChecker));
  // (-1)^(x+y) is not exactly a DCT-II basis image; 99.97 % of its energy lands above 0.25.
  EXPECT_NEAR(highFrequencyEnergy(pixelChecker, 0.25), energy(pixelChecker),
              1e-3 * energy(pixelChecker));
  EXPECT_NEAR(highFrequencyEnergy(slowWave, 0.25), 0.0, 1e-6 * energy(slowWave));
  EXPECT_NEAR(highFrequencyEnergy(slowWave, 0.0), energy(slowWave), 1e-4 * energy(slowWave));
}

// White noise: the energy above a radial cut-off is the fraction of the (k, l) grid outside the
// quarter disc of radius f_c in [0, 0.5)^2, i.e. about 1 - pi f_c^2 for f_c <= 0.5.
TEST(ImageMetrics, HighFrequencyFractionOfWhiteNoise) {
  const Plane p = randomPlane(64, 64, 7);
  const double fraction = highFrequencyEnergy(p, 0.25) / energy(p);
  EXPECT_NEAR(fraction, 1.0 - std::numbers::pi * 0.25 * 0.25, 0.03);
}

TEST(ImageMetrics, HighFrequencyRmseBoundedByRmse) {
  Film a(24, 16), b(24, 16);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (std::size_t i = 0; i < a.beauty.size(); ++i) {
    a.beauty[i] = glm::vec3(u(rng), u(rng), u(rng));
    b.beauty[i] = glm::vec3(u(rng), u(rng), u(rng));
  }
  const double total = rmse(a, b);
  EXPECT_NEAR(highFrequencyRmse(a, b, -1.0), total, 1e-5 * total);
  const double high = highFrequencyRmse(a, b, 0.25);
  EXPECT_LT(high, total);
  EXPECT_GT(high, 0.5 * total);  // white noise: ~80 % of the energy, ~90 % of the RMSE
  // A constant offset is all DC: no high-frequency error at all.
  const Film c = constantFilm(24, 16, glm::vec3(0.3f)), d = constantFilm(24, 16, glm::vec3(0.1f));
  EXPECT_NEAR(highFrequencyRmse(c, d, 0.01), 0.0, 1e-6);
}

TEST(ImageMetrics, Percentile) {
  Plane p(10, 1);
  for (int i = 0; i < 10; ++i) p.values[i] = static_cast<float>(9 - i);
  EXPECT_FLOAT_EQ(percentile(p, 0.0), 0.0f);
  EXPECT_FLOAT_EQ(percentile(p, 1.0), 9.0f);
  EXPECT_FLOAT_EQ(percentile(p, 0.5), 5.0f);  // nearest rank of 4.5 rounds up
}

}  // namespace
}  // namespace tessera
