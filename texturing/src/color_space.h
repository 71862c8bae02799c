// sRGB decoding of texels, applied once when a texture is built (the transfer functions
// themselves are public: tessera/texturing/color_space.h).
#pragma once

#include <cstddef>

#include "tessera/texturing/color_space.h"

namespace tessera::tex::detail {

// Decodes the colour channels (not alpha) of RGBA texels in place.
void decodeSrgbRgba(float* rgba, std::size_t texelCount);

}  // namespace tessera::tex::detail
