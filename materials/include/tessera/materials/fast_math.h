// Reciprocal square root for the path tracer's hot path: the SSE estimate
// (12 bits) refined by one Newton-Raphson step, relative error below 1e-6 -- a few float
// ulps, far below what unit vectors need -- at about half the latency of a square root
// followed by a division (measured: +2 % paths/s on the Cornell box from the two uses in hit
// reconstruction and point-light sampling; replacing a lone sqrt or division was slower).
// Results differ in the last bits between CPU vendors (the estimate's table is not specified by
// the ISA), so images are bit-identical per machine, not across vendors.
#pragma once

#include <xmmintrin.h>

namespace tessera::mat {

// 1 / sqrt(x) for finite x > 0 (x = 0 gives +inf, like the exact expression).
inline float fastRsqrt(float x) {
  const float y = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x)));
  // Newton-Raphson for f(y) = 1 / y^2 - x: y' = y (3 - x y^2) / 2.
  return y * (1.5f - 0.5f * x * y * y);
}

}  // namespace tessera::mat
