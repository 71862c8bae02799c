// Cosine-weighted hemisphere sampling (see bsdf.h).
#include "tessera/materials/bsdf.h"
#include "tessera/materials/microfacet.h"

#include <algorithm>
#include <cmath>

namespace tessera::mat {

namespace {

// sin and cos on [-pi/4, pi/4] by their Taylor polynomials (degree 7 and 8): truncation error
// below 3e-7 there, i.e. float precision, without a libm call.
void sinCosQuarterPi(float t, float& s, float& c) {
  const float t2 = t * t;
  s = t * (1.0f + t2 * (-1.0f / 6.0f + t2 * (1.0f / 120.0f + t2 * (-1.0f / 5040.0f))));
  c = 1.0f + t2 * (-0.5f + t2 * (1.0f / 24.0f + t2 * (-1.0f / 720.0f + t2 * (1.0f / 40320.0f))));
}

}  // namespace

glm::vec3 sampleCosineHemisphere(const glm::vec2& u) {
  // Malley's method: a uniform point on the unit disk lifted to the hemisphere, z = sqrt(1 - r^2).
  // The disk point in polar form, r = sqrt(u.x), phi uniform: phi is a quadrant q (from u.y)
  // plus an angle a in [-pi/4, pi/4), whose sin and cos come from the polynomials above; the
  // quadrant turns (cos a, sin a) by q * 90 degrees with selects. (phi covers [-pi/4, 7pi/4),
  // a turned copy of [0, 2pi): still uniform.) z does not wait for phi: short dependency chains,
  // no division, no libm call.
  const float r = std::sqrt(u.x);
  const float z = std::sqrt(std::max(0.0f, 1.0f - u.x));
  const float scaled = 4.0f * u.y;
  const int q = std::min(static_cast<int>(scaled), 3);
  float s, c;
  sinCosQuarterPi((kPi / 2.0f) * (scaled - static_cast<float>(q) - 0.5f), s, c);
  const bool swap = (q & 1) != 0;  // q = 1, 3: (cos, sin) -> (-sin, cos), (sin, -cos)
  const float cx = swap ? s : c, cy = swap ? c : s;
  const float sx = (q == 1 || q == 2) ? -1.0f : 1.0f, sy = q >= 2 ? -1.0f : 1.0f;
  return {r * sx * cx, r * sy * cy, z};
}

}  // namespace tessera::mat
