// checkGifHeader / checkGifFileHeader: the signature ("GIF87a" or "GIF89a", though any "GIF"
// prefix is treated as one) and the logical screen descriptor's width and height, 16-bit
// little-endian at bytes 6 and 8 (GIF89a specification, sec. 18).
#include "gif_header.h"

#include <cstring>
#include <fstream>

namespace tessera::tex::detail {
namespace {

constexpr std::size_t kHeaderBytes = 10;  // signature, version, screen width and height

void checkScreen(const unsigned char* h, const std::string& name, const TextureDesc& desc) {
  if (std::memcmp(h, "GIF", 3) != 0) return;
  const long long width = h[6] | (h[7] << 8), height = h[8] | (h[9] << 8);
  checkImageSize(width, height, 4, 4, desc, name, TexelType::Uint8);
}

}  // namespace

void checkGifHeader(const unsigned char* bytes, std::size_t size, const std::string& name,
                    const TextureDesc& desc) {
  if (size >= kHeaderBytes) checkScreen(bytes, name, desc);
}

void checkGifFileHeader(const std::string& path, const TextureDesc& desc) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[kHeaderBytes];
  if (!in.read(reinterpret_cast<char*>(header), kHeaderBytes)) return;
  checkScreen(header, path, desc);
}

}  // namespace tessera::tex::detail
