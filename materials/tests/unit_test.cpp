// Unit tests of the materials module: energy conservation over random parameter sets,
// reciprocity, the exact-Lambert contract, table accuracy, mask operations, layer blending,
// normal/bump mapping and the ambient-occlusion mask.
#include "sphere_quadrature.h"
#include "tessera/core/math.h"
#include "tessera/materials/ambient_occlusion.h"
#include "tessera/materials/bsdf.h"
#include "tessera/materials/energy_compensation.h"
#include "tessera/materials/layering.h"
#include "tessera/materials/microfacet.h"
#include "tessera/materials/normal_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace tessera::mat {
namespace {

using test::Rng;
using test::uniformSphere;

Bsdf randomBsdf(Rng& rng) {
  Bsdf b;
  b.baseColor = glm::vec3(rng.uniform(), rng.uniform(), rng.uniform());
  const float pick = rng.uniform();
  b.roughness = pick < 0.1f ? 0.0f : rng.uniform();
  const float m = rng.uniform();
  b.metallic = m < 0.3f ? 0.0f : (m < 0.6f ? 1.0f : rng.uniform());
  const float s = rng.uniform();
  b.specular = s < 0.2f ? 0.0f : (s < 0.6f ? 0.04f : rng.uniform());
  const float t = rng.uniform();
  b.transmission = t < 0.5f ? 0.0f : (t < 0.8f ? 1.0f : rng.uniform());
  b.ior = 1.05f + 1.45f * rng.uniform();
  b.energyCompensation = rng.uniform() < 0.7f;
  return b;
}

// No configuration reflects + transmits more than it receives. For refracted samples the
// radiance factor (eta_wo / eta_wi)^2 is divided out (it compresses radiance, not energy).
// Tolerance: 5 standard errors of the estimator plus the documented table error (3.4e-3).
TEST(MaterialsEnergy, RandomConfigurationsNeverExceedOne) {
  Rng rng(12345);
  constexpr int kConfigs = 1000, kSamples = 4000;
  double worst = -1.0;
  for (int c = 0; c < kConfigs; ++c) {
    const Bsdf b = randomBsdf(rng);
    glm::vec3 wo = uniformSphere(rng);
    if (b.transmission == 0.0f) wo.z = std::abs(wo.z);
    if (std::abs(wo.z) < 1e-3f) continue;
    const float etaWo = wo.z > 0.0f ? 1.0f : b.ior;
    glm::dvec3 sum(0.0), sum2(0.0);
    for (int k = 0; k < kSamples; ++k) {
      BsdfSample s;
      const float uLobe = rng.uniform();
      const glm::vec2 u = rng.uniform2();
      if (!sampleBsdf(b, wo, uLobe, u, s)) continue;
      glm::dvec3 w = glm::dvec3(s.f) * (std::abs(static_cast<double>(s.wi.z)) / s.pdf);
      if (s.wi.z * wo.z < 0.0f) {
        const double etaWi = s.wi.z > 0.0f ? 1.0 : b.ior;
        w *= (etaWi / etaWo) * (etaWi / etaWo);
      }
      sum += w;
      sum2 += w * w;
    }
    for (int ch = 0; ch < 3; ++ch) {
      const double mean = sum[ch] / kSamples;
      const double se = std::sqrt(std::max(0.0, sum2[ch] / kSamples - mean * mean) / kSamples);
      worst = std::max(worst, mean - 1.0 - 5.0 * se);
      ASSERT_LE(mean, 1.0 + 5.0 * se + 3.4e-3)
          << "config " << c << " channel " << ch << " baseColor " << b.baseColor[ch]
          << " roughness " << b.roughness << " metallic " << b.metallic << " specular "
          << b.specular << " transmission " << b.transmission << " ior " << b.ior << " comp "
          << b.energyCompensation << " wo.z " << wo.z;
    }
  }
  std::printf("[energy] max (albedo - 1 - 5 se) over %d configs: %.2e\n", kConfigs, worst);
}

TEST(MaterialsEnergy, ReflectionIsReciprocal) {
  Rng rng(777);
  for (int c = 0; c < 2000; ++c) {
    Bsdf b = randomBsdf(rng);
    if (rng.uniform() < 0.7f) b.transmission = 0.0f;
    glm::vec3 wo = uniformSphere(rng), wi = uniformSphere(rng);
    wo.z = std::abs(wo.z);
    wi.z = std::abs(wi.z);
    const glm::vec3 a = evalBsdf(b, wo, wi), r = evalBsdf(b, wi, wo);
    for (int ch = 0; ch < 3; ++ch) {
      ASSERT_NEAR(a[ch], r[ch], 2e-4f * std::max(a[ch], r[ch]) + 1e-6f) << "config " << c;
    }
  }
}

TEST(MaterialsFastMath, RsqrtWithinOneMillionthOverEveryMagnitude) {
  // fastRsqrt's claim (tessera/core/math.h): relative error below 1e-6 for every positive normal
  // float; checked in double on a geometric sweep of 1e-30 .. 1e30 plus random mantissas.
  Rng rng(11);
  double worst = 0.0;
  for (double x = 1e-30; x < 1e30; x *= 1.0 + 0.25 * rng.uniform()) {
    const float xf = static_cast<float>(x);
    const double exact = 1.0 / std::sqrt(static_cast<double>(xf));
    worst = std::max(worst, std::abs(fastRsqrt(xf) / exact - 1.0));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(MaterialsBsdf, DiffuseIsExactlyLambert) {
  const glm::vec3 albedo(0.7f, 0.5f, 0.25f);
  const Bsdf b = makeDiffuse(albedo);
  Rng rng(3);
  for (int k = 0; k < 1000; ++k) {
    glm::vec3 wo = uniformSphere(rng), wi = uniformSphere(rng);
    wo.z = std::abs(wo.z) + 1e-4f;
    wi.z = std::abs(wi.z) + 1e-4f;
    wo = glm::normalize(wo);
    wi = glm::normalize(wi);
    EXPECT_EQ(evalBsdf(b, wo, wi), albedo * kInvPi);
    EXPECT_EQ(pdfBsdf(b, wo, wi), wi.z * kInvPi);
    BsdfSample s;
    const glm::vec2 u = rng.uniform2();
    ASSERT_TRUE(sampleBsdf(b, wo, rng.uniform(), u, s));
    EXPECT_EQ(s.wi, sampleCosineHemisphere(u));
    EXPECT_EQ(s.f, albedo * kInvPi);
    EXPECT_EQ(s.pdf, s.wi.z * kInvPi);
    EXPECT_FALSE(s.delta);
  }
  EXPECT_FALSE(isPurelySpecular(b));
  EXPECT_EQ(albedoOf(b), albedo);
}

TEST(MaterialsBsdf, DeltaClassification) {
  Bsdf mirror;
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  EXPECT_TRUE(isPurelySpecular(mirror));
  mirror.roughness = 0.2f;
  EXPECT_FALSE(isPurelySpecular(mirror));
  Bsdf coat;
  coat.specular = 0.04f;
  coat.roughness = 0.0f;
  EXPECT_FALSE(isPurelySpecular(coat));  // the diffuse base remains
}

// A smooth conductor is a delta mirror whose path weight is Schlick's F(mu_o).
TEST(MaterialsBsdf, DeltaMirrorWeightIsSchlickFresnel) {
  Bsdf mirror;
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  mirror.baseColor = glm::vec3(0.9f, 0.6f, 0.3f);
  for (double theta : {0.0, 30.0, 60.0, 85.0}) {
    const glm::vec3 wo = test::directionFromTheta(theta);
    BsdfSample s;
    ASSERT_TRUE(sampleBsdf(mirror, wo, 0.5f, glm::vec2(0.3f, 0.7f), s));
    EXPECT_TRUE(s.delta);
    EXPECT_NEAR(s.wi.z, wo.z, 1e-6f);
    EXPECT_NEAR(s.wi.x, -wo.x, 1e-6f);
    const glm::vec3 weight = s.f * std::abs(s.wi.z) / s.pdf;
    const glm::vec3 expected = fresnelSchlick(mirror.baseColor, wo.z);
    EXPECT_NEAR(glm::length(weight - expected), 0.0f, 1e-5f);
    EXPECT_EQ(evalBsdf(mirror, wo, s.wi), glm::vec3(0.0f));
  }
}

// Tables against a fine direct quadrature (256^2) at random points; bounds as documented in
// energy_compensation.h.
TEST(MaterialsEnergyTables, InterpolationErrorWithinDocumentedBounds) {
  Rng rng(99);
  double worstGrazing = 0.0, worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const float mu = k < 40 ? 0.05f * rng.uniform() : 0.05f + 0.95f * rng.uniform();
    const float r = 0.032f + 0.968f * rng.uniform();
    double es = 0.0;
    const double e1 = integrateGgxAlbedo(mu, r * r, 256, &es);
    const double d = std::max(std::abs(e1 - albedoE1(mu, r)), std::abs(es - albedoEs(mu, r)));
    (mu < 0.05f ? worstGrazing : worst) = std::max(mu < 0.05f ? worstGrazing : worst, d);
  }
  std::printf("[tables] max error: %.2e (mu >= 0.05), %.2e (mu < 0.05)\n", worst, worstGrazing);
  EXPECT_LT(worst, 1.2e-3);
  EXPECT_LT(worstGrazing, 3.4e-3);
  // Averages are consistent with the rows: Eavg(1) of alpha = 1 by direct quadrature.
  double direct = 0.0;
  for (int i = 0; i < 64; ++i) {
    const double mu = (i + 0.5) / 64.0;
    direct += 2.0 * integrateGgxAlbedo(static_cast<float>(mu), 1.0f, 64) * mu / 64.0;
  }
  EXPECT_NEAR(averageE1(1.0f), direct, 2e-3);
}

// --- Masks and layers ----------------------------------------------------------------------

TEST(MaterialsMasks, OperationsBehave) {
  const MaskOps identity;
  for (float m : {0.0f, 1e-10f, 0.25f, 0.5f, 0.75f, 1.0f}) EXPECT_EQ(applyMaskOps(identity, m), m);
  EXPECT_EQ(applyMaskOps(identity, -0.5f), 0.0f);
  EXPECT_EQ(applyMaskOps(identity, 1.5f), 1.0f);
  MaskOps inv;
  inv.invert = true;
  EXPECT_FLOAT_EQ(applyMaskOps(inv, 0.3f), 0.7f);
  MaskOps bias;
  bias.bias = 0.8f;  // pushes up, fixes the ends
  EXPECT_GT(applyMaskOps(bias, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(applyMaskOps(bias, 0.5f), 0.8f);  // Schlick: bias_b(1/2) = b
  EXPECT_EQ(applyMaskOps(bias, 0.0f), 0.0f);
  EXPECT_EQ(applyMaskOps(bias, 1.0f), 1.0f);
  MaskOps contrast;
  contrast.contrast = 2.0f;
  EXPECT_FLOAT_EQ(applyMaskOps(contrast, 0.6f), 0.7f);
  EXPECT_EQ(applyMaskOps(contrast, 0.9f), 1.0f);
  MaskOps step;
  step.threshold = 0.4f;
  EXPECT_EQ(applyMaskOps(step, 0.39f), 0.0f);
  EXPECT_EQ(applyMaskOps(step, 0.4f), 1.0f);
  step.thresholdSoftness = 0.2f;
  EXPECT_FLOAT_EQ(applyMaskOps(step, 0.4f), 0.5f);
  EXPECT_EQ(applyMaskOps(step, 0.29f), 0.0f);
  EXPECT_EQ(applyMaskOps(step, 0.51f), 1.0f);
  EXPECT_FLOAT_EQ(multiplyMasks(0.5f, 0.4f), 0.2f);
  EXPECT_FLOAT_EQ(applyMaskOps(identity, 0.5f, 0.4f), 0.2f);
}

Bsdf layerBsdf(float v) {
  Bsdf b;
  b.baseColor = glm::vec3(v, 0.5f * v, 0.1f + v);
  b.roughness = 0.3f * v;
  b.metallic = v;
  b.specular = 0.04f * v;
  b.transmission = 0.0f;
  b.ior = 1.3f + v;
  b.energyCompensation = v > 0.5f;
  b.clearcoat = 0.7f * v;
  b.clearcoatRoughness = 0.9f * v;
  b.specularTint = glm::vec3(0.3f * v, 1.0f, 0.7f);
  b.transmissionTint = glm::vec3(0.1f, 0.9f * v, 1.0f);
  b.thinWalled = v > 0.5f;
  return b;
}

void expectSameBsdf(const Bsdf& a, const Bsdf& b) {
  EXPECT_EQ(a.baseColor, b.baseColor);
  EXPECT_EQ(a.roughness, b.roughness);
  EXPECT_EQ(a.metallic, b.metallic);
  EXPECT_EQ(a.specular, b.specular);
  EXPECT_EQ(a.transmission, b.transmission);
  EXPECT_EQ(a.ior, b.ior);
  EXPECT_EQ(a.energyCompensation, b.energyCompensation);
  EXPECT_EQ(a.clearcoat, b.clearcoat);
  EXPECT_EQ(a.clearcoatRoughness, b.clearcoatRoughness);
  EXPECT_EQ(a.specularTint, b.specularTint);
  EXPECT_EQ(a.transmissionTint, b.transmissionTint);
  EXPECT_EQ(a.thinWalled, b.thinWalled);
}

TEST(MaterialsLayers, MaskZeroAndOneAreExact) {
  const glm::vec3 ref(0.0f, 0.0f, 1.0f);
  std::vector<MaterialLayer> layers(3);
  layers[0] = {layerBsdf(0.9f), glm::normalize(glm::vec3(0.3f, 0.1f, 1.0f)), 0.0f};
  layers[1] = {layerBsdf(0.6f), glm::normalize(glm::vec3(-0.2f, 0.4f, 1.0f)), 0.0f};
  layers[2] = {layerBsdf(0.23f), glm::normalize(glm::vec3(0.05f, -0.3f, 1.0f)), 0.77f};
  BlendedSurface s = blendLayers(layers, ref);  // all masks 0 -> the base
  expectSameBsdf(s.bsdf, layers[2].bsdf);
  EXPECT_EQ(s.normal, layers[2].normal);
  layers[1].mask = 1.0f;  // middle layer fully covers the base
  s = blendLayers(layers, ref);
  expectSameBsdf(s.bsdf, layers[1].bsdf);
  EXPECT_EQ(s.normal, layers[1].normal);
  layers[0].mask = 1.0f;  // top covers everything
  s = blendLayers(layers, ref);
  expectSameBsdf(s.bsdf, layers[0].bsdf);
  EXPECT_EQ(s.normal, layers[0].normal);
}

// The dielectric extras blend like every parameter; untinted layers stay exactly white.
TEST(MaterialsLayers, ClearcoatAndTintsBlend) {
  const glm::vec3 ref(0.0f, 0.0f, 1.0f);
  std::vector<MaterialLayer> layers(2);
  layers[0].bsdf.clearcoat = 1.0f;
  layers[0].bsdf.clearcoatRoughness = 0.4f;
  layers[0].mask = 0.3f;
  BlendedSurface s = blendLayers(layers, ref);
  EXPECT_FLOAT_EQ(s.bsdf.clearcoat, 0.3f);
  EXPECT_FLOAT_EQ(s.bsdf.clearcoatRoughness, 0.12f);
  EXPECT_EQ(s.bsdf.specularTint, glm::vec3(1.0f));
  EXPECT_EQ(s.bsdf.transmissionTint, glm::vec3(1.0f));
  EXPECT_FALSE(s.bsdf.thinWalled);
  layers[0].bsdf.specularTint = glm::vec3(0.0f, 1.0f, 1.0f);
  layers[0].bsdf.thinWalled = true;
  s = blendLayers(layers, ref);
  EXPECT_FLOAT_EQ(s.bsdf.specularTint.x, 0.7f);
  EXPECT_FLOAT_EQ(s.bsdf.specularTint.y, 1.0f);
  EXPECT_TRUE(s.bsdf.thinWalled);
  layers[0].mask = 0.0f;  // invisible: its flag does not count
  EXPECT_FALSE(blendLayers(layers, ref).bsdf.thinWalled);
}

TEST(MaterialsLayers, WeightsAndNormals) {
  const glm::vec3 ref = glm::normalize(glm::vec3(0.2f, -0.1f, 1.0f));
  const Frame f = Frame::fromNormal(ref);
  std::vector<MaterialLayer> layers(2);
  layers[0] = {layerBsdf(1.0f), f.toWorld(glm::normalize(glm::vec3(0.5f, 0.0f, 1.0f))), 0.5f};
  layers[1] = {layerBsdf(0.0f), f.toWorld(glm::normalize(glm::vec3(-0.5f, 0.0f, 1.0f))), 1.0f};
  const auto w = layerWeights(layers);
  EXPECT_FLOAT_EQ(w[0] + w[1], 1.0f);
  const BlendedSurface s = blendLayers(layers, ref);
  EXPECT_FLOAT_EQ(s.bsdf.metallic, 0.5f);
  // Opposite slopes cancel: the blended height field is flat.
  EXPECT_NEAR(glm::dot(s.normal, ref), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(s.normal), 1.0f, 1e-6f);
  // Slopes blend linearly: a quarter of slope 0.8 is slope 0.2.
  layers[0].normal = f.toWorld(glm::normalize(glm::vec3(0.8f, 0.0f, 1.0f)));
  layers[1].normal = ref;
  layers[0].mask = 0.25f;
  const glm::vec3 local = f.toLocal(blendLayers(layers, ref).normal);
  EXPECT_NEAR(local.x / local.z, 0.2f, 1e-5f);
  // Five layers are fine; six or none are an error.
  std::vector<MaterialLayer> five(5), six(6), none;
  EXPECT_NO_THROW(blendLayers(five, ref));
  EXPECT_THROW(blendLayers(six, ref), std::invalid_argument);
  EXPECT_THROW(blendLayers(none, ref), std::invalid_argument);
}

// --- Normal and bump mapping ---------------------------------------------------------------

TEST(MaterialsNormalMapping, DecodeRoundTrip) {
  Rng rng(5);
  for (int k = 0; k < 1000; ++k) {
    glm::vec3 n = uniformSphere(rng);
    n.z = std::abs(n.z);
    for (NormalMapConvention c : {NormalMapConvention::OpenGL, NormalMapConvention::DirectX}) {
      const glm::vec3 rgb = encodeNormalMap(n, c);
      const glm::vec3 back = decodeNormalMap(rgb, c);
      EXPECT_NEAR(glm::length(back - n), 0.0f, 1e-5f);
    }
  }
  // Green up (OpenGL) is green down in DirectX.
  const glm::vec3 up = decodeNormalMap(glm::vec3(0.5f, 1.0f, 0.5f), NormalMapConvention::OpenGL);
  const glm::vec3 dx = decodeNormalMap(glm::vec3(0.5f, 1.0f, 0.5f), NormalMapConvention::DirectX);
  EXPECT_GT(up.y, 0.0f);
  EXPECT_LT(dx.y, 0.0f);
  EXPECT_EQ(decodeNormalMap(glm::vec3(0.5f), NormalMapConvention::OpenGL), glm::vec3(0, 0, 1));
}

TEST(MaterialsNormalMapping, TangentFromUvsAndPerturbation) {
  // A quad in the xy plane, image upright: u grows with +x, v (top row = 0) grows with -y.
  const glm::vec3 p0(0, 1, 0), p1(1, 1, 0), p2(0, 0, 0);
  const glm::vec2 uv0(0, 0), uv1(1, 0), uv2(0, 1);
  const glm::vec3 n(0, 0, 1);
  const TangentFrame tf = tangentFromTriangle(p0, p1, p2, uv0, uv1, uv2, n);
  EXPECT_NEAR(glm::length(tf.tangent - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  // Bitangent = image up = +y here.
  const glm::vec3 b = tf.bitangentSign * glm::cross(n, tf.tangent);
  EXPECT_NEAR(glm::length(b - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  // Mirrored U flips the sign.
  const TangentFrame mirrored =
      tangentFromTriangle(p0, p1, p2, glm::vec2(1, 0), glm::vec2(0, 0), glm::vec2(1, 1), n);
  EXPECT_NEAR(glm::length(mirrored.tangent - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
  EXPECT_EQ(mirrored.bitangentSign, -1.0f);
  // A green-up texel tilts the normal towards image up (+y).
  const glm::vec3 ts = decodeNormalMap(glm::vec3(0.5f, 0.75f, 1.0f), NormalMapConvention::OpenGL);
  const glm::vec3 pn = perturbNormal(n, tf.tangent, tf.bitangentSign, ts);
  EXPECT_GT(pn.y, 0.1f);
  EXPECT_NEAR(pn.x, 0.0f, 1e-6f);
  EXPECT_EQ(perturbNormal(n, tf.tangent, tf.bitangentSign, glm::vec3(0, 0, 1)), n);
  // Degenerate UVs still give an orthonormal tangent.
  const TangentFrame degenerate = tangentFromTriangle(p0, p1, p2, uv0, uv0, uv0, n);
  EXPECT_NEAR(glm::dot(degenerate.tangent, n), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(degenerate.tangent), 1.0f, 1e-6f);
  // Strength 0 flattens, 1 keeps.
  EXPECT_NEAR(glm::length(scaleNormalStrength(ts, 0.0f) - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(scaleNormalStrength(ts, 1.0f) - ts), 0.0f, 1e-6f);
}

TEST(MaterialsNormalMapping, BumpOfALinearHeightField) {
  // Plane z = 0 with p = (u, v, 0); height h = k u makes the surface z = k x, normal (-k, 0, 1).
  const glm::vec3 n(0, 0, 1), dpdu(1, 0, 0), dpdv(0, 1, 0);
  const float k = 0.5f;
  const glm::vec3 expected = glm::normalize(glm::vec3(-k, 0, 1));
  EXPECT_NEAR(glm::length(bumpNormal(n, dpdu, dpdv, k, 0.0f, 1.0f) - expected), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(bumpNormal(n, dpdu, dpdv, 2.0f * k, 0.0f, 0.5f) - expected), 0.0f, 1e-6f);
  EXPECT_EQ(bumpNormal(n, dpdu, dpdv, 0.0f, 0.0f, 1.0f), n);
  // Mirrored parametrisation (dpdv = -y) must give the same geometric answer.
  const glm::vec3 mirrored = bumpNormal(n, dpdu, -dpdv, k, 0.0f, 1.0f);
  EXPECT_NEAR(glm::length(mirrored - expected), 0.0f, 1e-6f);
}

// --- Ambient occlusion ---------------------------------------------------------------------

struct OpenPlane : SceneQuery {
  bool occluded(const glm::vec3&, const glm::vec3&, float) const override { return false; }
};

// An infinite ceiling at height h above the point (normal +z).
struct Ceiling : SceneQuery {
  float h;
  explicit Ceiling(float height) : h(height) {}
  bool occluded(const glm::vec3& o, const glm::vec3& d, float maxDistance) const override {
    if (d.z <= 0.0f) return false;
    return (h - o.z) / d.z < maxDistance;
  }
};

// A box [-a, a]^2 x [0, height] around the point (0, 0, 0): four walls, optionally a lid.
struct Box : SceneQuery {
  float a, height;
  bool lid;
  Box(float halfSize, float hgt, bool withLid) : a(halfSize), height(hgt), lid(withLid) {}
  bool occluded(const glm::vec3& o, const glm::vec3& d, float maxDistance) const override {
    float tWall = 1e30f;
    for (int axis = 0; axis < 2; ++axis) {
      if (d[axis] != 0.0f) tWall = std::min(tWall, ((d[axis] > 0 ? a : -a) - o[axis]) / d[axis]);
    }
    const float tTop = d.z > 0.0f ? (height - o.z) / d.z : 1e30f;
    const float tHit = tWall < tTop ? tWall : (lid ? tTop : 1e30f);
    return tHit < maxDistance;
  }
};

// Jittered stratified numbers: unbiased, with variance no larger than independent sampling, so
// the binomial standard error bounds the estimator's error.
std::vector<glm::vec2> jittered(int side, Rng& rng) {
  std::vector<glm::vec2> u;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      u.emplace_back((i + rng.uniform()) / side, (j + rng.uniform()) / side);
    }
  }
  return u;
}

float binomialTolerance(double p, int n) {
  return static_cast<float>(4.0 * std::sqrt(p * (1.0 - p) / n) + 1e-6);
}

TEST(MaterialsAmbientOcclusion, AnalyticScenes) {
  Rng rng(2024);
  const std::vector<glm::vec2> u = jittered(128, rng);
  const int n = static_cast<int>(u.size());
  const glm::vec3 p(0.0f), nrm(0, 0, 1);
  EXPECT_EQ(ambientOcclusion(OpenPlane(), p, nrm, 1.0f, n, u), 1.0f);
  // Ceiling at h within radius R: rays escape iff cos(theta) < h / R; for cosine-distributed
  // directions P(cos < c) = c^2.
  const float h = 0.5f, radius = 1.0f;
  const float expectedCeiling = (h / radius) * (h / radius);
  EXPECT_NEAR(ambientOcclusion(Ceiling(h), p, nrm, radius, n, u), expectedCeiling,
              binomialTolerance(expectedCeiling, n));
  EXPECT_EQ(ambientOcclusion(Ceiling(h), p, nrm, 0.4f, n, u), 1.0f);  // out of reach
  // Closed box: fully occluded once the radius reaches every wall.
  EXPECT_EQ(ambientOcclusion(Box(1.0f, 1.0f, true), p, nrm, 10.0f, n, u), 0.0f);
  // Open-top box: the unoccluded fraction is the view factor of the floor centre to the
  // 2a x 2a opening at height H: (4/pi) A/sqrt(1+A^2) atan(A/sqrt(1+A^2)), A = a/H
  // (four corner rectangles of the point-to-parallel-rectangle view factor).
  const float a = 1.0f, height = 1.5f;
  const double A = a / height, s = A / std::sqrt(1.0 + A * A);
  const double viewFactor = 4.0 / test::kPiD * s * std::atan(s);
  EXPECT_NEAR(ambientOcclusion(Box(a, height, false), p, nrm, 1e6f, n, u), viewFactor,
              binomialTolerance(viewFactor, n));
  EXPECT_THROW(ambientOcclusion(OpenPlane(), p, nrm, 1.0f, n + 1, u), std::invalid_argument);
  EXPECT_THROW(ambientOcclusion(OpenPlane(), p, nrm, 0.0f, n, u), std::invalid_argument);
}

}  // namespace
}  // namespace tessera::mat
