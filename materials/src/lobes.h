// Internal: the lobes a Bsdf is assembled from, and the per-call parameter setup they share.
// Each lobe has eval (f without cosine), pdf (solid angle) and sample (direction) functions with
// the conventions of bsdf.h. bsdf.cpp mixes them (one-sample MIS over lobes).
//
// The mixture (every weight is in [0, 1], wMetal + wBase + wGlass = 1):
//   wMetal = metallic, wGlass = (1 - metallic) transmission, wBase = (1 - metallic)(1 -
//   transmission) f = f_spec + f_ms + f_diffuse + f_glass f_spec    = [wMetal F(baseColor, wo.h) +
//   wBase F(specular, wo.h)] D G2 / (4 mu_o mu_i) f_ms      = Kulla-Conty multiple-scattering lobe
//   of the same two Fresnel terms (optional) f_diffuse = wBase baseColor / pi (1 - Es(mu_o)) (1 -
//   Es(mu_i)) / (1 - Es_avg) f_glass   = wGlass * rough or smooth dielectric interface (exact
//   Fresnel, ior)
// The clear coat (bsdf.h) multiplies all of this by a(wo) a(wi) and adds its own GGX lobe.
// Es(mu) is the directional albedo of the dielectric specular coat (single scattering plus its
// multiple-scattering lobe when enabled). The diffuse term is the "albedo scaling" layering of
// Kulla & Conty 2017: it is reciprocal and its directional albedo is exactly
// baseColor (1 - Es(mu_o)), so coat + base reflect Es + baseColor (1 - Es) <= 1 for every wo.
#pragma once

#include "tessera/materials/bsdf.h"

namespace tessera::mat::detail {

struct LobeSetup {
  glm::vec3 baseColor{0.0f};
  float roughness = 0.0f;  // clamped perceptual roughness (the table axis)
  float alpha = 0.0f;      // GGX alpha = roughness^2
  bool delta = false;      // alpha < kDeltaAlpha: specular lobes are perfect mirrors/refractors
  float wMetal = 0.0f, wBase = 0.0f, wGlass = 0.0f;
  bool coat = false;        // the dielectric base has a specular coat (F0 > 0)
  glm::vec3 coatF0{0.0f};   // dielectric F0 = specular * min(specularTint, 1)
  bool compensate = false;  // Kulla-Conty multiple scattering active (rough, requested)
  float ior = 1.5f;
  glm::vec3 glassTint{0.0f};  // transmission tint of the glass lobe: baseColor x its tint
  bool thinWalled = false;    // the glass lobe is a thin sheet (no refraction)
  // The clear coat over all of the above (clearcoat_lobe.cpp); weight 0 = none.
  float clearcoat = 0.0f;
  float clearcoatRoughness = 0.0f;
  float clearcoatAlpha = 0.0f;
  bool clearcoatDelta = false;  // a perfect mirror coat
  // The diffuse lobe's bump shadowing (Bsdf::smoothNormal, in the frame the lobes see).
  bool bumpShadowing = false;
  glm::vec3 smoothNormal{0.0f, 0.0f, 1.0f};
};

// The lobes' parameters; viewedFromBelow: a thin-walled sheet seen from its back, whose lobes are
// evaluated mirrored (bsdf.cpp), so the smooth normal is the mirror image of the back side's.
LobeSetup makeSetup(const Bsdf& bsdf, bool viewedFromBelow = false);

// --- Lambert / layered diffuse base (lambert_lobe.cpp) -----------------------------------------
// Directional albedo of the dielectric coat at cos(theta) = mu (0 without coat) and its cosine
// average; both include the coat's multiple-scattering lobe when compensation is on.
glm::vec3 coatAlbedo(const LobeSetup& s, float mu);
glm::vec3 coatAlbedoAverage(const LobeSetup& s);
glm::vec3 evalDiffuse(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
// Directional albedo of the diffuse term (used for lobe selection).
glm::vec3 diffuseAlbedo(const LobeSetup& s, float muO);

// --- GGX specular reflection, conductor + dielectric coat (ggx_reflection.cpp) ------------------
// Fresnel of the mixed specular lobe: wMetal F_schlick(baseColor) + wBase F_schlick(coatF0).
glm::vec3 specularFresnel(const LobeSetup& s, float cosOH);
glm::vec3 evalSpecular(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
float pdfSpecular(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
// Samples a reflected direction from the visible normals; false if it left the hemisphere.
bool sampleSpecular(const LobeSetup& s, const glm::vec3& wo, const glm::vec2& u, glm::vec3& wi);
// Single-scattering directional albedo of the lobe (tables; exact Schlick when delta).
glm::vec3 specularAlbedo(const LobeSetup& s, float muO);

// --- Kulla-Conty multiple scattering (ggx_reflection.cpp) ---------------------------------------
glm::vec3 evalMultipleScattering(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
glm::vec3 multipleScatteringAlbedo(const LobeSetup& s, float muO);

// --- Dielectric interface, smooth (delta) or rough (dielectric.cpp) -----------------------------
// Non-delta part only (zero when s.delta).
glm::vec3 evalGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
float pdfGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
// Samples reflection or refraction (chosen with the Fresnel probability by uChoice). For a
// rough interface only out.wi is set; for a smooth one out is complete except for the lobe
// selection probability (out.pdf is the Fresnel choice probability, out.f includes wGlass).
bool sampleGlass(const LobeSetup& s, const glm::vec3& wo, float uChoice, const glm::vec2& u,
                 BsdfSample& out);
// Approximate directional albedo of the glass lobe (lobe selection): F + (1 - F) lum(tint).
float glassSelectionWeight(const LobeSetup& s, float cosO);
// The thin-walled sheet (thin_dielectric.cpp), for wo.z > 0 (bsdf.cpp mirrors wo.z < 0).
glm::vec3 evalThinGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
float pdfThinGlass(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
bool sampleThinGlass(const LobeSetup& s, const glm::vec3& wo, float uChoice, const glm::vec2& u,
                     BsdfSample& out);

// --- Clear coat: GGX, Schlick F0 = 0.04, no multiple scattering (clearcoat_lobe.cpp) -----------
inline constexpr float kClearcoatF0 = 0.04f;  // ((1.5 - 1) / (1.5 + 1))^2
// c Ec(mu): the weighted directional albedo of the coat (0 for mu <= 0).
float clearcoatAlbedo(const LobeSetup& s, float mu);
// a(w) = 1 - c Ec(w.z): what the coat lets through towards w (1 below the surface).
float clearcoatTransmittance(const LobeSetup& s, float mu);
glm::vec3 evalClearcoat(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
float pdfClearcoat(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi);
// Samples the coat: a direction (non-delta; f and pdf left to the mixture) or, for a mirror
// coat, a complete delta sample (pdf = 1 before the lobe selection probability).
bool sampleClearcoat(const LobeSetup& s, const glm::vec3& wo, const glm::vec2& u, BsdfSample& out);

}  // namespace tessera::mat::detail
