// GGX microfacet reflection shared by the conductor (F0 = baseColor) and the dielectric coat
// (F0 = specular, tinted per channel), and the Kulla-Conty multiple-scattering lobe that restores
// the energy single scattering loses. Both use the same D and G, so one visible-normal sampler
// serves both.
#include "lobes.h"

#include "tessera/materials/energy_compensation.h"
#include "tessera/materials/microfacet.h"

namespace tessera::mat::detail {

glm::vec3 specularFresnel(const LobeSetup& s, float cosOH) {
  glm::vec3 f = s.wMetal > 0.0f ? s.wMetal * fresnelSchlick(s.baseColor, cosOH) : glm::vec3(0.0f);
  if (s.coat) f += s.wBase * fresnelSchlick(s.coatF0, cosOH);
  return f;
}

glm::vec3 evalSpecular(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.delta || (s.wMetal <= 0.0f && !s.coat) || wo.z <= 0.0f || wi.z <= 0.0f) {
    return glm::vec3(0.0f);
  }
  // Cook-Torrance with the half vector h = normalize(wo + wi) (Walter 2007 eq. 20):
  // f = F(wo.h) D(h) G2(wo, wi) / (4 mu_o mu_i).
  const glm::vec3 h = glm::normalize(wo + wi);
  const float d = ggx::D(h, s.alpha);
  const float g = ggx::G2(wo, wi, s.alpha);
  return specularFresnel(s, glm::dot(wo, h)) * (d * g / (4.0f * wo.z * wi.z));
}

float pdfSpecular(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.delta || wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  // Visible-normal density times the reflection Jacobian dwh/dwi = 1 / (4 wo.h) (Walter 2007
  // eq. 14; Heitz 2018 eq. 17).
  const glm::vec3 h = glm::normalize(wo + wi);
  const float woh = glm::dot(wo, h);
  if (woh <= 0.0f) return 0.0f;
  return ggx::visibleNormalPdf(wo, h, s.alpha) / (4.0f * woh);
}

bool sampleSpecular(const LobeSetup& s, const glm::vec3& wo, const glm::vec2& u, glm::vec3& wi) {
  const glm::vec3 m = ggx::sampleVisibleNormal(wo, s.alpha, u);
  wi = ggx::reflect(wo, m);
  return wi.z > 0.0f;
}

glm::vec3 specularAlbedo(const LobeSetup& s, float muO) {
  if ((s.wMetal <= 0.0f && !s.coat) || muO <= 0.0f) return glm::vec3(0.0f);
  if (s.delta) return specularFresnel(s, muO);
  // E_F = F0 (E1 - Es) + Es for each Schlick term (linear in F0).
  const float e1 = albedoE1(muO, s.roughness), es = albedoEs(muO, s.roughness);
  glm::vec3 e = s.wMetal * (s.baseColor * (e1 - es) + es);
  if (s.coat) e += s.wBase * (s.coatF0 * (e1 - es) + es);
  return e;
}

namespace {
// Kulla & Conty 2017: Fresnel factor of the multiple-scattering lobe per specular term,
// weighted like the single-scattering terms, divided by pi (1 - E1avg).
glm::vec3 multipleScatteringScale(const LobeSetup& s) {
  const float e1Avg = averageE1(s.roughness);
  glm::vec3 fms =
      s.wMetal > 0.0f ? s.wMetal * multipleScatterFresnel(s.baseColor, e1Avg) : glm::vec3(0.0f);
  if (s.coat) fms += s.wBase * multipleScatterFresnel(s.coatF0, e1Avg);
  return fms / (kPi * (1.0f - e1Avg));
}
}  // namespace

glm::vec3 evalMultipleScattering(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (!s.compensate || wo.z <= 0.0f || wi.z <= 0.0f) return glm::vec3(0.0f);
  // f_ms = Fms (1 - E1(mu_o)) (1 - E1(mu_i)) / (pi (1 - E1avg)); symmetric, so reciprocal.
  const float lossO = 1.0f - albedoE1(wo.z, s.roughness);
  const float lossI = 1.0f - albedoE1(wi.z, s.roughness);
  return multipleScatteringScale(s) * (lossO * lossI);
}

glm::vec3 multipleScatteringAlbedo(const LobeSetup& s, float muO) {
  if (!s.compensate || muO <= 0.0f) return glm::vec3(0.0f);
  // int f_ms mu_i dwi = Fms (1 - E1(mu_o)): the energy single scattering lost, times Fms.
  return multipleScatteringScale(s) * (kPi * (1.0f - averageE1(s.roughness))) *
         (1.0f - albedoE1(muO, s.roughness));
}

}  // namespace tessera::mat::detail
