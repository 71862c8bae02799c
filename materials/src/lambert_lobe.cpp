// The diffuse base under the dielectric specular coat: Lambert scaled by the energy the coat did
// not reflect (Kulla & Conty 2017, "albedo scaling" layering). See lobes.h for the derivation.
#include "lobes.h"

#include "tessera/materials/energy_compensation.h"
#include "tessera/materials/microfacet.h"
#include "tessera/materials/normal_mapping.h"

namespace tessera::mat::detail {

// Per channel: a tinted coat (specularTint) has one F0 per channel; the table lookups are shared.
glm::vec3 coatAlbedo(const LobeSetup& s, float mu) {
  if (!s.coat) return glm::vec3(0.0f);
  // A perfect mirror reflects exactly Schlick's F(mu).
  if (s.delta) return fresnelSchlick(s.coatF0, mu);
  const float e1 = albedoE1(mu, s.roughness), es = albedoEs(mu, s.roughness);
  glm::vec3 e = s.coatF0 * (e1 - es) + es;  // singleScatterAlbedo per channel
  if (s.compensate) {
    const float e1Avg = averageE1(s.roughness);
    e += multipleScatterFresnel(s.coatF0, e1Avg) * (1.0f - albedoE1(mu, s.roughness));
  }
  return glm::min(e, glm::vec3(1.0f));
}

glm::vec3 coatAlbedoAverage(const LobeSetup& s) {
  if (!s.coat) return glm::vec3(0.0f);
  // Cosine-weighted mean of Schlick's term: 2 int (1 - mu)^5 mu dmu = 1/21.
  if (s.delta) return s.coatF0 + (glm::vec3(1.0f) - s.coatF0) / 21.0f;
  const float e1Avg = averageE1(s.roughness), esAvg = averageEs(s.roughness);
  glm::vec3 e = s.coatF0 * (e1Avg - esAvg) + esAvg;
  if (s.compensate) e += multipleScatterFresnel(s.coatF0, e1Avg) * (1.0f - e1Avg);
  return glm::min(e, glm::vec3(1.0f));
}

glm::vec3 evalDiffuse(const LobeSetup& s, const glm::vec3& wo, const glm::vec3& wi) {
  if (s.wBase <= 0.0f || wo.z <= 0.0f || wi.z <= 0.0f) return glm::vec3(0.0f);
  const glm::vec3 lambert =
      s.bumpShadowing
          ? s.baseColor * (kInvPi * bumpShadowing(s.smoothNormal, glm::vec3(0.0f, 0.0f, 1.0f), wi))
          : s.baseColor * kInvPi;
  if (!s.coat) return lambert * s.wBase;  // no coat: exactly Lambert
  // f = wBase baseColor/pi (1 - Es(mu_o)) (1 - Es(mu_i)) / (1 - Es_avg): reciprocal, and
  // int f mu_i dwi = wBase baseColor (1 - Es(mu_o)) because 2 int (1 - Es) mu dmu = 1 - Es_avg.
  // A channel whose coat reflects everything leaves no diffuse light.
  const glm::vec3 rest = glm::vec3(1.0f) - coatAlbedoAverage(s);
  const glm::vec3 k = (glm::vec3(1.0f) - coatAlbedo(s, wo.z)) *
                      (glm::vec3(1.0f) - coatAlbedo(s, wi.z)) / glm::max(rest, glm::vec3(1e-6f));
  const glm::vec3 kept(rest.x <= 1e-6f ? 0.0f : k.x, rest.y <= 1e-6f ? 0.0f : k.y,
                       rest.z <= 1e-6f ? 0.0f : k.z);
  return lambert * (s.wBase * kept);
}

glm::vec3 diffuseAlbedo(const LobeSetup& s, float muO) {
  if (s.wBase <= 0.0f || muO <= 0.0f) return glm::vec3(0.0f);
  return s.baseColor * (s.wBase * (glm::vec3(1.0f) - coatAlbedo(s, muO)));
}

}  // namespace tessera::mat::detail
