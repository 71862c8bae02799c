// Chi-square goodness-of-fit of sampleBsdf against pdfBsdf for every lobe (the method of
// Mitsuba's and pbrt's BSDF tests): 10^5 samples per case are binned on the sphere in
// (cos theta, phi) cells; expected counts come from integrating pdfBsdf over each cell by
// adaptive cubature; cells expecting < 5 samples are pooled; one extra cell holds the samples
// that are delta or were absorbed (sampleBsdf returned false), expecting N (1 - int pdf).
// Significance 0.01 for the whole battery with the Sidak correction 1 - (1 - 0.01)^(1/m).
// Cases cover Lambert, plastic (also with a tinted F0), conductors, solid and thin-walled glass
// and the clear coat (rough and mirror, over plastic and over every lobe at once).
// Each case also checks that sample's f and pdf equal evalBsdf / pdfBsdf at the sampled wi,
// and that int pdf <= 1 (= 1 for lobes that never absorb) within the cubature's error bound.
#include "sphere_quadrature.h"
#include "tessera/materials/bsdf.h"
#include "tessera/materials/microfacet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace tessera::mat {
namespace {

using test::kPiD;

constexpr int kSamples = 100000;
constexpr int kZRes = 20;    // cos theta cells over [-1, 1]; z = 0 is a cell boundary
constexpr int kPhiRes = 40;  // phi cells over [0, 2 pi)
// Cubature tolerance of a top-level cell, in samples: a small fraction of the count's standard
// deviation sqrt(E), so the cubature error adds < 0.1 % to the expected chi2 of a cell.
constexpr double kCountTolSigma = 0.03;
constexpr double kCountTolFloor = 0.01;
constexpr double kSignificance = 0.01;

struct Chi2Case {
  std::string group;
  std::string name;
  Bsdf bsdf;
  double thetaO;      // degrees; > 90 puts wo inside (below the surface)
  bool neverAbsorbs;  // the sampler never fails, so int pdf = 1
};

Bsdf conductor(float roughness, bool compensate) {
  Bsdf b;
  b.baseColor = glm::vec3(0.95f, 0.64f, 0.54f);
  b.metallic = 1.0f;
  b.roughness = roughness;
  b.energyCompensation = compensate;
  return b;
}

Bsdf plastic(float roughness) {
  Bsdf b;
  b.baseColor = glm::vec3(0.6f, 0.2f, 0.1f);
  b.specular = 0.04f;
  b.roughness = roughness;
  return b;
}

Bsdf glass(float roughness) {
  Bsdf b;
  b.baseColor = glm::vec3(1.0f);
  b.transmission = 1.0f;
  b.ior = 1.5f;
  b.roughness = roughness;
  return b;
}

Bsdf mixed(float roughness) {
  Bsdf b;
  b.baseColor = glm::vec3(0.5f, 0.7f, 0.9f);
  b.metallic = 0.3f;
  b.transmission = 0.5f;
  b.specular = 0.5f;
  b.roughness = roughness;
  return b;
}

// A rough red plastic under a clear coat of the given roughness (0 = a mirror coat, whose
// samples are delta).
Bsdf clearcoated(float coatRoughness) {
  Bsdf b = plastic(0.7f);
  b.clearcoat = 1.0f;
  b.clearcoatRoughness = coatRoughness;
  return b;
}

// Every lobe at once (metal, tinted coat over Lambert, glass) under a partial clear coat.
Bsdf clearcoatedMixed(float roughness) {
  Bsdf b = mixed(roughness);
  b.specularTint = glm::vec3(1.0f, 0.5f, 0.2f);
  b.clearcoat = 0.6f;
  b.clearcoatRoughness = 0.25f;
  return b;
}

Bsdf thinGlass(float roughness) {
  Bsdf b = glass(roughness);
  b.thinWalled = true;
  b.baseColor = glm::vec3(0.9f, 0.8f, 0.5f);
  return b;
}

// The whole battery (its size enters the Sidak correction).
const std::vector<Chi2Case>& battery() {
  static const std::vector<Chi2Case> cases = [] {
    std::vector<Chi2Case> v;
    const float roughnesses[] = {0.1f, 0.3f, 0.6f, 1.0f};
    const double outside[] = {5.0, 45.0, 80.0};
    const double inside[] = {175.0, 150.0, 120.0};  // 120: beyond the critical angle (TIR)
    auto add = [&](const std::string& group, const Bsdf& b, double theta, bool never) {
      char name[96];
      std::snprintf(name, sizeof(name), "%s r=%.1f theta=%.0f", group.c_str(), b.roughness, theta);
      v.push_back({group, name, b, theta, never});
    };
    for (double t : outside) add("lambert", makeDiffuse(glm::vec3(0.7f)), t, true);
    for (double t : outside) add("smooth_plastic", plastic(0.0f), t, false);
    for (double t : outside) add("clearcoat", clearcoated(0.0f), t, false);
    for (float r : roughnesses) {
      for (double t : outside) {
        add("clearcoat", clearcoated(r), t, false);
        add("clearcoat_mixed", clearcoatedMixed(r), t, false);
        add("thin_glass", thinGlass(r), t, false);
      }
      for (double t : inside) add("thin_glass", thinGlass(r), t, false);
      for (double t : outside) {
        add("conductor", conductor(r, false), t, false);
        add("conductor_ms", conductor(r, true), t, false);
        add("plastic", plastic(r), t, false);
        add("glass", glass(r), t, false);
        add("mixed", mixed(r), t, false);
      }
      for (double t : inside) add("glass_inside", glass(r), t, false);
    }
    return v;
  }();
  return cases;
}

// Regularised upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a): power series of P for
// x < a + 1, Legendre's continued fraction for Q otherwise (evaluated by the modified Lentz
// method). The chi-square p-value with k degrees of freedom is Q(k/2, chi2/2).
double gammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double logPrefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000 && term > sum * 1e-16; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return std::max(0.0, 1.0 - sum * std::exp(logPrefix));
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(logPrefix) * h;
}

struct Cell {
  double expected = 0.0;
  double observed = 0.0;
  int index = -1;  // iz * kPhiRes + iphi; the extra (delta/absorbed) cell is kZRes * kPhiRes
};

// Pearson's statistic after pooling cells that expect < 5 samples (pbrt / Mitsuba rule). A cell
// with (numerically) zero expectation but observations makes the test fail outright.
double pValue(std::vector<Cell> cells, int& dof, std::string& why) {
  std::sort(cells.begin(), cells.end(),
            [](const Cell& a, const Cell& b) { return a.expected < b.expected; });
  std::vector<Cell> used;
  Cell pooled;
  for (const Cell& c : cells) {
    if (c.expected < 1e-6 && c.observed > 0) {
      why = "samples in cell " + std::to_string(c.index) + " of zero probability (expected " +
            std::to_string(c.expected) + ", observed " + std::to_string(c.observed) + ")";
      dof = 0;
      return 0.0;
    }
    if (c.expected < 5.0) {
      pooled.expected += c.expected;
      pooled.observed += c.observed;
    } else {
      used.push_back(c);
    }
  }
  if (pooled.expected >= 5.0 || used.empty()) {
    used.push_back(pooled);
  } else if (pooled.expected > 0.0 || pooled.observed > 0.0) {
    used.front().expected += pooled.expected;  // merge into the smallest proper cell
    used.front().observed += pooled.observed;
  }
  double chi2 = 0.0;
  for (const Cell& c : used) {
    const double d = c.observed - c.expected;
    if (c.expected > 0.0) chi2 += d * d / c.expected;
  }
  dof = static_cast<int>(used.size()) - 1;
  if (dof < 1) return 1.0;  // everything in one cell: nothing to test
  return gammaQ(0.5 * dof, 0.5 * chi2);
}

int cellIndex(const glm::vec3& w) {
  const double z = std::clamp(static_cast<double>(w.z), -1.0, 1.0);
  double phi = std::atan2(static_cast<double>(w.y), static_cast<double>(w.x));
  if (phi < 0.0) phi += 2.0 * kPiD;
  const int iz = std::min(static_cast<int>((z + 1.0) * 0.5 * kZRes), kZRes - 1);
  const int ip = std::min(static_cast<int>(phi / (2.0 * kPiD) * kPhiRes), kPhiRes - 1);
  return iz * kPhiRes + ip;
}

bool close(float a, float b) {
  return std::abs(a - b) <= 1e-4f * std::max(std::abs(a), std::abs(b)) + 1e-7f;
}

void runCase(const Chi2Case& c, uint64_t seed) {
  SCOPED_TRACE(c.name);
  const glm::vec3 wo = test::directionFromTheta(c.thetaO);
  std::vector<Cell> cells(kZRes * kPhiRes + 1);
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i].index = static_cast<int>(i);
  test::Rng rng(seed);
  int mismatches = 0;
  for (int k = 0; k < kSamples; ++k) {
    const float uLobe = rng.uniform();
    const glm::vec2 u = rng.uniform2();
    BsdfSample s;
    if (!sampleBsdf(c.bsdf, wo, uLobe, u, s) || s.delta) {
      cells.back().observed += 1.0;  // absorbed or delta: the extra cell
      continue;
    }
    const glm::vec3 f = evalBsdf(c.bsdf, wo, s.wi);
    const float pdf = pdfBsdf(c.bsdf, wo, s.wi);
    if (!close(s.pdf, pdf) || !close(s.f.x, f.x) || !close(s.f.y, f.y) || !close(s.f.z, f.z)) {
      ++mismatches;
    }
    cells[cellIndex(s.wi)].observed += 1.0;
  }
  EXPECT_EQ(mismatches, 0) << "sample's f/pdf differ from eval/pdf";

  // Expected counts: N times the cubature of pdfBsdf over each cell.
  auto pdfOf = [&](const glm::vec3& wi) { return static_cast<double>(pdfBsdf(c.bsdf, wo, wi)); };
  test::CellIntegrator<decltype(pdfOf)> integrator(pdfOf, 12);
  double integral = 0.0, errorBound = 0.0;
  for (int iz = 0; iz < kZRes; ++iz) {
    for (int ip = 0; ip < kPhiRes; ++ip) {
      const double z0 = -1.0 + 2.0 * iz / kZRes, z1 = -1.0 + 2.0 * (iz + 1) / kZRes;
      const double p0 = 2.0 * kPiD * ip / kPhiRes, p1 = 2.0 * kPiD * (ip + 1) / kPhiRes;
      // The tolerance follows a first estimate of the cell's count.
      double ignored = 0.0;
      const double guess = std::max(0.0, integrator.integrate(z0, z1, p0, p1, 1.0, ignored));
      const double tolCount =
          std::max(kCountTolFloor, kCountTolSigma * std::sqrt(guess * kSamples));
      const double v = integrator.integrate(z0, z1, p0, p1, tolCount / kSamples, errorBound);
      cells[iz * kPhiRes + ip].expected = v * kSamples;
      integral += v;
    }
  }
  cells.back().expected = std::max(0.0, 1.0 - integral) * kSamples;

  // int pdf over the sphere: <= 1, and = 1 when nothing is absorbed, within the cubature error.
  const double quadTol = 2.0 * errorBound + 1e-6;
  EXPECT_LE(integral, 1.0 + quadTol);
  if (c.neverAbsorbs) {
    EXPECT_NEAR(integral, 1.0, quadTol);
  }
  // Binomial check of the continuous fraction against the integral (5 sigma).
  const double observedFraction = 1.0 - cells.back().observed / kSamples;
  const double sigma = std::sqrt(std::max(integral * (1.0 - integral), 1e-12) / kSamples);
  EXPECT_NEAR(observedFraction, integral, 5.0 * sigma + quadTol);

  int dof = 0;
  std::string why;
  const double p = pValue(cells, dof, why);
  const double threshold =
      1.0 - std::pow(1.0 - kSignificance, 1.0 / static_cast<double>(battery().size()));
  std::printf("[chi2] %-34s p=%.4f dof=%3d int_pdf=%.6f (+-%.1e) continuous=%.4f\n", c.name.c_str(),
              p, dof, integral, errorBound, observedFraction);
  EXPECT_GT(p, threshold) << why << " (dof " << dof << ")";
}

void runGroup(const std::string& group) {
  const auto& cases = battery();
  int ran = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].group != group) continue;
    runCase(cases[i], 0x9E3779B97F4A7C15ull * (i + 1));
    ++ran;
  }
  EXPECT_GT(ran, 0);
}

TEST(MaterialsChi2, Lambert) {
  runGroup("lambert");
}
TEST(MaterialsChi2, SmoothPlastic) {
  runGroup("smooth_plastic");
}
TEST(MaterialsChi2, Conductor) {
  runGroup("conductor");
}
TEST(MaterialsChi2, ConductorCompensated) {
  runGroup("conductor_ms");
}
TEST(MaterialsChi2, Plastic) {
  runGroup("plastic");
}
TEST(MaterialsChi2, RoughGlass) {
  runGroup("glass");
}
TEST(MaterialsChi2, RoughGlassInside) {
  runGroup("glass_inside");
}
TEST(MaterialsChi2, Mixed) {
  runGroup("mixed");
}
TEST(MaterialsChi2, Clearcoat) {
  runGroup("clearcoat");
}
TEST(MaterialsChi2, ClearcoatOverEveryLobe) {
  runGroup("clearcoat_mixed");
}
TEST(MaterialsChi2, ThinWalledGlass) {
  runGroup("thin_glass");
}

// Smooth thin-walled glass: reflection with the Fresnel probability, transmission straight
// through (wi = -wo) with weight = the tint, no (eta_o / eta_i)^2, alike from both sides.
TEST(MaterialsChi2, SmoothThinGlassPassesStraightThrough) {
  const Bsdf b = thinGlass(0.0f);
  ASSERT_TRUE(isPurelySpecular(b));
  for (double theta : {10.0, 60.0, 170.0, 120.0}) {
    SCOPED_TRACE(theta);
    const glm::vec3 wo = test::directionFromTheta(theta);
    const float fr = fresnelDielectric(std::abs(wo.z), 1.5f);
    test::Rng rng(static_cast<uint64_t>(theta * 1000) + 5);
    int reflected = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      BsdfSample s;
      ASSERT_TRUE(sampleBsdf(b, wo, rng.uniform(), rng.uniform2(), s));
      ASSERT_TRUE(s.delta);
      if (s.wi.z * wo.z > 0.0f) {
        ++reflected;
        EXPECT_NEAR(s.weight.x, 1.0f, 1e-5f);
      } else {
        EXPECT_NEAR(glm::length(s.wi + wo), 0.0f, 1e-6f);  // wi = -wo
        EXPECT_NEAR(s.weight.x, 0.9f, 1e-5f);
        EXPECT_NEAR(s.weight.z, 0.5f, 1e-5f);
      }
    }
    const double sigma = std::sqrt(fr * (1.0 - fr) / n);
    EXPECT_NEAR(static_cast<double>(reflected) / n, fr, 5.0 * sigma + 1e-9);
  }
}

// Smooth glass is purely delta: the reflect/refract choice must follow the Fresnel
// probabilities (5 sigma binomial) and the path weights f |cos| / pdf must be 1 for reflection
// and tint (eta_o / eta_i)^2 for refraction.
TEST(MaterialsChi2, SmoothGlassDeltaChoice) {
  const Bsdf b = glass(0.0f);
  ASSERT_TRUE(isPurelySpecular(b));
  for (double theta : {10.0, 60.0, 170.0, 140.0}) {
    SCOPED_TRACE(theta);
    const glm::vec3 wo = test::directionFromTheta(theta);
    const float fr = fresnelDielectric(wo.z, 1.5f);
    test::Rng rng(static_cast<uint64_t>(theta * 1000));
    int reflected = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      BsdfSample s;
      ASSERT_TRUE(sampleBsdf(b, wo, rng.uniform(), rng.uniform2(), s));
      ASSERT_TRUE(s.delta);
      const float weight = s.f.x * std::abs(s.wi.z) / s.pdf;
      if (s.wi.z * wo.z > 0.0f) {
        ++reflected;
        EXPECT_NEAR(weight, 1.0f, 1e-5f);
        EXPECT_NEAR(s.wi.z, wo.z, 1e-6f);
      } else {
        const float etaRatio = wo.z > 0.0f ? 1.0f / 1.5f : 1.5f;  // eta_o / eta_i
        EXPECT_NEAR(weight, etaRatio * etaRatio, 1e-4f);
      }
      EXPECT_EQ(pdfBsdf(b, wo, s.wi), 0.0f);
    }
    const double sigma = std::sqrt(fr * (1.0 - fr) / n);
    EXPECT_NEAR(static_cast<double>(reflected) / n, fr, 5.0 * sigma + 1e-9);
  }
}

}  // namespace
}  // namespace tessera::mat
