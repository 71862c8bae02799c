// Tests of the two corrections applied to shading normals (normal_mapping.h): the bend towards a
// valid reflection, and the bump shadowing term of the diffuse lobe (Chiang et al. 2019), both as
// functions and inside the Bsdf (Bsdf::smoothNormal).
#include "sphere_quadrature.h"
#include "tessera/core/frame.h"
#include "tessera/materials/bsdf.h"
#include "tessera/materials/normal_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace tessera::mat {
namespace {

using test::Rng;
using test::uniformSphere;

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

// How far the mirror reflection of wo about n rises above the surface of normal ng.
float reflectionHeight(const glm::vec3& n, const glm::vec3& ng, const glm::vec3& wo) {
  return glm::dot(ng, 2.0f * glm::dot(n, wo) * n - wo);
}

// A unit vector in the hemisphere around ng, at most maxAngle (radians) away from it.
glm::vec3 tilted(Rng& rng, const glm::vec3& ng, float maxAngle) {
  const Frame f = Frame::fromNormal(ng);
  const float theta = maxAngle * rng.uniform(), phi = 6.2831853f * rng.uniform();
  return glm::normalize(f.toWorld(glm::vec3(std::sin(theta) * std::cos(phi),
                                            std::sin(theta) * std::sin(phi), std::cos(theta))));
}

TEST(BendNormals, ValidNormalsAreReturnedBitForBitAndInvalidOnesJustReachTheThreshold) {
  Rng rng(17);
  int bent = 0, kept = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 ng = uniformSphere(rng);
    const glm::vec3 n = tilted(rng, ng, 1.4f);
    glm::vec3 wo = uniformSphere(rng);
    if (glm::dot(wo, ng) < 0.0f) wo = -wo;
    if (glm::dot(wo, ng) < 1e-3f) continue;
    const float threshold = std::min(0.9f * glm::dot(ng, wo), 0.01f);
    const glm::vec3 out = bendTowardsValidReflection(n, ng, wo);
    if (reflectionHeight(n, ng, wo) >= threshold) {
      ASSERT_TRUE(sameBits(out, n)) << i;
      ++kept;
      continue;
    }
    ++bent;
    ASSERT_NEAR(glm::length(out), 1.0f, 1e-5f);
    // The reflection now rises to the threshold, no further (the smallest bend that suffices).
    ASSERT_NEAR(reflectionHeight(out, ng, wo), threshold, 2e-4f) << i;
    // The bend stays in the plane of n and ng and turns n towards ng.
    ASSERT_NEAR(glm::dot(glm::cross(n, ng), out), 0.0f, 1e-4f) << i;
    ASSERT_GT(glm::dot(out, ng), glm::dot(n, ng)) << i;
  }
  EXPECT_GT(bent, 1000);
  EXPECT_GT(kept, 1000);
}

TEST(BendNormals, DegenerateInputsReturnTheNormal) {
  const glm::vec3 ng(0, 0, 1), n = glm::normalize(glm::vec3(0.9f, 0, 0.1f));
  EXPECT_TRUE(sameBits(bendTowardsValidReflection(n, ng, glm::vec3(0, 1, 0)), n));  // grazing
  EXPECT_TRUE(sameBits(bendTowardsValidReflection(n, ng, glm::vec3(0, 0, -1)), n));  // below
  EXPECT_TRUE(sameBits(bendTowardsValidReflection(ng, ng, glm::vec3(0.6f, 0, 0.8f)), ng));
}

TEST(BumpShadowing, IsOneForAnUnmovedNormalAndFollowsChiangsCubic) {
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 n = uniformSphere(rng), wi = uniformSphere(rng);
    EXPECT_EQ(bumpShadowing(n, n, wi), 1.0f);
  }
  // ns = +z, n tilted by 45 degrees towards +x; light low on the +x side (10 degrees up), which
  // n faces far more than ns does: the terminator the term softens.
  const glm::vec3 ns(0, 0, 1), n = glm::normalize(glm::vec3(1, 0, 1));
  const glm::vec3 wi(std::cos(0.1745f), 0, std::sin(0.1745f));
  const float g = glm::dot(ns, wi) / (glm::dot(n, wi) * glm::dot(ns, n));
  ASSERT_GT(g, 0.0f);
  ASSERT_LT(g, 1.0f);
  EXPECT_NEAR(bumpShadowing(ns, n, wi), -g * g * g + g * g + g, 1e-6f);
  // Below the smooth normal's horizon the lobe is dark; where n.wi <= 0 the term is 1.
  EXPECT_EQ(bumpShadowing(ns, n, glm::normalize(glm::vec3(1, 0, -0.1f))), 0.0f);
  EXPECT_EQ(bumpShadowing(ns, n, glm::normalize(glm::vec3(-1, 0, 0.2f))), 1.0f);
  // Between 0 and 1 everywhere, continuous at g = 1 (the cubic's value and slope are 1 and 0).
  for (int i = 0; i < 2000; ++i) {
    const float s = bumpShadowing(ns, n, uniformSphere(rng));
    EXPECT_GE(s, 0.0f);
    EXPECT_LE(s, 1.0f);
  }
}

Bsdf lambertWith(const glm::vec3& smoothNormal) {
  Bsdf b = makeDiffuse(glm::vec3(0.7f, 0.5f, 0.3f));
  b.smoothNormal = smoothNormal;
  return b;
}

Bsdf coatedWith(const glm::vec3& smoothNormal) {
  Bsdf b;
  b.baseColor = glm::vec3(0.6f, 0.4f, 0.2f);
  b.roughness = 0.5f;
  b.specular = 0.04f;
  b.smoothNormal = smoothNormal;
  return b;
}

// The diffuse lobe alone is scaled by the term; the specular lobe and every pdf are unchanged.
TEST(BumpShadowing, ScalesOnlyTheDiffuseLobeOfTheBsdf) {
  const glm::vec3 up(0, 0, 1), ns = glm::normalize(glm::vec3(-0.5f, 0.2f, 1.0f));
  Rng rng(9);
  for (int i = 0; i < 4000; ++i) {
    glm::vec3 wo = uniformSphere(rng), wi = uniformSphere(rng);
    wo.z = std::abs(wo.z);
    wi.z = std::abs(wi.z);
    const float term = bumpShadowing(ns, up, wi);
    const glm::vec3 plain = evalBsdf(lambertWith(up), wo, wi);
    EXPECT_NEAR(evalBsdf(lambertWith(ns), wo, wi).x, plain.x * term, 1e-6f);
    EXPECT_EQ(pdfBsdf(lambertWith(ns), wo, wi), pdfBsdf(lambertWith(up), wo, wi));
    // Coated: f = f_diffuse term + f_specular; the diffuse part of an unshadowed coat is
    // f(coated) - f(the same with a black base).
    Bsdf black = coatedWith(up);
    black.baseColor = glm::vec3(0.0f);
    const glm::vec3 specularPart = evalBsdf(black, wo, wi);
    const glm::vec3 diffusePart = evalBsdf(coatedWith(up), wo, wi) - specularPart;
    EXPECT_NEAR(evalBsdf(coatedWith(ns), wo, wi).y, diffusePart.y * term + specularPart.y, 1e-5f);
    EXPECT_EQ(pdfBsdf(coatedWith(ns), wo, wi), pdfBsdf(coatedWith(up), wo, wi));
  }
}

// A sample's weight stays f |wi.z| / pdf, so estimators using sampleBsdf and evalBsdf agree.
TEST(BumpShadowing, SampleWeightsMatchEvaluation) {
  const glm::vec3 ns = glm::normalize(glm::vec3(0.4f, -0.3f, 1.0f));
  Rng rng(21);
  for (const Bsdf& b : {lambertWith(ns), coatedWith(ns)}) {
    for (int i = 0; i < 2000; ++i) {
      glm::vec3 wo = uniformSphere(rng);
      wo.z = std::abs(wo.z) + 1e-3f;
      wo = glm::normalize(wo);
      BsdfSample s;
      if (!sampleBsdf(b, wo, rng.uniform(), {rng.uniform(), rng.uniform()}, s)) continue;
      const glm::vec3 f = evalBsdf(b, wo, s.wi);
      EXPECT_NEAR(s.f.x, f.x, 1e-5f * (1.0f + f.x));
      EXPECT_NEAR(s.pdf, pdfBsdf(b, wo, s.wi), 1e-4f * (1.0f + s.pdf));
      EXPECT_NEAR(s.weight.x, s.f.x * s.wi.z / s.pdf, 1e-4f * (1.0f + s.weight.x));
    }
  }
}

// A thin sheet seen from its back shadows its diffuse lobe as the mirror image of the front.
TEST(BumpShadowing, ThinSheetSeenFromBelowMirrorsTheFront) {
  const glm::vec3 ns = glm::normalize(glm::vec3(0.5f, 0.1f, 1.0f));
  Bsdf front;
  front.baseColor = glm::vec3(0.5f);
  front.transmission = 0.5f;
  front.thinWalled = true;
  front.roughness = 0.6f;
  Bsdf back = front;
  front.smoothNormal = ns;
  back.smoothNormal = glm::vec3(-ns.x, -ns.y, ns.z);
  Rng rng(4);
  for (int i = 0; i < 1000; ++i) {
    glm::vec3 wo = uniformSphere(rng), wi = uniformSphere(rng);
    wo.z = -std::abs(wo.z);
    wi.z = -std::abs(wi.z);
    const glm::vec3 mo(wo.x, wo.y, -wo.z), mi(wi.x, wi.y, -wi.z);
    EXPECT_TRUE(sameBits(evalBsdf(front, wo, wi), evalBsdf(back, mo, mi))) << i;
  }
}

}  // namespace
}  // namespace tessera::mat
