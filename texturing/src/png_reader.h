// The texturing library's own PNG reader, on libpng: decodes a PNG file or PNG bytes in memory
// straight into the storage of a texture's level 0, in the file's own precision, with exactly
// the channels and values OpenImageIO's PNG reader gives for the same file (palette expanded to
// RGB or, with a tRNS chunk, RGBA; bit depths below 8 expanded to 8; 16-bit samples in the
// machine's byte order; interlaced images deinterlaced). Metadata chunks are not read: the
// loader's colour-space decision does not use them.
//
// One case is left to OpenImageIO: an image whose alpha is not everywhere opaque, because
// OpenImageIO premultiplies the colour by alpha on reading (with its gamma handling); the reader
// returns nothing for it and the caller reads the file through the OpenImageIO module instead.
// Opaque alpha is unchanged by that premultiplication, so those images are read here.
//
// Thread-safety: every function may be called from any thread (each call has its own libpng
// state). Allocation: level 0's bytes (tex::TexelAllocator) and libpng's row buffers, sized by
// the header after tex::checkImageSize() (and desc.maxBytes) accepted it. Errors: libpng's
// errors and a short read become TextureError naming the file; a file that cannot be opened or
// does not start with the PNG signature is not decoded here (nothing is returned).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "tessera/texturing/texture.h"

namespace tessera::tex::detail {

// Level 0 of a decoded PNG: `channels` (1-4) interleaved samples of `type` (Uint8, Uint16).
struct PngLevel {
  MipLevel level;
  TexelType type = TexelType::Uint8;
  int channels = 0;
};

// The decoded file, or nothing when it is not a PNG, cannot be opened, or has non-opaque alpha.
std::optional<PngLevel> readPngFile(const std::string& path, const TextureDesc& desc);
// The same for encoded bytes in memory; `name` names them in messages.
std::optional<PngLevel> readPngMemory(const unsigned char* bytes, std::size_t size,
                                      const TextureDesc& desc, const std::string& name);

// loadTexture() / loadTextureFromMemory() through the OpenImageIO module for every format,
// PNG included: what the loaders did before this reader, kept for the tests that compare the
// two readers.
std::shared_ptr<const Texture> loadTextureWithImageIo(const std::string& path,
                                                      const TextureDesc& desc);
std::shared_ptr<const Texture> loadTextureFromMemoryWithImageIo(const void* bytes, std::size_t size,
                                                                const std::string& name,
                                                                const TextureDesc& desc);

}  // namespace tessera::tex::detail
