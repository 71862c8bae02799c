// White-furnace tests of the GGX lobes, unit level (no renderer). The directional albedo
// E(mu) = int f(wo, wi) cos(theta_i) dwi is computed two independent ways:
//  - our own cubature of evalBsdf over the hemisphere (sphere_quadrature.h), and
//  - Monte Carlo with sampleBsdf (mean of f cos / pdf), checked against the cubature within
//    4 standard errors of the estimator, fixed seeds.
// Published single-scattering albedos of a GGX conductor with F = 1 (Kulla & Conty 2017 /
// Fdez-Aguera 2019 tables; r = i/31 grid): E(1, 1) = 0.3069, E(1, 16/31) = 0.9039,
// E(15/31, 1) = 0.4578. The r of these tables is the PERCEPTUAL roughness, alpha = r^2:
// alpha = r gives E(1, 16/31) = 0.672 instead (RoughnessConventionOfPublishedTables).
#include "sphere_quadrature.h"
#include "tessera/materials/bsdf.h"
#include "tessera/materials/energy_compensation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace tessera::mat {
namespace {

Bsdf whiteConductor(float roughness, bool compensate) {
  Bsdf b;
  b.baseColor = glm::vec3(1.0f);  // Schlick with F0 = 1 is F = 1
  b.metallic = 1.0f;
  b.roughness = roughness;
  b.energyCompensation = compensate;
  return b;
}

glm::vec3 directionFromMu(double mu) {
  return glm::vec3(static_cast<float>(std::sqrt(1.0 - mu * mu)), 0.0f, static_cast<float>(mu));
}

// Cubature of f cos over the upper hemisphere (red channel), with its error bound.
double albedoByCubature(const Bsdf& b, const glm::vec3& wo, double& errorBound) {
  auto integrand = [&](const glm::vec3& wi) {
    return static_cast<double>(evalBsdf(b, wo, wi).x) * std::max(0.0f, wi.z);
  };
  errorBound = 0.0;
  return test::integrateSphere(integrand, true, 8, 16, 1e-8, errorBound);
}

struct Estimate {
  double mean = 0.0;
  double standardError = 0.0;
};

// Monte Carlo with the BSDF's own sampler: a failed sample contributes 0.
Estimate albedoByMonteCarlo(const Bsdf& b, const glm::vec3& wo, int n, uint64_t seed) {
  test::Rng rng(seed);
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    BsdfSample s;
    double w = 0.0;
    const float uLobe = rng.uniform();
    const glm::vec2 u = rng.uniform2();
    if (sampleBsdf(b, wo, uLobe, u, s)) w = s.f.x * std::abs(s.wi.z) / s.pdf;
    sum += w;
    sum2 += w * w;
  }
  Estimate e;
  e.mean = sum / n;
  e.standardError = std::sqrt(std::max(0.0, sum2 / n - e.mean * e.mean) / (n - 1));
  return e;
}

constexpr int kMcSamples = 200000;

struct PublishedPoint {
  double mu, r, albedo;
};
constexpr PublishedPoint kPublished[] = {
    {1.0, 1.0, 0.3069}, {1.0, 16.0 / 31.0, 0.9039}, {15.0 / 31.0, 1.0, 0.4578}};

TEST(MaterialsFurnace, PublishedSingleScatteringAlbedo) {
  uint64_t seed = 1;
  for (const PublishedPoint& p : kPublished) {
    SCOPED_TRACE(testing::Message() << "mu=" << p.mu << " r=" << p.r);
    const Bsdf b = whiteConductor(static_cast<float>(p.r), false);
    const glm::vec3 wo = directionFromMu(p.mu);
    double err = 0.0;
    const double quad = albedoByCubature(b, wo, err);
    const Estimate mc = albedoByMonteCarlo(b, wo, kMcSamples, seed++);
    const double table = albedoE1(static_cast<float>(p.mu), static_cast<float>(p.r));
    std::printf(
        "[furnace] mu=%.4f r=%.4f published=%.4f cubature=%.5f (+-%.1e) "
        "MC=%.5f (se %.1e) table=%.5f\n",
        p.mu, p.r, p.albedo, quad, err, mc.mean, mc.standardError, table);
    EXPECT_NEAR(quad, p.albedo, 0.005 * p.albedo);
    EXPECT_NEAR(mc.mean, quad, 4.0 * mc.standardError + err);
    EXPECT_NEAR(table, p.albedo, 0.005 * p.albedo);
  }
}

TEST(MaterialsFurnace, RoughnessConventionOfPublishedTables) {
  // Point (mu = 1, r = 16/31) under both readings of r.
  const glm::vec3 wo = directionFromMu(1.0);
  const float r = 16.0f / 31.0f;
  double err = 0.0;
  const double perceptual = albedoByCubature(whiteConductor(r, false), wo, err);  // alpha = r^2
  const double linear =
      albedoByCubature(whiteConductor(std::sqrt(r), false), wo, err);  // alpha = r
  std::printf("[furnace] E(1, 16/31): alpha = r^2 -> %.5f, alpha = r -> %.5f (published 0.9039)\n",
              perceptual, linear);
  EXPECT_NEAR(perceptual, 0.9039, 0.005 * 0.9039);
  EXPECT_GT(std::abs(linear - 0.9039), 0.05);
  // The same reading agrees with the direct quadrature used to build the tables.
  EXPECT_NEAR(integrateGgxAlbedo(1.0f, r * r, 256), 0.9039, 0.005 * 0.9039);
}

TEST(MaterialsFurnace, CompensatedConductorKeepsAllEnergy) {
  uint64_t seed = 100;
  for (double mu : {0.1, 0.35, 0.7, 1.0}) {
    for (float r : {0.2f, 0.45f, 0.7f, 1.0f}) {
      SCOPED_TRACE(testing::Message() << "mu=" << mu << " r=" << r);
      const Bsdf b = whiteConductor(r, true);
      const glm::vec3 wo = directionFromMu(mu);
      double err = 0.0;
      const double quad = albedoByCubature(b, wo, err);
      const Estimate mc = albedoByMonteCarlo(b, wo, kMcSamples, seed++);
      const double single = albedoByCubature(whiteConductor(r, false), wo, err);
      std::printf(
          "[furnace] compensated mu=%.2f r=%.2f single=%.4f compensated=%.5f MC=%.5f "
          "(se %.1e)\n",
          mu, r, single, quad, mc.mean, mc.standardError);
      EXPECT_NEAR(quad, 1.0, 0.01);
      EXPECT_NEAR(mc.mean, quad, 4.0 * mc.standardError + err);
    }
  }
}

// The dielectric base (coat over Lambert) with a white base is a white furnace too: the coat
// reflects Es(mu) and the base exactly the rest, (1 - Es(mu)) (see lobes.h).
TEST(MaterialsFurnace, WhitePlasticKeepsAllEnergy) {
  uint64_t seed = 200;
  for (double mu : {0.2, 0.6, 1.0}) {
    for (float r : {0.0f, 0.3f, 0.8f}) {
      SCOPED_TRACE(testing::Message() << "mu=" << mu << " r=" << r);
      Bsdf b;
      b.baseColor = glm::vec3(1.0f);
      b.specular = 0.04f;
      b.roughness = r;
      const Estimate mc = albedoByMonteCarlo(b, directionFromMu(mu), kMcSamples, seed++);
      EXPECT_NEAR(mc.mean, 1.0, 0.01 + 4.0 * mc.standardError);
    }
  }
}

// A white base under a white clear coat must not gain energy: the coat reflects c Ec(mu_o) and
// what it lets through is at most (1 - c Ec(mu_o)) times the base's albedo (bsdf.h). The
// estimate includes the coat's delta samples (mirror coat); the bound allows 4 standard errors
// plus the energy tables' interpolation error (< 1e-3, unit_test). A rough coat (no multiple
// scattering) loses a little energy, never more than the coat's own loss of a few percent.
TEST(MaterialsFurnace, WhiteClearcoatDoesNotGainEnergy) {
  uint64_t seed = 300;
  for (double mu : {0.15, 0.5, 1.0}) {
    for (float coatRoughness : {0.0f, 0.3f, 0.8f}) {
      for (float baseRoughness : {0.2f, 0.8f}) {
        SCOPED_TRACE(testing::Message()
                     << "mu=" << mu << " coat r=" << coatRoughness << " base r=" << baseRoughness);
        Bsdf b;
        b.baseColor = glm::vec3(1.0f);
        b.specular = 0.04f;
        b.roughness = baseRoughness;
        b.clearcoat = 1.0f;
        b.clearcoatRoughness = coatRoughness;
        const Estimate mc = albedoByMonteCarlo(b, directionFromMu(mu), kMcSamples, seed++);
        std::printf("[furnace] clearcoat mu=%.2f coat r=%.1f base r=%.1f albedo=%.5f (se %.1e)\n",
                    mu, coatRoughness, baseRoughness, mc.mean, mc.standardError);
        EXPECT_LE(mc.mean, 1.0 + 4.0 * mc.standardError + 1e-3);
        EXPECT_GT(mc.mean, 0.85);
      }
    }
  }
}

// The same white clear-coated plastic two independent ways: cubature of evalBsdf and Monte
// Carlo with sampleBsdf agree (rough coat: no delta part for the cubature to miss).
TEST(MaterialsFurnace, ClearcoatSamplingMatchesEvaluation) {
  uint64_t seed = 400;
  for (double mu : {0.3, 0.9}) {
    SCOPED_TRACE(mu);
    Bsdf b;
    b.baseColor = glm::vec3(0.9f, 0.2f, 0.1f);
    b.specular = 0.04f;
    b.roughness = 0.7f;
    b.clearcoat = 0.8f;
    b.clearcoatRoughness = 0.3f;
    const glm::vec3 wo = directionFromMu(mu);
    double err = 0.0;
    const double quad = albedoByCubature(b, wo, err);
    const Estimate mc = albedoByMonteCarlo(b, wo, kMcSamples, seed++);
    EXPECT_NEAR(mc.mean, quad, 4.0 * mc.standardError + err);
  }
}

// Smooth thin-walled white glass only reflects or transmits: every sample carries weight 1.
TEST(MaterialsFurnace, WhiteThinWalledGlassKeepsAllEnergy) {
  uint64_t seed = 500;
  for (double mu : {0.2, 0.7, -0.5}) {
    Bsdf b;
    b.baseColor = glm::vec3(1.0f);
    b.transmission = 1.0f;
    b.roughness = 0.0f;
    b.thinWalled = true;
    const Estimate mc = albedoByMonteCarlo(b, directionFromMu(mu), 10000, seed++);
    EXPECT_NEAR(mc.mean, 1.0, 1e-5);
  }
}

}  // namespace
}  // namespace tessera::mat
