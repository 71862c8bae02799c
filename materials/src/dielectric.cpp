// Dielectric interface (glass): smooth = delta reflection/refraction chosen by Fresnel; rough =
// GGX microfacet reflection + transmission of Walter et al. 2007, sampled from the visible
// normals (Heitz 2018). Exact dielectric Fresnel, relative index ior (inside = -z side).
// Radiance transport: transmitted radiance is scaled by (eta_o / eta_i)^2 (eta of wo's side over
// wi's side; Veach 1997 sec. 5.2), so f is not symmetric across the interface.
// Transmission is tinted by baseColor x transmissionTint (glassTint); reflection is not.
// A thin-walled sheet has its own lobe (thin_dielectric.cpp); these functions hand over to it.
#include "lobes.h"

#include "tessera/materials/microfacet.h"

#include <cmath>

namespace tessera::mat::detail {

namespace {

// Half vector of a pair: wo + wi for reflection; for refraction the generalised half vector
// eta_o wo + eta_i wi (Walter 2007 eq. 16). Oriented to +z. Returns false when degenerate.
struct HalfVector {
  glm::vec3 h{0.0f};
  float etaO = 1.0f, etaI = 1.0f;
  bool reflect = true;
};

bool halfVector(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi, HalfVector& hv) {
  if (wo.z == 0.0f || wi.z == 0.0f) return false;
  hv.reflect = wo.z * wi.z > 0.0f;
  hv.etaO = wo.z > 0.0f ? 1.0f : s.ior;
  hv.etaI = wi.z > 0.0f ? 1.0f : s.ior;
  glm::vec3 h = hv.reflect ? wo + wi : hv.etaO * wo + hv.etaI * wi;
  const float len2 = glm::dot(h, h);
  if (!(len2 > 1e-12f)) return false;
  h /= std::sqrt(len2);
  if (h.z < 0.0f) h = -h;
  // The microfacet must face each direction from that direction's own side.
  if (glm::dot(wo, h) * wo.z <= 0.0f || glm::dot(wi, h) * wi.z <= 0.0f) return false;
  hv.h = h;
  return true;
}

}  // namespace

float glassSelectionWeight(const LobeSetup& s, float cosO) {
  const float f = fresnelDielectric(cosO, s.ior);
  return f + (1.0f - f) * luminance(s.glassTint);
}

glm::vec3 evalGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.thinWalled) return evalThinGlass(s, wo, wi);
  HalfVector hv;
  if (s.delta || s.wGlass <= 0.0f || !halfVector(s, wo, wi, hv)) return glm::vec3(0.0f);
  const float doh = glm::dot(wo, hv.h), dih = glm::dot(wi, hv.h);
  const float f = fresnelDielectric(doh, s.ior);
  const float dg = ggx::D(hv.h, s.alpha) * ggx::G2(wo, wi, s.alpha);
  const float cosProduct = std::abs(wo.z * wi.z);
  // Walter 2007 eq. 20: reflection F D G / (4 |mu_o mu_i|).
  if (hv.reflect) return glm::vec3(s.wGlass * f * dg / (4.0f * cosProduct));
  // Walter 2007 eq. 21 (o = viewer side, radiance form):
  // |wo.h| |wi.h| / |mu_o mu_i| * eta_o^2 (1 - F) D G / (eta_o wo.h + eta_i wi.h)^2.
  const float denom = hv.etaO * doh + hv.etaI * dih;
  const float t =
      std::abs(doh * dih) * hv.etaO * hv.etaO * (1.0f - f) * dg / (cosProduct * denom * denom);
  return s.glassTint * (s.wGlass * t);
}

float pdfGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.thinWalled) return pdfThinGlass(s, wo, wi);
  HalfVector hv;
  if (s.delta || s.wGlass <= 0.0f || !halfVector(s, wo, wi, hv)) return 0.0f;
  const glm::vec3 woUp = wo.z > 0.0f ? wo : -wo;  // sample from wo's side
  const float doh = glm::dot(wo, hv.h), dih = glm::dot(wi, hv.h);
  const float f = fresnelDielectric(doh, s.ior);
  const float dvis = ggx::visibleNormalPdf(woUp, hv.h, s.alpha);
  // Reflection chosen with probability F, Jacobian 1 / (4 |wo.h|) (Walter 2007 eq. 14).
  if (hv.reflect) return dvis * f / (4.0f * std::abs(doh));
  // Refraction chosen with probability 1 - F, Jacobian eta_i^2 |wi.h| / (eta_o wo.h +
  // eta_i wi.h)^2 (Walter 2007 eq. 17).
  const float denom = hv.etaO * doh + hv.etaI * dih;
  return dvis * (1.0f - f) * hv.etaI * hv.etaI * std::abs(dih) / (denom * denom);
}

namespace {

bool sampleSmoothGlass(const LobeSetup& s, const glm::vec3& wo, float uChoice, BsdfSample& out) {
  const float f = fresnelDielectric(wo.z, s.ior);
  out.delta = true;
  if (uChoice < f) {  // specular reflection, probability F
    out.wi = glm::vec3(-wo.x, -wo.y, wo.z);
    out.f = glm::vec3(s.wGlass * f / std::abs(out.wi.z));
    out.pdf = f;
    return true;
  }
  // Refraction through the flat interface, probability 1 - F.
  const bool outside = wo.z > 0.0f;
  const float eta = outside ? s.ior : 1.0f / s.ior;  // eta_i / eta_o
  if (!ggx::refract(wo, glm::vec3(0.0f, 0.0f, outside ? 1.0f : -1.0f), eta, out.wi)) return false;
  const float radianceScale = 1.0f / (eta * eta);  // (eta_o / eta_i)^2
  out.f = s.glassTint * (s.wGlass * (1.0f - f) * radianceScale / std::abs(out.wi.z));
  out.pdf = 1.0f - f;
  return out.wi.z * wo.z < 0.0f;
}

}  // namespace

bool sampleGlass(const LobeSetup& s, const glm::vec3& wo, float uChoice, const glm::vec2& u,
                 BsdfSample& out) {
  if (wo.z == 0.0f) return false;
  if (s.thinWalled) return sampleThinGlass(s, wo, uChoice, u, out);
  if (s.delta) return sampleSmoothGlass(s, wo, uChoice, out);
  // Rough: visible normal from wo's side (Heitz 2018), then reflect with probability F(wo.m)
  // or refract (Walter 2007 sec. 5.3).
  const bool outside = wo.z > 0.0f;
  const glm::vec3 woUp = outside ? wo : -wo;
  const glm::vec3 m = ggx::sampleVisibleNormal(woUp, s.alpha, u);
  const float f = fresnelDielectric(glm::dot(wo, m), s.ior);
  if (uChoice < f) {
    out.wi = ggx::reflect(wo, m);
    return out.wi.z * wo.z > 0.0f;
  }
  const float eta = outside ? s.ior : 1.0f / s.ior;
  if (!ggx::refract(wo, outside ? m : -m, eta, out.wi)) return false;
  return out.wi.z * wo.z < 0.0f;
}

}  // namespace tessera::mat::detail
