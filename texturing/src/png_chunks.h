// A check of a PNG file's chunk structure before its bytes reach libpng: libpng allocates (and
// clears) a text or metadata chunk's buffer from the length the chunk claims before reading it,
// so a few hundred corrupt bytes claiming a 1 GB chunk cost a gigabyte and, on a slow machine,
// most of a minute per decode attempt. Each chunk up to IEND must fit in the bytes that follow.
#pragma once

#include <cstddef>
#include <string>

namespace tessera::tex::detail {

// The 8-byte PNG signature every PNG starts with.
inline constexpr std::size_t kPngSignatureBytes = 8;
// True when the bytes start with the PNG signature.
bool hasPngSignature(const unsigned char* bytes, std::size_t size);

// Throws TextureError naming `name`, the chunk and its offset when the bytes start with the PNG
// signature and a chunk claims more bytes than the data has left; anything else passes.
void checkPngChunks(const unsigned char* bytes, std::size_t size, const std::string& name);
// The same for a file, reading only the chunk headers. Unreadable files pass (the image reader
// reports them).
void checkPngFileChunks(const std::string& path);

}  // namespace tessera::tex::detail
