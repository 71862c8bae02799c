// Energy conservation and reciprocity of the dielectric extras (clear coat, tinted F0,
// thin-walled glass, transmission tint) over random parameter sets, like unit_test's battery
// for the core model.
#include "sphere_quadrature.h"
#include "tessera/materials/bsdf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tessera::mat {
namespace {

using test::Rng;
using test::uniformSphere;

// Core parameters as unit_test draws them, plus the extras.
Bsdf randomCoatedBsdf(Rng& rng) {
  Bsdf b;
  b.baseColor = glm::vec3(rng.uniform(), rng.uniform(), rng.uniform());
  b.roughness = rng.uniform() < 0.1f ? 0.0f : rng.uniform();
  const float m = rng.uniform();
  b.metallic = m < 0.3f ? 0.0f : (m < 0.6f ? 1.0f : rng.uniform());
  const float s = rng.uniform();
  b.specular = s < 0.2f ? 0.0f : (s < 0.6f ? 0.04f : rng.uniform());
  const float t = rng.uniform();
  b.transmission = t < 0.5f ? 0.0f : (t < 0.8f ? 1.0f : rng.uniform());
  b.ior = 1.05f + 1.45f * rng.uniform();
  b.energyCompensation = rng.uniform() < 0.7f;
  b.clearcoat = rng.uniform() < 0.3f ? 1.0f : rng.uniform();
  b.clearcoatRoughness = rng.uniform() < 0.2f ? 0.0f : rng.uniform();
  b.specularTint = glm::vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 1.5f;
  b.thinWalled = rng.uniform() < 0.5f;
  b.transmissionTint = glm::vec3(rng.uniform(), rng.uniform(), rng.uniform());
  return b;
}

// No configuration reflects + transmits more than it receives: 5 standard errors of the
// estimator plus the documented table error (3.4e-3); the radiance factor (eta_wo / eta_wi)^2
// of solid refraction is divided out, a thin sheet has none.
TEST(MaterialsEnergy, CoatedRandomConfigurationsNeverExceedOne) {
  Rng rng(4242);
  constexpr int kConfigs = 500, kSamples = 4000;
  for (int c = 0; c < kConfigs; ++c) {
    const Bsdf b = randomCoatedBsdf(rng);
    glm::vec3 wo = uniformSphere(rng);
    if (b.transmission == 0.0f) wo.z = std::abs(wo.z);
    if (std::abs(wo.z) < 1e-3f) continue;
    const float etaWo = wo.z > 0.0f || b.thinWalled ? 1.0f : b.ior;
    glm::dvec3 sum(0.0), sum2(0.0);
    for (int k = 0; k < kSamples; ++k) {
      BsdfSample s;
      if (!sampleBsdf(b, wo, rng.uniform(), rng.uniform2(), s)) continue;
      glm::dvec3 w = glm::dvec3(s.weight);
      if (s.wi.z * wo.z < 0.0f) {
        const double etaWi = s.wi.z > 0.0f || b.thinWalled ? 1.0 : b.ior;
        w *= (etaWi / etaWo) * (etaWi / etaWo);
      }
      sum += w;
      sum2 += w * w;
    }
    for (int ch = 0; ch < 3; ++ch) {
      const double mean = sum[ch] / kSamples;
      const double se = std::sqrt(std::max(0.0, sum2[ch] / kSamples - mean * mean) / kSamples);
      ASSERT_LE(mean, 1.0 + 5.0 * se + 3.4e-3)
          << "config " << c << " channel " << ch << " clearcoat " << b.clearcoat << " r "
          << b.clearcoatRoughness << " thin " << b.thinWalled << " wo.z " << wo.z;
    }
  }
}

// f(wo, wi) = f(wi, wo) for reflection, and a thin sheet is the same seen from below.
TEST(MaterialsEnergy, CoatedReflectionIsReciprocal) {
  Rng rng(778);
  for (int c = 0; c < 2000; ++c) {
    const Bsdf b = randomCoatedBsdf(rng);
    glm::vec3 wo = uniformSphere(rng), wi = uniformSphere(rng);
    wo.z = std::abs(wo.z);
    wi.z = std::abs(wi.z);
    const glm::vec3 a = evalBsdf(b, wo, wi), r = evalBsdf(b, wi, wo);
    for (int ch = 0; ch < 3; ++ch) {
      ASSERT_NEAR(a[ch], r[ch], 2e-4f * std::max(a[ch], r[ch]) + 1e-6f) << "config " << c;
    }
    // A thin sheet is the same from below.
    if (b.thinWalled) {
      const glm::vec3 below = evalBsdf(b, -wo, -wi);
      for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(below[ch], a[ch]) << "config " << c;
    }
  }
}

}  // namespace
}  // namespace tessera::mat
