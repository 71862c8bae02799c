// The clear coat of KHR_materials_clearcoat: a GGX reflection lobe with Schlick Fresnel
// F0 = 0.04 (a coat of ior 1.5), weight c and its own roughness, layered over the rest of the
// BSDF by attenuating it with a(wo) a(wi), a(w) = 1 - c Ec(w.z) (bsdf.h). Ec is the coat's
// single-scattering directional albedo from the energy tables (Schlick's F(mu) for a mirror
// coat), so the coat plus the attenuated base never reflect more than the incident energy.
// The coat's multiple scattering is not restored (it loses what single-scattering GGX loses).
#include "lobes.h"

#include "tessera/materials/energy_compensation.h"
#include "tessera/materials/microfacet.h"

#include <algorithm>

namespace tessera::mat::detail {

float clearcoatAlbedo(const LobeSetup& s, float mu) {
  if (s.clearcoat <= 0.0f || mu <= 0.0f) return 0.0f;
  const float e = s.clearcoatDelta ? fresnelSchlick(kClearcoatF0, mu)
                                   : singleScatterAlbedo(kClearcoatF0, mu, s.clearcoatRoughness);
  return s.clearcoat * std::clamp(e, 0.0f, 1.0f);
}

float clearcoatTransmittance(const LobeSetup& s, float mu) {
  return 1.0f - clearcoatAlbedo(s, mu);
}

glm::vec3 evalClearcoat(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.clearcoat <= 0.0f || s.clearcoatDelta || wo.z <= 0.0f || wi.z <= 0.0f) {
    return glm::vec3(0.0f);
  }
  // Cook-Torrance (Walter 2007 eq. 20): c F(wo.h) D(h) G2(wo, wi) / (4 mu_o mu_i).
  const glm::vec3 h = glm::normalize(wo + wi);
  const float d = ggx::D(h, s.clearcoatAlpha);
  const float g = ggx::G2(wo, wi, s.clearcoatAlpha);
  const float f = fresnelSchlick(kClearcoatF0, glm::dot(wo, h));
  return glm::vec3(s.clearcoat * f * d * g / (4.0f * wo.z * wi.z));
}

float pdfClearcoat(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.clearcoat <= 0.0f || s.clearcoatDelta || wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  // Visible normals times the reflection Jacobian 1 / (4 wo.h) (Heitz 2018 eq. 17).
  const glm::vec3 h = glm::normalize(wo + wi);
  const float woh = glm::dot(wo, h);
  if (woh <= 0.0f) return 0.0f;
  return ggx::visibleNormalPdf(wo, h, s.clearcoatAlpha) / (4.0f * woh);
}

bool sampleClearcoat(const LobeSetup& s, const glm::vec3& wo, const glm::vec2& u, BsdfSample& out) {
  if (s.clearcoat <= 0.0f || wo.z <= 0.0f) return false;
  if (s.clearcoatDelta) {  // mirror: f mu_i / pdf is the coat's reflectance c F(mu_o)
    out.wi = glm::vec3(-wo.x, -wo.y, wo.z);
    out.f = glm::vec3(s.clearcoat * fresnelSchlick(kClearcoatF0, wo.z) / wo.z);
    out.pdf = 1.0f;
    out.delta = true;
    return true;
  }
  const glm::vec3 m = ggx::sampleVisibleNormal(wo, s.clearcoatAlpha, u);
  out.wi = ggx::reflect(wo, m);
  out.delta = false;
  return out.wi.z > 0.0f;
}

}  // namespace tessera::mat::detail
