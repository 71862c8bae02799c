// The thin-walled dielectric sheet of KHR_materials_transmission (a surface with no volume
// behind it): GGX reflection with exact dielectric Fresnel F(wo.h, ior), and transmission that
// leaves along the same microfacet reflection mirrored through the surface plane, weighted by
// 1 - F and tinted (the specification's thin-walled specular BTDF: no bending, no radiance
// scaling, since both sides are the same medium). Smooth: mirror with F, straight through
// (wi = -wo) with 1 - F. Inter-reflections inside the sheet are not modelled (one interface).
// All functions assume wo.z > 0; bsdf.cpp mirrors a wo below the sheet to this side.
#include "lobes.h"

#include "tessera/materials/microfacet.h"

#include <cmath>

namespace tessera::mat::detail {

namespace {

// The reflected twin of wi (transmission is reflection mirrored through the plane z = 0).
glm::vec3 upperTwin(const glm::vec3& wi) {
  return wi.z < 0.0f ? glm::vec3(wi.x, wi.y, -wi.z) : wi;
}

}  // namespace

glm::vec3 evalThinGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.delta || s.wGlass <= 0.0f || wo.z <= 0.0f || wi.z == 0.0f) return glm::vec3(0.0f);
  const glm::vec3 wr = upperTwin(wi);
  const glm::vec3 h = glm::normalize(wo + wr);
  const float woh = glm::dot(wo, h);
  if (woh <= 0.0f) return glm::vec3(0.0f);
  const float f = fresnelDielectric(woh, s.ior);
  // Walter 2007 eq. 20 for the reflected twin: D G2 / (4 mu_o mu_r), split by F and 1 - F.
  const float dg = ggx::D(h, s.alpha) * ggx::G2(wo, wr, s.alpha) / (4.0f * wo.z * wr.z);
  if (wi.z > 0.0f) return glm::vec3(s.wGlass * f * dg);
  return s.glassTint * (s.wGlass * (1.0f - f) * dg);
}

float pdfThinGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.delta || s.wGlass <= 0.0f || wo.z <= 0.0f || wi.z == 0.0f) return 0.0f;
  const glm::vec3 wr = upperTwin(wi);
  const glm::vec3 h = glm::normalize(wo + wr);
  const float woh = glm::dot(wo, h);
  if (woh <= 0.0f) return 0.0f;
  const float f = fresnelDielectric(woh, s.ior);
  // Visible normal, reflection Jacobian 1 / (4 wo.h); mirroring the direction keeps the measure.
  const float pdf = ggx::visibleNormalPdf(wo, h, s.alpha) / (4.0f * woh);
  return pdf * (wi.z > 0.0f ? f : 1.0f - f);
}

bool sampleThinGlass(const LobeSetup& s, const glm::vec3& wo, float uChoice, const glm::vec2& u,
                     BsdfSample& out) {
  if (wo.z <= 0.0f) return false;
  if (s.delta) {
    const float f = fresnelDielectric(wo.z, s.ior);
    out.delta = true;
    if (uChoice < f) {  // mirror, probability F
      out.wi = glm::vec3(-wo.x, -wo.y, wo.z);
      out.f = glm::vec3(s.wGlass * f / out.wi.z);
      out.pdf = f;
      return true;
    }
    out.wi = -wo;  // straight through, probability 1 - F
    out.f = s.glassTint * (s.wGlass * (1.0f - f) / wo.z);
    out.pdf = 1.0f - f;
    return out.pdf > 0.0f;
  }
  const glm::vec3 m = ggx::sampleVisibleNormal(wo, s.alpha, u);
  glm::vec3 wi = ggx::reflect(wo, m);
  if (wi.z <= 0.0f) return false;
  if (uChoice >= fresnelDielectric(glm::dot(wo, m), s.ior)) wi.z = -wi.z;
  out.wi = wi;
  return true;
}

}  // namespace tessera::mat::detail
