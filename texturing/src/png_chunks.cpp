// checkPngChunks / checkPngFileChunks: walks the chunk headers (4-byte big-endian length, 4-byte
// type, data, 4-byte CRC) from the signature to IEND.
#include "png_chunks.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>

#include "tessera/texturing/texture.h"

namespace tessera::tex::detail {
namespace {

constexpr std::array<unsigned char, kPngSignatureBytes> kSignature = {0x89, 'P',  'N',  'G',
                                                                      '\r', '\n', 0x1a, '\n'};
constexpr std::uint64_t kChunkOverhead = 12;  // length, type, CRC

// Reads the 8-byte header at `offset` into `header`; false past the end of the data.
using HeaderReader = std::function<bool(std::uint64_t offset, unsigned char* header)>;

void walkChunks(std::uint64_t size, const HeaderReader& readHeader, const std::string& name) {
  unsigned char header[8];
  for (std::uint64_t offset = kSignature.size(); readHeader(offset, header);) {
    const std::uint64_t length =
        (std::uint64_t{header[0]} << 24) | (header[1] << 16) | (header[2] << 8) | header[3];
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    if (type == "IEND") return;  // the end, however it is cut off: nothing is read past it
    const std::uint64_t left = size - offset;  // readHeader guarantees offset + 8 <= size
    if (length + kChunkOverhead > left) {
      throw TextureError(name + ": corrupt PNG: the chunk at byte " + std::to_string(offset) +
                         " claims " + std::to_string(length) + " bytes of data, but only " +
                         std::to_string(left - 8) + " bytes follow its header");
    }
    offset += length + kChunkOverhead;
  }
}

}  // namespace

bool hasPngSignature(const unsigned char* bytes, std::size_t size) {
  return size >= kSignature.size() && std::memcmp(bytes, kSignature.data(), kSignature.size()) == 0;
}

void checkPngChunks(const unsigned char* bytes, std::size_t size, const std::string& name) {
  if (!hasPngSignature(bytes, size)) return;
  walkChunks(
      size,
      [&](std::uint64_t offset, unsigned char* header) {
        if (offset + 8 > size) return false;
        std::memcpy(header, bytes + offset, 8);
        return true;
      },
      name);
}

void checkPngFileChunks(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;
  const auto end = in.tellg();
  if (end < 0) return;
  const auto size = static_cast<std::uint64_t>(end);
  std::array<unsigned char, kPngSignatureBytes> signature{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(signature.data()), signature.size()) ||
      !hasPngSignature(signature.data(), signature.size()))
    return;
  walkChunks(
      size,
      [&](std::uint64_t offset, unsigned char* header) {
        if (offset + 8 > size) return false;
        in.seekg(static_cast<std::streamoff>(offset));
        return static_cast<bool>(in.read(reinterpret_cast<char*>(header), 8));
      },
      path);
}

}  // namespace tessera::tex::detail
