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
#include <string_view>
#include <utility>
#include <vector>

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

// The value sizes OpenEXR's readers take for the attribute types of fixed size, whatever size the
// attribute claims (the attribute layouts of "The OpenEXR File Layout", OpenEXR documentation).
// A claim that differs would make OpenEXR read into the next attribute and lose its place.
constexpr std::pair<std::string_view, std::uint32_t> kFixedValueBytes[] = {
    {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
    {"compression", 1}, {"double", 8},   {"envmap", 1},
    {"float", 4},       {"int", 4},      {"keycode", 28},
    {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
    {"m44f", 64},       {"m44d", 128},   {"rational", 8},
    {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
    {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
    {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
// Channel lists and string vectors are read whole to check their structure; beyond this size
// (a million channels) the attribute is refused.
constexpr std::uint32_t kMaxListBytes = 16u << 20;
// A channel of a channel list after its name: pixel type, pLinear and 3 reserved bytes, x and y
// sampling.
constexpr std::uint32_t kChannelFieldBytes = 16;

std::vector<unsigned char> readValue(const Cursor& c, const std::string& attribute,
                                     std::uint32_t claimed) {
  if (claimed > kMaxListBytes) {
    throw corrupt(c, "attribute '" + shown(attribute) + "' claims " + std::to_string(claimed) +
                         " bytes, more than " + std::to_string(kMaxListBytes) +
                         " for a list of its type");
  }
  std::vector<unsigned char> value(claimed);
  if (c.read(c.offset, value.data(), claimed) < claimed) value.clear();  // checked by the caller
  return value;
}

// OpenEXR reads a channel list channel by channel up to an empty name, not up to the size the
// attribute claims: the empty name must be the attribute's last byte.
void checkChannelList(const Cursor& c, const std::string& attribute, std::uint32_t claimed) {
  const std::vector<unsigned char> value = readValue(c, attribute, claimed);
  std::size_t at = 0;
  while (at < value.size() && value[at] != 0) {
    const auto end = std::find(value.begin() + static_cast<std::ptrdiff_t>(at), value.end(), 0);
    const auto nameBytes = static_cast<std::size_t>(end - value.begin()) - at;
    if (end == value.end() || nameBytes >= kMaxTextBytes) break;
    at += nameBytes + 1 + kChannelFieldBytes;
  }
  if (at + 1 != value.size() || value[at] != 0) {
    throw corrupt(c, "channel list '" + shown(attribute) + "' does not end with its " +
                         std::to_string(claimed) + " bytes");
  }
}

// A string vector is a sequence of (4-byte length, characters) filling the claimed size; OpenEXR
// sizes each string from its length before reading it.
void checkStringVector(const Cursor& c, const std::string& attribute, std::uint32_t claimed) {
  const std::vector<unsigned char> value = readValue(c, attribute, claimed);
  std::uint64_t at = 0;
  while (at < claimed) {
    const bool lengthFits = at + 4 <= value.size();
    const auto length = lengthFits ? static_cast<std::int32_t>(littleEndian32(&value[at])) : -1;
    if (length < 0 || at + 4 + static_cast<std::uint64_t>(length) > claimed) {
      throw corrupt(c, "string vector '" + shown(attribute) + "' has a string running past its " +
                           std::to_string(claimed) + " bytes");
    }
    at += 4 + static_cast<std::uint64_t>(length);
  }
}

// A tile description (x size, y size: 4-byte little-endian each, then the level mode). Readers
// allocate a whole tile's pixels, whatever the image's size, so a tile may not claim more than an
// image may (kMaxTextureSide a side, kMaxTexturePixels in all).
void checkTileSize(const Cursor& c, const std::string& attribute) {
  std::array<unsigned char, 8> size{};
  if (c.read(c.offset, size.data(), size.size()) < size.size()) return;
  const std::uint64_t x = littleEndian32(size.data()), y = littleEndian32(size.data() + 4);
  if (x > kMaxTextureSide || y > kMaxTextureSide || x * y > kMaxTexturePixels) {
    throw corrupt(c, "tile description '" + shown(attribute) + "' claims tiles of " +
                         std::to_string(x) + " x " + std::to_string(y) + " pixels, more than " +
                         "an image may have");
  }
}

// Checks that OpenEXR reads the value of `attribute` of `type` within the `claimed` bytes that
// follow the cursor (already known to be in the data): the fixed-size types, channel lists,
// string vectors and preview images, whose reader sizes the pixels from the width and height.
void checkValue(const Cursor& c, const std::string& attribute, const std::string& type,
                std::uint32_t claimed) {
  for (const auto& [fixedType, bytes] : kFixedValueBytes) {
    if (type == fixedType && claimed != bytes) {
      throw corrupt(c, "attribute '" + shown(attribute) + "' of type " + type + " claims " +
                           std::to_string(claimed) + " bytes, not " + std::to_string(bytes));
    }
  }
  if (type == "tiledesc") checkTileSize(c, attribute);
  if (type == "chlist") checkChannelList(c, attribute, claimed);
  if (type == "stringvector") checkStringVector(c, attribute, claimed);
  if (type == "preview") {
    std::array<unsigned char, 8> size{};
    const bool read = claimed >= size.size() && c.read(c.offset, size.data(), 8) == 8;
    const std::uint64_t pixels =
        std::uint64_t{littleEndian32(size.data())} * littleEndian32(size.data() + 4);
    if (!read || pixels > claimed || 8 + 4 * pixels != claimed) {
      throw corrupt(c, "preview image '" + shown(attribute) + "' does not fill its " +
                           std::to_string(claimed) + " bytes");
    }
  }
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
    checkValue(c, attribute, type, static_cast<std::uint32_t>(claimed));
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
        if (n > 0) std::memcpy(out, bytes + offset, n);  // `out` may be null when n is 0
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
