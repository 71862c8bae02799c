// Fuzz target: encoded image bytes -> texture with its MIP pyramid (loadTextureFromMemory, the
// path of images embedded in glTF files), decoded as sRGB within a 1 GiB budget. A TextureError is
// the expected answer to bad input; any other exception, a crash or a sanitizer report is a
// finding.
#include <cstddef>
#include <cstdint>

#include "tessera/texturing/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  tessera::tex::TextureDesc desc;
  desc.colorSpace = tessera::tex::ColorSpace::Srgb;
  desc.maxBytes = std::size_t{1} << 30;  // a header claiming more is refused before decoding
  try {
    (void)tessera::tex::loadTextureFromMemory(data, size, "fuzz-image", desc);
  } catch (const tessera::tex::TextureError&) {
  }
  return 0;
}
