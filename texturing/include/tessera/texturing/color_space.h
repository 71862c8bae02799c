// The sRGB transfer functions (IEC 61966-2-1), for programs that decode sRGB images themselves
// or encode linear radiance for display. Pure functions: thread-safe, no allocation; NaN stays
// NaN in srgbToLinear, linearToSrgb clamps its input to [0, 1] first (NaN gives 0).
#pragma once

namespace tessera::tex {

// Encoded value in [0, 1] -> linear: c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4.
float srgbToLinear(float encoded);
// Linear -> encoded, for display: 12.92 x for x <= 0.0031308, else 1.055 x^(1/2.4) - 0.055,
// with x = clamp(linear, 0, 1).
float linearToSrgb(float linear);

}  // namespace tessera::tex
