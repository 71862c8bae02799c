// Internal layout of tessera::tex::Texture (its storage layout, the pyramid, the mean colour)
// and the texel-addressing helpers every filter uses.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::tex {

namespace detail {

// How a texture's levels are stored (texel_format.h reads them).
struct TexelLayout {
  TexelType type = TexelType::Float;
  int channels = 4;                  // 1..4
  bool srgb = false;                 // 8/16-bit values still sRGB-encoded (decoded at lookup)
  const float* srgbTable = nullptr;  // srgb: linear value of every 8- or 16-bit code
  std::size_t bytesPerTexel() const {
    return static_cast<std::size_t>(channels) * static_cast<std::size_t>(texelTypeBytes(type));
  }
  // The channel holding alpha (linear whatever the colour space), or -1 without one.
  int alphaChannel() const { return channels == 2 ? 1 : channels == 4 ? 3 : -1; }
};

// Zero bytes after a level's last texel, so a 3-channel texel is read as one 4-lane word.
inline constexpr std::size_t kLevelPadding = 4;

// Sizes a level for `bytes` bytes of texels, which the caller then writes, plus the zeroed
// padding.
inline void resizeLevel(MipLevel& level, std::size_t bytes) {
  level.data.resize(bytes + kLevelPadding);
  for (std::size_t i = bytes; i < bytes + kLevelPadding; ++i) level.data[i] = std::byte{0};
}

// srgbToLinear(v * (1 / 255)) for every 8-bit value v (256 floats, built at first use).
const float* srgb8Table();
// srgbToLinear(v * (1 / 65535)) for every 16-bit value v (65536 floats, built at first use).
const float* srgb16Table();

}  // namespace detail

namespace detail {
struct StreamedSource;
}

struct Texture::Impl {
  int width = 0, height = 0;
  detail::TexelLayout layout;
  TextureDesc desc;
  std::vector<MipLevel> levels;  // levels[0] is the full-resolution image
  float mean[4] = {0, 0, 0, 1};  // the 1x1 level, decoded: the texture's mean colour
  // Set for a streamed texture (texture_cache.h): its levels hold sizes only, texels come from
  // the file through the cache.
  std::shared_ptr<const detail::StreamedSource> streamed;
};

namespace detail {

// Rows [y0, y1) of level `level` (a valid index) as linear RGBA, 4 floats a texel, into out:
// the stored texels decoded, or a streamed texture's read from its file.
void levelRowsRgba(const Texture::Impl& texture, int level, int y0, int y1, float* out);

// Maps an integer texel index onto [0, n) for the wrap mode; -1 means "outside, black".
inline int wrapTexelIndex(int i, int n, WrapMode mode) {
  if (static_cast<unsigned>(i) < static_cast<unsigned>(n)) return i;
  switch (mode) {
    case WrapMode::Repeat: {
      const int r = i % n;
      return r < 0 ? r + n : r;
    }
    case WrapMode::Mirror: {
      int r = i % (2 * n);
      if (r < 0) r += 2 * n;
      return r < n ? r : 2 * n - 1 - r;
    }
    case WrapMode::Clamp:
      return i < 0 ? 0 : n - 1;
    case WrapMode::Black:
      break;
  }
  return -1;
}

// Brings a texture coordinate into a range where texel indices cannot overflow an int, without
// changing the filtered result: one period for repeat/mirror, a band around [0, 1] otherwise
// (a footprint centred further out sees only edge or black texels).
inline float canonicalCoordinate(float t, WrapMode mode) {
  switch (mode) {
    case WrapMode::Repeat:
      return t - std::floor(t);
    case WrapMode::Mirror:
      return t - 2.0f * std::floor(0.5f * t);
    case WrapMode::Clamp:
    case WrapMode::Black:
      break;
  }
  return std::fmin(std::fmax(t, -64.0f), 65.0f);
}

}  // namespace detail
}  // namespace tessera::tex
