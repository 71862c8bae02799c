// Shared by fromPixels() and the loaders: turns stored source levels into a Texture.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::tex::detail {

// Throws TextureError (prefixed with `what`) when a half or float level holds a NaN or an
// infinity; integer types cannot.
void checkFinite(const MipLevel& level, TexelType type, int channels, const std::string& what);

// Checks the levels (checkFinite), decodes half/float sRGB to linear (8/16-bit sRGB stays
// encoded), completes the pyramid down to 1x1 in `type` and wraps it in a Texture.
std::shared_ptr<const Texture> buildTexture(std::vector<MipLevel> levels, TexelType type,
                                            int channels, const TextureDesc& desc,
                                            const std::string& what);

}  // namespace tessera::tex::detail
