// Isotropic GGX microfacet building blocks and Fresnel terms (namespace tessera::mat::ggx).
// Local shading frame: z = normal. All functions are pure and allocation-free; they are the
// pieces the lobes (ggx_reflection, dielectric, energy tables) and the tests are assembled from.
//
// References:
//  - Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
//    Surfaces" (EGSR): GGX normal distribution (eq. 33), refraction Jacobian (eq. 17),
//    transmission BTDF (eq. 21).
//  - Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs" (JCGT
//    3(2)): GGX Smith Lambda (eq. 72), height-correlated G2 = 1 / (1 + Lambda(o) + Lambda(i))
//    (eq. 99), distribution of visible normals D_wo(m) = G1(wo) max(0, wo.m) D(m) / wo.z (eq. 2).
//  - Heitz 2018, "Sampling the GGX Distribution of Visible Normals" (JCGT 7(4)).
//  - Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering".
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

#include "tessera/core/math.h"

namespace tessera::mat {

// Below this GGX alpha a lobe is treated as a perfect (delta) mirror / refractor: roughness
// < ~0.032 (alpha = roughness^2 < 1e-3). Above it, D stays well inside float range.
inline constexpr float kDeltaAlpha = 1e-3f;

// Perceptual roughness -> GGX alpha. Convention of this module: alpha = roughness^2
// (Burley 2012). The Kulla-Conty / Fdez-Aguera tables use the same r (see furnace_test.cpp).
inline float alphaFromRoughness(float roughness) {
  const float r = std::clamp(roughness, 0.0f, 1.0f);
  return r * r;
}

// Schlick's approximation of the Fresnel reflectance: F0 + (1 - F0)(1 - cos)^5. Linear in F0,
// which the energy tables exploit (E_F = F0 * (E1 - Es) + Es).
inline float schlickWeight(float cosTheta) {
  const float m = std::clamp(1.0f - cosTheta, 0.0f, 1.0f);
  const float m2 = m * m;
  return m2 * m2 * m;
}
inline glm::vec3 fresnelSchlick(const glm::vec3& f0, float cosTheta) {
  return f0 + (glm::vec3(1.0f) - f0) * schlickWeight(cosTheta);
}
inline float fresnelSchlick(float f0, float cosTheta) {
  return f0 + (1.0f - f0) * schlickWeight(cosTheta);
}

// Exact unpolarised Fresnel reflectance of a dielectric interface. cosThetaI is measured on the
// side of the incident direction (may be negative = coming from the other side), eta = n_t / n_i
// for cosThetaI > 0. Returns 1 for total internal reflection.
inline float fresnelDielectric(float cosThetaI, float eta) {
  cosThetaI = std::clamp(cosThetaI, -1.0f, 1.0f);
  if (cosThetaI < 0.0f) {
    eta = 1.0f / eta;
    cosThetaI = -cosThetaI;
  }
  const float sin2T = (1.0f - cosThetaI * cosThetaI) / (eta * eta);
  if (sin2T >= 1.0f) return 1.0f;
  const float cosT = std::sqrt(std::max(0.0f, 1.0f - sin2T));
  const float rs = (cosThetaI - eta * cosT) / (cosThetaI + eta * cosT);
  const float rp = (eta * cosThetaI - cosT) / (eta * cosThetaI + cosT);
  return 0.5f * (rs * rs + rp * rp);
}

namespace ggx {

// Walter 2007 eq. 33: D(m) = alpha^2 / (pi ((n.m)^2 (alpha^2 - 1) + 1)^2), m a unit vector in
// the upper hemisphere (callers orient m to +z). The denominator is evaluated as
// alpha^2 cos^2 + sin^2 with sin^2 = m.x^2 + m.y^2: the textbook form cancels catastrophically
// in float near the peak of a smooth lobe (relative error ~1e-7 / alpha^2).
inline float D(const glm::vec3& m, float alpha) {
  if (m.z <= 0.0f) return 0.0f;
  const float a2 = alpha * alpha;
  const float t = a2 * m.z * m.z + (m.x * m.x + m.y * m.y);
  return a2 / (kPi * t * t);
}

// Heitz 2014 eq. 72: Lambda(w) = (-1 + sqrt(1 + alpha^2 tan^2 theta)) / 2 for a unit w,
// symmetric in w.z; tan^2 = (w.x^2 + w.y^2) / w.z^2 (no cancellation near the normal).
inline float Lambda(const glm::vec3& w, float alpha) {
  const float c2 = w.z * w.z;
  if (c2 <= 0.0f) return 1e30f;
  const float tan2 = (w.x * w.x + w.y * w.y) / c2;
  const float x = alpha * alpha * tan2;
  // sqrt(1 + x) - 1 = x / (sqrt(1 + x) + 1), exact in float for small x.
  return 0.5f * x / (std::sqrt(1.0f + x) + 1.0f);
}

// Smith masking G1 = 1 / (1 + Lambda) (Heitz 2014 eq. 43) and the height-correlated
// masking-shadowing G2 = 1 / (1 + Lambda(o) + Lambda(i)) (Heitz 2014 eq. 99). G2 is used for
// transmission as well (the same form as pbrt-v4), which keeps every lobe on one formula.
inline float G1(const glm::vec3& w, float alpha) {
  return 1.0f / (1.0f + Lambda(w, alpha));
}
inline float G2(const glm::vec3& wo, const glm::vec3& wi, float alpha) {
  return 1.0f / (1.0f + Lambda(wo, alpha) + Lambda(wi, alpha));
}

// Heitz 2014 eq. 2 / Heitz 2018 eq. 1: density of the normals visible from wo (wo.z > 0):
// D_wo(m) = G1(wo) max(0, wo.m) D(m) / wo.z.
inline float visibleNormalPdf(const glm::vec3& wo, const glm::vec3& m, float alpha) {
  const float wom = glm::dot(wo, m);
  if (wo.z <= 0.0f || wom <= 0.0f) return 0.0f;
  return G1(wo, alpha) * wom * D(m, alpha) / wo.z;
}

// Heitz 2018, listing 1 (isotropic case): sample a visible normal for wo (wo.z > 0) from
// u in [0,1)^2. The returned m has m.z >= 0.
inline glm::vec3 sampleVisibleNormal(const glm::vec3& wo, float alpha, const glm::vec2& u) {
  // Step 1: stretch the view direction into the hemisphere configuration (alpha = 1).
  const glm::vec3 vh = glm::normalize(glm::vec3(alpha * wo.x, alpha * wo.y, wo.z));
  // Step 2: orthonormal basis around vh (t1 is horizontal).
  const float lensq = vh.x * vh.x + vh.y * vh.y;
  const glm::vec3 t1 =
      lensq > 0.0f ? glm::vec3(-vh.y, vh.x, 0.0f) / std::sqrt(lensq) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 t2 = glm::cross(vh, t1);
  // Step 3: uniform point on the disk, warped onto the visible half of the projected disk.
  const float r = std::sqrt(u.x);
  const float phi = 2.0f * kPi * u.y;
  const float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  const float s = 0.5f * (1.0f + vh.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  // Step 4: reproject onto the hemisphere.
  const glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
  // Step 5: unstretch back to the ellipsoid configuration.
  return glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(1e-7f, nh.z)));
}

// Mirror reflection of w about m (both unit): 2 (w.m) m - w.
inline glm::vec3 reflect(const glm::vec3& w, const glm::vec3& m) {
  return 2.0f * glm::dot(w, m) * m - w;
}

// Refraction of w about m (Snell's law). eta = n_t / n_i where n_i is the index on w's side;
// w.m must be > 0. Returns false on total internal reflection.
inline bool refract(const glm::vec3& w, const glm::vec3& m, float eta, glm::vec3& out) {
  const float cosI = glm::dot(w, m);
  const float sin2T = std::max(0.0f, 1.0f - cosI * cosI) / (eta * eta);
  if (sin2T >= 1.0f) return false;
  const float cosT = std::sqrt(1.0f - sin2T);
  out = glm::normalize(-w / eta + (cosI / eta - cosT) * m);
  return true;
}

}  // namespace ggx
}  // namespace tessera::mat
