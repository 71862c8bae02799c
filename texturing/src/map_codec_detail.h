// Shared by the map codecs' source files (map_codec.h): the code range of a bit depth, rounding
// to codes, and the Y'CbCr 4:2:0 codec's encoder and decoder.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "tessera/texturing/map_codec.h"

namespace tessera::tex::detail {

inline int maxCode(int bits) {
  return (1 << bits) - 1;
}

// The value of a code, code * (1 / maxCode): what texture lookups and OpenImageIO's
// conversion of an 8/16-bit file give (docs/texturing.md, "Texel storage").
inline float codeScale(int bits) {
  return 1.0f / static_cast<float>(maxCode(bits));
}

// round(v * maxCode), v clamped to [0, 1] (NaN -> 0).
inline std::uint16_t toCode(float v, int bits) {
  const float c = v > 0.0f ? std::min(v, 1.0f) : 0.0f;
  return static_cast<std::uint16_t>(std::lround(c * static_cast<float>(maxCode(bits))));
}

EncodedMap encodeYCbCr420(const MapCodecParams& params, const MapImage& rgb);
MapImage decodeYCbCr420(const EncodedMap& encoded);
// Throws TextureError when the levels are outside what the range holds.
void checkYCbCrParams(const MapCodecParams& params);

}  // namespace tessera::tex::detail
