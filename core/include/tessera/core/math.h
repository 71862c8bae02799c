// The small shared math of Tessera's libraries (camera, lights, materials, geometry): the
// constants, Rec. 709 luminance and a fast reciprocal square root. Header-only, allocation-free,
// every function pure and safe to call from any thread.
#pragma once

#include <xmmintrin.h>

#include <glm/glm.hpp>

namespace tessera {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 0.31830988618379067154f;

// Rec. 709 / sRGB-primaries luminance of a linear RGB colour (ITU-R BT.709 weights).
inline float luminance(const glm::vec3& c) {
  return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

// 1 / sqrt(x) for finite x > 0 (x = 0 gives +inf, like the exact expression): the SSE estimate
// (12 bits) refined by one Newton-Raphson step, relative error below 1e-6 -- a few float ulps,
// far below what unit vectors need -- at about half the latency of a square root followed by a
// division. The estimate's table is not specified by the ISA, so results differ in the last
// bits between CPU vendors: images are bit-identical per machine, not across vendors.
inline float fastRsqrt(float x) {
  const float y = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x)));
  // Newton-Raphson for f(y) = 1 / y^2 - x: y' = y (3 - x y^2) / 2.
  return y * (1.5f - 0.5f * x * y * y);
}

}  // namespace tessera
