// Cosine-weighted hemisphere sampling (see bsdf.h).
#include "tessera/materials/bsdf.h"
#include "tessera/materials/microfacet.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace tessera::mat {

namespace {

// sin and cos on [-pi/4, pi/4] by their Taylor polynomials (degree 7 and 8): truncation error
// below 3e-7 there, i.e. float precision, without a libm call. Evaluated in Estrin's form
// (powers of t^2 side by side) rather than Horner's: the same terms with a shorter chain of
// dependent operations.
void sinCosQuarterPi(float t, float& s, float& c) {
  const float t2 = t * t, t4 = t2 * t2;
  s = t * ((1.0f - t2 * (1.0f / 6.0f)) + t4 * ((1.0f / 120.0f) - t2 * (1.0f / 5040.0f)));
  c = (1.0f - 0.5f * t2) + t4 * ((1.0f / 24.0f - t2 * (1.0f / 720.0f)) + t4 * (1.0f / 40320.0f));
}

}  // namespace

glm::vec3 sampleCosineHemisphere(const glm::vec2& u) {
  // Malley's method: a uniform point on the unit disk lifted to the hemisphere, z = sqrt(1 - r^2).
  // The disk point in polar form, r = sqrt(u.x), phi = (pi / 2) 4 u.y: 4 u.y is split into the
  // nearest integer q (a quadrant, 4 meaning 0) and a remainder a in [-1/2, 1/2], so that
  // phi = q pi/2 + a pi/2 with a pi/2 in [-pi/4, pi/4], where the polynomials above give sin and
  // cos; the quadrant turns (cos, sin) by q * 90 degrees with selects. Rounding uses the
  // 1.5 * 2^23 trick (adding it leaves the integer part in the low mantissa bits), so neither q
  // nor a waits for a float-int conversion, and z does not wait for phi: short dependency
  // chains, no division, no libm call. (Needs round-to-nearest, the default mode.)
  const float r = std::sqrt(u.x);
  const float z = std::sqrt(std::max(0.0f, 1.0f - u.x));
  constexpr float kRound = 0x1.8p23f;
  const float scaled = 4.0f * u.y;
  const float shifted = scaled + kRound;
  const float rounded = shifted - kRound;
  const unsigned q = std::bit_cast<unsigned>(shifted) & 3u;
  float s, c;
  sinCosQuarterPi((kPi / 2.0f) * (scaled - rounded), s, c);
  const bool swap = (q & 1u) != 0;  // q = 1, 3: (cos, sin) -> (-sin, cos), (sin, -cos)
  const float cx = swap ? s : c, cy = swap ? c : s;
  const float sx = (q == 1 || q == 2) ? -1.0f : 1.0f, sy = q >= 2 ? -1.0f : 1.0f;
  return {r * sx * cx, r * sy * cy, z};
}

}  // namespace tessera::mat
