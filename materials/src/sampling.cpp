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
  // Malley's method: uniform disk (concentric map, Shirley & Chiu 1997) lifted to the hemisphere.
  // In both wedges of the map the angle is pi/4 * (b / a) in [-pi/4, pi/4] with a the larger
  // coordinate; the second wedge adds pi/2, which swaps sin and cos. The wedge choice is a
  // coin flip per sample, so it is made with selects rather than a (mispredicted) branch.
  const float ox = 2.0f * u.x - 1.0f, oy = 2.0f * u.y - 1.0f;
  if (ox == 0.0f && oy == 0.0f) return {0.0f, 0.0f, 1.0f};
  const bool xWedge = std::abs(ox) > std::abs(oy);
  const float r = xWedge ? ox : oy, other = xWedge ? oy : ox;
  float s, c;
  sinCosQuarterPi((kPi / 4.0f) * (other / r), s, c);
  const float x = r * (xWedge ? c : s), y = r * (xWedge ? s : c);
  return {x, y, std::sqrt(std::max(0.0f, 1.0f - x * x - y * y))};
}

}  // namespace tessera::mat
