// The constant-Lambert path vertex for a packet's paths at once, as a structure of arrays: the
// arithmetic of PathIntegrator::scatterLambert (next-event estimate, shadow ray, cosine-lobe
// direction, throughput, the next segment and Russian roulette) in loops across the paths that
// the compiler vectorises (SSE, or AVX2 where the CPU has it: core/isa.h).
//
// Every value is computed with the same floating-point operations in the same order as the
// scalar vertex (the same inline helpers: glm::dot, Frame, sampleCosineHemisphere,
// offsetRayOrigin), so a path gives the same bits whichever of the two shades it. What stays
// with the caller: which paths qualify (flat or unbent normals, see path_packet.cpp),
// the random numbers (drawn from each path's sampler in the scalar order), emission, first-hit
// AOVs and writing the results back.
//
// Thread-safety: plain data and a pure function. Allocation: none. Degenerate inputs: as the
// scalar vertex (a zero pdf ends the path; non-finite values propagate the same way).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace tessera {

struct LambertLanes {
  static constexpr int kMax = 16;
  int count = 0;
  // The round's settings, the same for every lane.
  bool shadows = true;    // shadow rays are traced (else the light always counts unoccluded)
  bool scatters = true;   // the vertex samples a direction (its depth is not the last traced)
  bool roulette = false;  // the next segment goes through Russian roulette (depth + 1 > 3)
  // In: the incoming ray's direction, the hit point, its geometric normal, the shading normal
  // on the viewer's side, the albedo, the path's throughput.
  float dirX[kMax], dirY[kMax], dirZ[kMax];
  float pX[kMax], pY[kMax], pZ[kMax];
  float ngX[kMax], ngY[kMax], ngZ[kMax];
  float nX[kMax], nY[kMax], nZ[kMax];
  float albedoR[kMax], albedoG[kMax], albedoB[kMax];
  float betaR[kMax], betaG[kMax], betaB[kMax];
  // In: the light sample (lightFound 0: none), and the vertex's random numbers.
  int32_t lightFound[kMax], lightDelta[kMax];
  float lX[kMax], lY[kMax], lZ[kMax], lDistance[kMax];
  float lR[kMax], lG[kMax], lB[kMax], lPdf[kMax];
  float u0[kMax], u1[kMax], uRoulette[kMax];
  // Out: the next-event contribution (throughput applied) and its shadow ray.
  int32_t shadowTest[kMax];
  float cR[kMax], cG[kMax], cB[kMax];
  float sOX[kMax], sOY[kMax], sOZ[kMax], sDX[kMax], sDY[kMax], sDZ[kMax], sTMax[kMax];
  // Out: whether the path goes on, and then its new throughput, BSDF pdf and next ray (leaving
  // from the hit point, tMax infinite).
  int32_t more[kMax];
  float newBetaR[kMax], newBetaG[kMax], newBetaB[kMax], bsdfPdf[kMax];
  float oX[kMax], oY[kMax], oZ[kMax], wiX[kMax], wiY[kMax], wiZ[kMax];
};

// Lane k of three of the arrays above as a vector, and back. (References to the arrays, not
// pointers: the vectoriser then still sees which array of LambertLanes each access is.)
using LaneArray = float[LambertLanes::kMax];
inline glm::vec3 loadLane(const LaneArray& x, const LaneArray& y, const LaneArray& z, int k) {
  return {x[k], y[k], z[k]};
}
inline void storeLane(const glm::vec3& v, LaneArray& x, LaneArray& y, LaneArray& z, int k) {
  x[k] = v.x;
  y[k] = v.y;
  z[k] = v.z;
}

// Lanes 0 .. count - 1 of `l`: its outputs from its inputs.
void shadeLambertLanes(LambertLanes& l);

}  // namespace tessera
