// The Bsdf mixture: lobe weights from the parameters, one-sample MIS lobe selection by the
// estimated directional albedo of each lobe at wo, and the matching combined pdf.
#include "tessera/materials/bsdf.h"

#include "lobes.h"
#include "tessera/materials/energy_compensation.h"
#include "tessera/materials/microfacet.h"
#include "tessera/materials/normal_mapping.h"

#include <algorithm>

namespace tessera::mat {

namespace {
constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};  // the shading normal in the local frame
}  // namespace

namespace detail {

LobeSetup makeSetup(const Bsdf& b, bool viewedFromBelow) {
  LobeSetup s;
  s.bumpShadowing = hasBumpShadowing(b);
  if (s.bumpShadowing) {
    // Seen from below, the lobes' normal is -z and the smooth normal -ns; mirrored in the sheet's
    // plane (x, y, z) -> (x, y, -z), that is (-ns.x, -ns.y, ns.z).
    const glm::vec3& n = b.smoothNormal;
    s.smoothNormal = viewedFromBelow ? glm::vec3(-n.x, -n.y, n.z) : n;
  }
  s.baseColor = glm::clamp(b.baseColor, glm::vec3(0.0f), glm::vec3(1.0f));
  s.roughness = std::clamp(b.roughness, 0.0f, 1.0f);
  s.alpha = alphaFromRoughness(s.roughness);
  s.delta = s.alpha < kDeltaAlpha;
  const float metallic = std::clamp(b.metallic, 0.0f, 1.0f);
  const float transmission = std::clamp(b.transmission, 0.0f, 1.0f);
  s.wMetal = metallic;
  s.wGlass = (1.0f - metallic) * transmission;
  s.wBase = (1.0f - metallic) * (1.0f - transmission);
  s.coatF0 = std::clamp(b.specular, 0.0f, 1.0f) *
             glm::clamp(b.specularTint, glm::vec3(0.0f), glm::vec3(1.0f));
  s.coat = std::max({s.coatF0.x, s.coatF0.y, s.coatF0.z}) > 0.0f && s.wBase > 0.0f;
  s.ior = std::clamp(b.ior, 1.001f, 4.0f);
  s.glassTint = s.baseColor * glm::clamp(b.transmissionTint, glm::vec3(0.0f), glm::vec3(1.0f));
  s.thinWalled = b.thinWalled;
  s.clearcoat = std::clamp(b.clearcoat, 0.0f, 1.0f);
  if (s.clearcoat > 0.0f) {
    s.clearcoatRoughness = std::clamp(b.clearcoatRoughness, 0.0f, 1.0f);
    s.clearcoatAlpha = alphaFromRoughness(s.clearcoatRoughness);
    s.clearcoatDelta = s.clearcoatAlpha < kDeltaAlpha;
  }
  // Only touch the tables when a GGX reflection lobe exists (pure Lambert never builds them).
  s.compensate = b.energyCompensation && !s.delta && (s.wMetal > 0.0f || s.coat) &&
                 averageE1(s.roughness) < 1.0f - 1e-6f;
  return s;
}

}  // namespace detail

namespace {

using detail::LobeSetup;

// Lobe-selection probabilities (sum 1, or all 0 when nothing scatters). Each is proportional to
// the lobe's (approximate) directional albedo at wo, which depends on wo only, so pdfBsdf can
// reproduce it exactly. A lobe with zero weight has f = 0 at this wo. Under a clear coat the
// other lobes' albedos are scaled by what the coat lets through, a(wo).
struct LobeProbabilities {
  float specular = 0.0f, cosine = 0.0f, glass = 0.0f, clearcoat = 0.0f;
};

LobeProbabilities lobeProbabilities(const LobeSetup& s, const glm::vec3& wo) {
  LobeProbabilities p;
  if (wo.z > 0.0f) {
    p.specular = luminance(detail::specularAlbedo(s, wo.z));
    p.cosine =
        luminance(detail::diffuseAlbedo(s, wo.z) + detail::multipleScatteringAlbedo(s, wo.z));
  }
  if (s.wGlass > 0.0f) p.glass = s.wGlass * detail::glassSelectionWeight(s, wo.z);
  if (s.clearcoat > 0.0f && wo.z > 0.0f) {
    p.clearcoat = detail::clearcoatAlbedo(s, wo.z);
    const float through = 1.0f - p.clearcoat;
    p.specular *= through;
    p.cosine *= through;
    p.glass *= through;
  }
  const float total = p.specular + p.cosine + p.glass + p.clearcoat;
  if (!(total > 0.0f)) return {};
  p.specular /= total;
  p.cosine /= total;
  p.glass /= total;
  p.clearcoat /= total;
  return p;
}

glm::vec3 evalSetup(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  glm::vec3 f = detail::evalDiffuse(s, wo, wi);
  if (s.wMetal > 0.0f || s.coat) {
    f += detail::evalSpecular(s, wo, wi) + detail::evalMultipleScattering(s, wo, wi);
  }
  if (s.wGlass > 0.0f) f += detail::evalGlass(s, wo, wi);
  if (s.clearcoat > 0.0f) {
    f *= detail::clearcoatTransmittance(s, wo.z) * detail::clearcoatTransmittance(s, wi.z);
    f += detail::evalClearcoat(s, wo, wi);
  }
  return f;
}

float pdfSetup(const LobeSetup& s, const LobeProbabilities& p, const glm::vec3& wo,
               const glm::vec3& wi) {
  float pdf = 0.0f;
  if (p.cosine > 0.0f && wo.z > 0.0f && wi.z > 0.0f) pdf += p.cosine * (wi.z * kInvPi);
  if (p.specular > 0.0f) pdf += p.specular * detail::pdfSpecular(s, wo, wi);
  if (p.glass > 0.0f) pdf += p.glass * detail::pdfGlass(s, wo, wi);
  if (p.clearcoat > 0.0f) pdf += p.clearcoat * detail::pdfClearcoat(s, wo, wi);
  return pdf;
}

// A thin-walled sheet looks the same from both sides: a wo below it is mirrored to the side the
// lobes are written for (and the directions with it).
bool seenFromBelow(const Bsdf& b, const glm::vec3& wo) {
  return b.thinWalled && wo.z < 0.0f;
}
glm::vec3 mirrored(const glm::vec3& w) {
  return {w.x, w.y, -w.z};
}

}  // namespace

// Fast paths (isLambertOnly): without metal, glass, a specular or a clear coat the mixture is one
// Lambert lobe (makeSetup gives wBase = 1, no coat, lobe probability 1 for the cosine lobe), so
// the lobe set-up is skipped; results are identical to the general path.

glm::vec3 evalBsdf(const Bsdf& bsdf, const glm::vec3& wo, const glm::vec3& wi) {
  if (isLambertOnly(bsdf)) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 f = glm::clamp(bsdf.baseColor, glm::vec3(0.0f), glm::vec3(1.0f)) * kInvPi;
    return hasBumpShadowing(bsdf) ? f * bumpShadowing(bsdf.smoothNormal, kUp, wi) : f;
  }
  if (seenFromBelow(bsdf, wo))
    return evalSetup(detail::makeSetup(bsdf, true), mirrored(wo), mirrored(wi));
  return evalSetup(detail::makeSetup(bsdf), wo, wi);
}

float pdfBsdf(const Bsdf& bsdf, const glm::vec3& wo, const glm::vec3& wi) {
  if (isLambertOnly(bsdf)) {
    const bool scatters =
        luminance(glm::clamp(bsdf.baseColor, glm::vec3(0.0f), glm::vec3(1.0f))) > 0.0f;
    return scatters && wo.z > 0.0f && wi.z > 0.0f ? wi.z * kInvPi : 0.0f;
  }
  const LobeSetup s = detail::makeSetup(bsdf);
  if (seenFromBelow(bsdf, wo)) {
    return pdfSetup(s, lobeProbabilities(s, mirrored(wo)), mirrored(wo), mirrored(wi));
  }
  return pdfSetup(s, lobeProbabilities(s, wo), wo, wi);
}

namespace {

// A delta sample of a lobe under the clear coat passes through it towards wo and wi.
void attenuateByClearcoat(const LobeSetup& s, const glm::vec3& wo, BsdfSample& out) {
  if (s.clearcoat <= 0.0f) return;
  out.f *= detail::clearcoatTransmittance(s, wo.z) * detail::clearcoatTransmittance(s, out.wi.z);
}

// sampleBsdf for the general lobe mixture (everything but the weight); wo already mirrored when
// the sheet is viewed from below.
bool sampleMixture(const Bsdf& bsdf, bool viewedFromBelow, const glm::vec3& wo, float uLobe,
                   const glm::vec2& u, BsdfSample& out) {
  const LobeSetup s = detail::makeSetup(bsdf, viewedFromBelow);
  const LobeProbabilities p = lobeProbabilities(s, wo);
  if (p.specular + p.cosine + p.glass + p.clearcoat <= 0.0f) return false;
  out.delta = false;
  glm::vec3 wi;
  // Step 1: choose a lobe with uLobe (the clear coat takes the top p.clearcoat of [0, 1)); the
  // remainder of uLobe is rescaled for the glass lobe's reflect/refract choice.
  if (p.clearcoat > 0.0f && uLobe >= 1.0f - p.clearcoat) {
    if (!detail::sampleClearcoat(s, wo, u, out)) return false;
    if (out.delta) {
      out.pdf *= p.clearcoat;
      return true;
    }
    wi = out.wi;
  } else if (uLobe < p.specular) {
    if (s.delta) {  // perfect mirror: f includes 1 / mu_i so that f mu_i / pdf is the weight
      out.wi = glm::vec3(-wo.x, -wo.y, wo.z);
      out.f = detail::specularFresnel(s, wo.z) / wo.z;
      out.pdf = p.specular;
      out.delta = true;
      attenuateByClearcoat(s, wo, out);
      return true;
    }
    if (!detail::sampleSpecular(s, wo, u, wi)) return false;
  } else if (uLobe < p.specular + p.cosine || p.glass <= 0.0f) {
    wi = sampleCosineHemisphere(u);
  } else {
    const float uChoice = std::min((uLobe - p.specular - p.cosine) / p.glass, 0.99999994f);
    if (!detail::sampleGlass(s, wo, uChoice, u, out)) return false;
    if (out.delta) {
      out.pdf *= p.glass;
      attenuateByClearcoat(s, wo, out);
      return out.pdf > 0.0f;
    }
    wi = out.wi;
  }
  // Step 2: a non-delta direction carries the full f and the combined one-sample-MIS pdf of all
  // non-delta lobes (balance over lobes), identical to evalBsdf / pdfBsdf at wi.
  out.wi = wi;
  out.f = evalSetup(s, wo, wi);
  out.pdf = pdfSetup(s, p, wo, wi);
  return out.pdf > 0.0f;
}

}  // namespace

bool sampleBsdf(const Bsdf& bsdf, const glm::vec3& wo, float uLobe, const glm::vec2& u,
                BsdfSample& out) {
  if (isLambertOnly(bsdf)) {  // f cos / pdf = (color / pi) cos / (cos / pi) = color
    const glm::vec3 color = glm::clamp(bsdf.baseColor, glm::vec3(0.0f), glm::vec3(1.0f));
    if (wo.z <= 0.0f || !(luminance(color) > 0.0f)) return false;
    out.wi = sampleCosineHemisphere(u);
    const float shadowing =
        hasBumpShadowing(bsdf) ? bumpShadowing(bsdf.smoothNormal, kUp, out.wi) : 1.0f;
    out.f = color * (kInvPi * shadowing);
    out.pdf = out.wi.z * kInvPi;
    out.weight = color * shadowing;
    out.delta = false;
    return out.pdf > 0.0f;
  }
  if (seenFromBelow(bsdf, wo)) {
    if (!sampleMixture(bsdf, true, mirrored(wo), uLobe, u, out)) return false;
    out.wi = mirrored(out.wi);
  } else if (!sampleMixture(bsdf, false, wo, uLobe, u, out)) {
    return false;
  }
  out.weight = out.f * (std::abs(out.wi.z) / out.pdf);
  return true;
}

bool isPurelySpecular(const Bsdf& bsdf) {
  if (isLambertOnly(bsdf)) return false;
  const LobeSetup s = detail::makeSetup(bsdf);
  // Without a diffuse base every remaining lobe (mirror, glass) is delta when alpha is tiny;
  // a clear coat must be a mirror too.
  return s.wBase <= 0.0f && s.delta && (s.clearcoat <= 0.0f || s.clearcoatDelta);
}

glm::vec3 albedoOf(const Bsdf& bsdf) {
  return glm::clamp(bsdf.baseColor, 0.0f, 1.0f);
}

}  // namespace tessera::mat
