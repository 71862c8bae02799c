#include "color_space.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera::tex {

// IEC 61966-2-1: linear = c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4.
float srgbToLinear(float encoded) {
  if (encoded <= 0.04045f) return encoded / 12.92f;
  return static_cast<float>(std::pow((encoded + 0.055) / 1.055, 2.4));
}

float linearToSrgb(float linear) {
  const float x = std::clamp(linear, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

}  // namespace tessera::tex

namespace tessera::tex::detail {

namespace {
// 8-bit sources dominate; their 256 possible values are decoded through a table.
const std::array<float, 256>& eightBitTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = srgbToLinear(static_cast<float>(i) / 255.0f);
    return t;
  }();
  return table;
}
}  // namespace

void decodeSrgbRgba(float* rgba, std::size_t texelCount) {
  const auto& table = eightBitTable();
  for (std::size_t i = 0; i < texelCount * 4; ++i) {
    if (i % 4 == 3) continue;  // alpha is linear coverage
    const float c = rgba[i];
    const float scaled = c * 255.0f;
    const float nearest = std::round(scaled);
    if (c >= 0.0f && c <= 1.0f && static_cast<float>(nearest) / 255.0f == c) {
      rgba[i] = table[static_cast<int>(nearest)];
    } else {
      rgba[i] = srgbToLinear(c);
    }
  }
}

}  // namespace tessera::tex::detail
