// shadeLambertLanes (lambert_lanes.h). The loop body is PathIntegrator::scatterLambert's
// arithmetic written branch-free: every lane computes every step, and selects keep the steps
// the scalar vertex would have taken. This file is built with -fno-math-errno and
// -fno-trapping-math (renderer/CMakeLists.txt), without which GCC vectorises neither its square
// roots nor its selects; neither flag changes a result, only whether errno and the
// floating-point exception flags are set, which nothing reads.
#include "lambert_lanes.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

#include "path_vertex.h"
#include "tessera/core/frame.h"
#include "tessera/core/isa.h"
#include "tessera/core/math.h"
#include "tessera/core/sampling.h"
#include "tessera/renderer/render/surface_hit.h"

namespace tessera {

using path_vertex::maxComponent;

namespace {

// Conditions as lane masks (all bits set or none): one 32-bit mask type for every condition,
// as the vectoriser needs, and selects that keep both sides unconditional (so the compiler
// does not move a side's loads under the condition, where they could not vectorise).
using Mask = uint32_t;
inline Mask mask(bool b) {
  return 0u - static_cast<uint32_t>(b);
}
// m ? a : b, bit for bit.
inline float select(Mask m, float a, float b) {
  return std::bit_cast<float>((std::bit_cast<uint32_t>(a) & m) | (std::bit_cast<uint32_t>(b) & ~m));
}
inline glm::vec3 select(Mask m, const glm::vec3& a, const glm::vec3& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// path_vertex::powerHeuristic with its condition as a select.
inline float powerHeuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return select(mask(a2 + b2 > 0.0f), a2 / (a2 + b2), 0.0f);
}

}  // namespace

// Blocks of kBlock lanes, the last one partly past `count` (those lanes compute values nobody
// reads): a constant trip count per block lets the compiler load each input unconditionally and
// prove that no two arrays overlap, and one AVX2 vector (two SSE ones) takes a whole block.
TESSERA_ISA_CLONES void shadeLambertLanes(LambertLanes& l) {
  constexpr int kBlock = 8;
  static_assert(LambertLanes::kMax % kBlock == 0);
  const Mask shadows = mask(l.shadows), scatters = mask(l.scatters), roulette = mask(l.roulette);
  const int end = std::min(LambertLanes::kMax, (l.count + kBlock - 1) / kBlock * kBlock);
  for (int first = 0; first < end; first += kBlock)
    for (int k = first; k < first + kBlock; ++k) {
      const glm::vec3 p = loadLane(l.pX, l.pY, l.pZ, k), ng = loadLane(l.ngX, l.ngY, l.ngZ, k);
      const glm::vec3 n = loadLane(l.nX, l.nY, l.nZ, k);
      const glm::vec3 albedo = loadLane(l.albedoR, l.albedoG, l.albedoB, k);
      const glm::vec3 beta = loadLane(l.betaR, l.betaG, l.betaB, k);
      const glm::vec3 wo = -loadLane(l.dirX, l.dirY, l.dirZ, k);
      const float cosWo = glm::dot(wo, n);

      // Next-event estimation: f = albedo / pi, BSDF pdf = cos / pi (scatterLambert).
      const glm::vec3 ld = loadLane(l.lX, l.lY, l.lZ, k);
      const float distance = l.lDistance[k], lightPdf = l.lPdf[k];
      const Mask delta = mask(l.lightDelta[k] != 0);
      const float cosWi = glm::dot(ld, n);
      const Mask facing = mask(l.lightFound[k] != 0) & mask(cosWo > 0.0f) & mask(cosWi > 0.0f);
      const glm::vec3 f = select(facing, albedo * kInvPi, glm::vec3(0.0f));
      const Mask contributes = mask(maxComponent(f) > 0.0f);
      const float weight = select(delta, 1.0f, powerHeuristic(lightPdf, cosWi * kInvPi));
      const glm::vec3 radiance = loadLane(l.lR, l.lG, l.lB, k);
      const glm::vec3 c = select(contributes, f * radiance * (std::abs(cosWi) * weight / lightPdf),
                                 glm::vec3(0.0f)) *
                          beta;
      storeLane(c, l.cR, l.cG, l.cB, k);
      l.shadowTest[k] = static_cast<int32_t>(contributes & shadows & 1u);

      // The shadow ray (path_vertex.h, shadowRay): towards a point light's position or a
      // direction; towards a point on an area light re-aimed from the offset origin.
      const glm::vec3 so = offsetRayOrigin(p, ng, ld);
      const Mask infinite = mask(std::isinf(distance));
      const glm::vec3 d = p + distance * ld - so;
      const float length = glm::length(d);
      const Mask reaim = ~delta & ~infinite;
      const glm::vec3 sd = select(reaim, d / length, ld);
      storeLane(so, l.sOX, l.sOY, l.sOZ, k);
      storeLane(sd, l.sDX, l.sDY, l.sDZ, k);
      l.sTMax[k] = select(reaim, length * (1.0f - 1e-4f),
                          select(infinite, distance, distance * (1.0f - 1e-4f)));

      // BSDF sampling: a cosine-lobe direction, weight albedo; then the next segment and
      // Russian roulette (leaveVertex).
      const glm::vec3 wiLocal = sampleCosineHemisphere({l.u0[k], l.u1[k]});
      const float pdf = wiLocal.z * kInvPi;
      const Mask goes =
          scatters & mask(cosWo > 0.0f) & mask(luminance(albedo) > 0.0f) & mask(pdf > 0.0f);
      const glm::vec3 wi = Frame::fromNormal(n).toWorld(wiLocal);
      const glm::vec3 scattered = beta * albedo;
      const float q = std::min(0.95f, maxComponent(scattered));
      const Mask survives = ~roulette | ~(mask(q <= 0.0f) | mask(l.uRoulette[k] >= q));
      const glm::vec3 nextBeta = select(roulette, scattered * (1.0f / q), scattered);
      l.more[k] = static_cast<int32_t>(goes & survives & mask(maxComponent(nextBeta) > 0.0f) & 1u);
      storeLane(nextBeta, l.newBetaR, l.newBetaG, l.newBetaB, k);
      l.bsdfPdf[k] = pdf;
      storeLane(offsetRayOrigin(p, ng, wi), l.oX, l.oY, l.oZ, k);
      storeLane(wi, l.wiX, l.wiY, l.wiZ, k);
    }
}

}  // namespace tessera
