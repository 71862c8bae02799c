// A check of a GIF's logical screen size before its bytes reach OpenImageIO: OpenImageIO's GIF
// reader allocates the whole RGBA canvas of the size the header claims when it opens the file,
// before the loader sees the image's size, so a hundred corrupt bytes claiming a 26000 x 29000
// screen cost three gigabytes. The claimed size must pass tex::checkImageSize (the texel limits
// and desc.maxBytes) as an 8-bit RGBA image.
#pragma once

#include <cstddef>
#include <string>

#include "tessera/texturing/texture.h"

namespace tessera::tex::detail {

// Throws TextureError (TextureMemoryError over the budget) naming `name` when the bytes start
// with a GIF signature and the logical screen is empty or too large; anything else passes.
void checkGifHeader(const unsigned char* bytes, std::size_t size, const std::string& name,
                    const TextureDesc& desc);
// The same for a file, reading only its first 10 bytes. Unreadable files pass (the image reader
// reports them).
void checkGifFileHeader(const std::string& path, const TextureDesc& desc);

}  // namespace tessera::tex::detail
