// checkExrHeader / checkExrFileHeader: walks the attributes of an OpenEXR file's headers (magic
// number, 4-byte version and flags, then per attribute a NUL-terminated name, a NUL-terminated
// type name, a 4-byte little-endian size and the value; an empty name ends a header). A single-part
// file has one header; a multi-part file has one per part, ended by an empty header.
#include "exr_header.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>

#include "tessera/texturing/texture.h"

namespace tessera::tex::detail {
namespace {

constexpr std::array<unsigned char, 4> kMagic = {0x76, 0x2f, 0x31, 0x01};
constexpr std::uint32_t kMultiPartFlag = 0x1000;
// OpenEXR reads a name or type name of up to 255 bytes and its NUL, whatever the long-names flag
// of the version field says, and refuses a longer one itself.
constexpr std::size_t kMaxTextBytes = 256;
constexpr std::size_t kShownNameBytes = 64;

// Reads up to `count` bytes at `offset` into `out`; returns how many it read (fewer at the end of
// the data).
using ByteReader =
    std::function<std::size_t(std::uint64_t offset, unsigned char* out, std::size_t count)>;

// Where the walk is, in data of `size` bytes named `name` in messages.
struct Cursor {
  std::uint64_t size;
  const ByteReader& read;
  const std::string& name;
  std::uint64_t offset = 0;
};

std::uint32_t littleEndian32(const unsigned char* b) {
  return std::uint32_t{b[0]} | (std::uint32_t{b[1]} << 8) | (std::uint32_t{b[2]} << 16) |
         (std::uint32_t{b[3]} << 24);
}

// An attribute name as it goes into a message: printable ASCII, anything else as '?', cut short.
std::string shown(const std::string& text) {
  std::string out;
  for (const char c : text.substr(0, kShownNameBytes)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (text.size() > kShownNameBytes) out += "...";
  return out;
}

TextureError corrupt(const Cursor& c, const std::string& what) {
  return TextureError(c.name + ": corrupt EXR header: " + what);
}

// Reads the NUL-terminated text at the cursor into `text` and moves past it. False (stop walking,
// OpenEXR reports the rest) at the end of the data or for a text longer than OpenEXR reads; throws
// when the data ends inside the text. `what` names the text in the message.
bool readText(Cursor& c, std::string& text, const std::function<std::string()>& what) {
  std::array<unsigned char, kMaxTextBytes> buffer{};
  const std::size_t got = c.read(c.offset, buffer.data(), buffer.size());
  if (got == 0) return false;
  const auto end = std::find(buffer.begin(), buffer.begin() + got, 0);
  if (end == buffer.begin() + got) {
    if (got == buffer.size()) return false;
    throw corrupt(c, what() + " at byte " + std::to_string(c.offset) +
                         " runs to the end of the file without its terminating NUL");
  }
  text.assign(buffer.begin(), end);
  c.offset += text.size() + 1;
  return true;
}

// Walks the attributes of the header at the cursor up to the empty name that ends it. Returns
// how many it has, or -1 when the walk stops early (the data ends, a name OpenEXR refuses).
int walkHeader(Cursor& c) {
  for (int attributes = 0;; ++attributes) {
    std::string attribute;
    std::string type;
    if (!readText(c, attribute, [] { return std::string("an attribute name"); })) return -1;
    if (attribute.empty()) return attributes;
    if (!readText(c, type, [&] { return "the type name of attribute '" + shown(attribute) + "'"; }))
      return -1;
    std::array<unsigned char, 4> sizeField{};
    if (c.read(c.offset, sizeField.data(), sizeField.size()) < sizeField.size()) return -1;
    c.offset += sizeField.size();
    const auto claimed = static_cast<std::int32_t>(littleEndian32(sizeField.data()));
    const std::uint64_t left = c.size - c.offset;  // the read above ended within the data
    if (claimed < 0 || static_cast<std::uint64_t>(claimed) > left) {
      throw corrupt(c, "attribute '" + shown(attribute) + "' claims " + std::to_string(claimed) +
                           " bytes, only " + std::to_string(left) + " left in the file");
    }
    c.offset += static_cast<std::uint64_t>(claimed);
  }
}

// Walks every header of OpenEXR data; anything without the magic number passes.
void walkHeaders(std::uint64_t size, const ByteReader& read, const std::string& name) {
  std::array<unsigned char, 8> start{};  // magic number, version and flags
  if (read(0, start.data(), start.size()) < start.size() ||
      !std::equal(kMagic.begin(), kMagic.end(), start.begin()))
    return;
  const bool multiPart = (littleEndian32(start.data() + 4) & kMultiPartFlag) != 0;
  Cursor c{size, read, name, start.size()};
  // A single part's header, or each part's up to the empty header that ends them (or a stop).
  for (;;) {
    const int attributes = walkHeader(c);
    if (attributes <= 0 || !multiPart) return;
  }
}

}  // namespace

void checkExrHeader(const unsigned char* bytes, std::size_t size, const std::string& name) {
  walkHeaders(
      size,
      [&](std::uint64_t offset, unsigned char* out, std::size_t count) -> std::size_t {
        if (offset >= size) return 0;
        const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(count, size - offset));
        std::memcpy(out, bytes + offset, n);
        return n;
      },
      name);
}

void checkExrFileHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;
  const auto end = in.tellg();
  if (end < 0) return;
  const auto size = static_cast<std::uint64_t>(end);
  walkHeaders(
      size,
      [&](std::uint64_t offset, unsigned char* out, std::size_t count) -> std::size_t {
        if (offset >= size) return 0;
        in.clear();
        in.seekg(static_cast<std::streamoff>(offset));
        in.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(count));
        return static_cast<std::size_t>(in.gcount());
      },
      path);
}

}  // namespace tessera::tex::detail
