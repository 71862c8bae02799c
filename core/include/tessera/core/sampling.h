// Sampling warps from uniform numbers in [0, 1)^2 (pbrt-v4 ch. A.5): the unit disk and the
// cosine-weighted hemisphere. Pure, allocation-free, thread-safe; no libm call on the way.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

#include "tessera/core/math.h"

namespace tessera {

namespace sampling_detail {

// sin and cos on [-pi/4, pi/4] by their Taylor polynomials (degree 7 and 8): truncation error
// below 3e-7 there, i.e. float precision, without a libm call. Evaluated in Estrin's form
// (powers of t^2 side by side) rather than Horner's: the same terms with a shorter chain of
// dependent operations.
inline void sinCosQuarterPi(float t, float& s, float& c) {
  const float t2 = t * t, t4 = t2 * t2;
  s = t * ((1.0f - t2 * (1.0f / 6.0f)) + t4 * ((1.0f / 120.0f) - t2 * (1.0f / 5040.0f)));
  c = (1.0f - 0.5f * t2) + t4 * ((1.0f / 24.0f - t2 * (1.0f / 720.0f)) + t4 * (1.0f / 40320.0f));
}

}  // namespace sampling_detail

// A uniform point on the unit disk in polar form, r = sqrt(u.x), phi = (pi / 2) 4 u.y: 4 u.y
// is split into the nearest integer q (a quadrant, 4 meaning 0) and a remainder a in
// [-1/2, 1/2], so that phi = q pi/2 + a pi/2 with a pi/2 in [-pi/4, pi/4], where the
// polynomials above give sin and cos; the quadrant turns (cos, sin) by q * 90 degrees with
// selects. Rounding uses the 1.5 * 2^23 trick (adding it leaves the integer part in the low
// mantissa bits), so neither q nor a waits for a float-int conversion: short dependency chains,
// no division. (Needs round-to-nearest, the default mode.)
inline glm::vec2 sampleUniformDisk(const glm::vec2& u) {
  const float r = std::sqrt(u.x);
  constexpr float kRound = 0x1.8p23f;
  const float scaled = 4.0f * u.y;
  const float shifted = scaled + kRound;
  const float rounded = shifted - kRound;
  const unsigned q = std::bit_cast<unsigned>(shifted) & 3u;
  float s, c;
  sampling_detail::sinCosQuarterPi((kPi / 2.0f) * (scaled - rounded), s, c);
  const bool swap = (q & 1u) != 0;  // q = 1, 3: (cos, sin) -> (-sin, cos), (sin, -cos)
  const float cx = swap ? s : c, cy = swap ? c : s;
  const float sx = (q == 1 || q == 2) ? -1.0f : 1.0f, sy = q >= 2 ? -1.0f : 1.0f;
  return {r * sx * cx, r * sy * cy};
}

// Cosine-weighted hemisphere direction (z up), pdf = cos / pi: Malley's method, the disk point
// above lifted to the hemisphere, z = sqrt(1 - r^2) (computed from u.x, not from the disk
// point, so that it does not wait for the angle).
inline glm::vec3 sampleCosineHemisphere(const glm::vec2& u) {
  const float z = std::sqrt(std::max(0.0f, 1.0f - u.x));
  const glm::vec2 d = sampleUniformDisk(u);
  return {d.x, d.y, z};
}

}  // namespace tessera
