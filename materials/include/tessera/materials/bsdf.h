// The surface scattering model evaluated at a shading point (namespace tessera::mat).
// A Bsdf is plain data: the parameters left after textures and layers have been resolved.
// All directions are in the local shading frame (z = shading normal), both pointing away from the
// surface; wo is towards the viewer. eval() returns f(wo, wi) WITHOUT the cosine factor.
//
// Model (metallic-roughness workflow; details and energy argument in src/lobes.h):
//   f = metallic * conductor(F0 = baseColor)
//     + (1 - metallic)(1 - transmission) * [GGX coat(F0 = specular) over Lambert(baseColor)]
//     + (1 - metallic) transmission * dielectric interface(ior, transmission tint = baseColor)
// GGX: Walter 2007 D, height-correlated Smith G2 (Heitz 2014), Schlick Fresnel for the
// conductor and the coat, exact Fresnel for glass, visible-normal sampling (Heitz 2018),
// optional Kulla-Conty 2017 multiple-scattering compensation of the GGX reflection lobes.
// alpha = roughness^2; roughness < ~0.032 (alpha < kDeltaAlpha) makes mirror and glass delta.
// specular == 0 means "no coat": the dielectric base is then exactly Lambert (baseColor / pi).
// The coat's F0 is specular * min(specularTint, 1) per channel (KHR_materials_specular's
// F0 = min(F0(ior) specularColor, 1) specularFactor, with specular = the factor and
// specularTint = F0(ior) specularColor; a white tint makes it specular exactly).
// thinWalled: the glass lobe is an infinitely thin dielectric sheet (KHR_materials_transmission
// without a volume): transmission leaves along the GGX reflection mirrored through the surface
// plane (smooth: straight through, wi = -wo), no bending, no (eta_o/eta_i)^2, the same from
// both sides. transmissionTint multiplies the glass lobe's transmission (besides baseColor).
// Clearcoat (KHR_materials_clearcoat): a clear GGX coat with Schlick F0 = 0.04 (ior 1.5) and its
// own roughness, over everything above:
//   f = c f_clearcoat(wo, wi) + a(wo) a(wi) f_base(wo, wi),  a(w) = 1 - c Ec(w.z) (w.z > 0; 1
// below), Ec the coat's directional albedo, c = clearcoat. Reciprocal, and energy-conserving
// since c Ec(mu_o) + a(wo) int a(wi) f_base cos <= c Ec + (1 - c Ec) E_base <= 1.
// Glass is radiance-transport: refraction scales f by (eta_wo / eta_wi)^2; wo/wi with z < 0
// are inside the object (ior side). Opaque lobes are zero unless wo.z > 0 and wi.z > 0.
// baseColor is clamped to [0,1], roughness/metallic/specular/transmission/clearcoat/
// clearcoatRoughness to [0,1], the tints to [0, 1], ior to [1.001, 4].
#pragma once

#include <glm/glm.hpp>

#include "tessera/core/frame.h"
#include "tessera/core/sampling.h"

namespace tessera::mat {

struct Bsdf {
  glm::vec3 baseColor{0.8f};  // diffuse albedo (dielectric) or F0 tint (metal)
  float roughness = 0.5f;     // perceptual; GGX alpha = roughness^2
  float metallic = 0.0f;      // 0 dielectric .. 1 conductor
  float specular = 0.0f;      // dielectric F0 (0 = no specular lobe, pure Lambert)
  float transmission = 0.0f;  // 1 = glass (dielectric interface)
  float ior = 1.5f;
  bool energyCompensation = true;    // Kulla-Conty multiple-scattering compensation
  glm::vec3 specularTint{1.0f};      // per-channel factor of the coat F0 (clamped to 1)
  glm::vec3 transmissionTint{1.0f};  // extra tint of the glass lobe's transmission
  bool thinWalled = false;           // glass is a thin sheet, not the boundary of a solid
  float clearcoat = 0.0f;            // clear coat weight in [0, 1] (0 = none)
  float clearcoatRoughness = 0.0f;   // perceptual roughness of the clear coat
  // The smooth (interpolated) surface normal in the shading frame, on the shading normal's
  // side, when the shading normal was moved away from it (a normal or bump map, or a bend,
  // normal_mapping.h): the diffuse lobe is then shadowed by mat::bumpShadowing. The default
  // (0, 0, 1) is the shading normal itself: no shadowing term.
  glm::vec3 smoothNormal{0.0f, 0.0f, 1.0f};
};

// Whether the diffuse lobe carries the bump shadowing term (smoothNormal is not +z).
inline bool hasBumpShadowing(const Bsdf& b) {
  return b.smoothNormal.z < 1.0f;
}

// A pure Lambertian reflector of the given albedo.
inline Bsdf makeDiffuse(const glm::vec3& albedo) {
  Bsdf b;
  b.baseColor = albedo;
  b.specular = 0.0f;
  b.metallic = 0.0f;
  return b;
}

// True when the mixture is exactly one Lambert lobe (no metal, glass or specular coat): then
// f = clamp(baseColor) / pi, pdf = cos / pi, and a BSDF sample is a cosine-lobe direction.
inline bool isLambertOnly(const Bsdf& b) {
  return b.metallic <= 0.0f && b.transmission <= 0.0f && b.specular <= 0.0f && b.clearcoat <= 0.0f;
}

// Non-delta samples carry f = evalBsdf(wo, wi) and pdf = pdfBsdf(wo, wi) (all non-delta lobes
// combined: one-sample MIS over lobes). A delta sample carries pdf = the discrete probability of
// choosing it and f = (reflectance or transmittance of the delta lobe) / |wi.z|, so the path
// weight is f |wi.z| / pdf in both cases. evalBsdf/pdfBsdf never include delta lobes.
struct BsdfSample {
  glm::vec3 wi{0.0f};
  glm::vec3 f{0.0f};       // f(wo, wi), no cosine
  float pdf = 0.0f;        // solid-angle pdf (for a delta lobe: the discrete lobe probability)
  glm::vec3 weight{0.0f};  // f |wi.z| / pdf: the factor the path throughput takes
  bool delta = false;      // true for perfectly specular lobes (no MIS with lights)
};

glm::vec3 evalBsdf(const Bsdf& bsdf, const glm::vec3& wo, const glm::vec3& wi);
float pdfBsdf(const Bsdf& bsdf, const glm::vec3& wo, const glm::vec3& wi);
// uLobe chooses the lobe, u the direction. Returns false when no direction was produced.
bool sampleBsdf(const Bsdf& bsdf, const glm::vec3& wo, float uLobe, const glm::vec2& u,
                BsdfSample& out);
// True when the BSDF has only delta lobes (light sampling is pointless).
bool isPurelySpecular(const Bsdf& bsdf);
// Albedo for the albedo AOV (the clamped baseColor).
glm::vec3 albedoOf(const Bsdf& bsdf);

// The shading frame (z = shading normal) is core's Frame; materials name it mat::Frame too.
using tessera::Frame;

}  // namespace tessera::mat
