// Texture construction: size and memory checks, storage in the source's texel type, the
// pyramid, and accessors.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "color_space.h"
#include "mip_pyramid.h"
#include "streamed_texture.h"
#include "texel_codec.h"
#include "texel_format.h"
#include "texture_builder.h"
#include "texture_impl.h"

namespace tessera::tex {
namespace {

// The saturating byte arithmetic and the byte text below repeat core/memory_budget.h's on
// purpose: the embeddable texturing package is installed and used on its own, without core.
constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

// a * b and a + b, saturating at kSaturated instead of wrapping.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  return a != 0 && b > kSaturated / a ? kSaturated : a * b;
}
std::uint64_t plus(std::uint64_t a, std::uint64_t b) {
  return b > kSaturated - a ? kSaturated : a + b;
}

// "1.5 GiB", "640 MiB", "100 bytes" (binary units).
std::string bytesText(std::uint64_t bytes) {
  if (bytes == kSaturated) return "more than 16 EiB";
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  for (; value >= 1024.0 && unit < 6; ++unit) value /= 1024.0;
  char text[48];
  if (unit == 0) {
    std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(text, sizeof text, value < 10.0 ? "%.1f %s" : "%.0f %s", value, units[unit]);
  }
  return text;
}

}  // namespace

const char* texelTypeName(TexelType type) {
  switch (type) {
    case TexelType::Uint8:
      return "uint8";
    case TexelType::Uint16:
      return "uint16";
    case TexelType::Half:
      return "half";
    case TexelType::Float:
      return "float";
  }
  return "unknown";
}

int texelTypeBytes(TexelType type) {
  switch (type) {
    case TexelType::Uint8:
      return 1;
    case TexelType::Uint16:
    case TexelType::Half:
      return 2;
    case TexelType::Float:
      return 4;
  }
  return 0;
}

std::uint64_t textureLoadBytes(long long width, long long height, int channels,
                               int fileBytesPerPixel, TexelType type) {
  if (width <= 0 || height <= 0) return 0;
  const auto w = static_cast<std::uint64_t>(width), h = static_cast<std::uint64_t>(height);
  const auto c = static_cast<std::uint64_t>(std::max(channels, 0));
  const std::uint64_t texelBytes = c * static_cast<std::uint64_t>(texelTypeBytes(type));
  // Every stored level (each side halved, rounded up to cover .tx levels, down to 1 x 1).
  std::uint64_t pyramid = 0;
  for (std::uint64_t lw = w, lh = h;; lw = std::max<std::uint64_t>(1, (lw + 1) / 2),
                     lh = std::max<std::uint64_t>(1, (lh + 1) / 2)) {
    pyramid = plus(pyramid, times(times(lw, lh), texelBytes));
    if (lw == 1 && lh == 1) break;
  }
  // While reading: the stored levels and the decoder's copy of the file's level 0.
  const std::uint64_t reading =
      plus(pyramid, times(times(w, h), static_cast<std::uint64_t>(std::max(fileBytesPerPixel, 0))));
  // While building the pyramid: the two float levels alive at once (levels 1 and 2 at most),
  // the four double rows of the first pass and a decoded float row of level 0.
  const std::uint64_t w1 = std::max<std::uint64_t>(1, (w + 1) / 2);
  const std::uint64_t h1 = std::max<std::uint64_t>(1, (h + 1) / 2);
  const std::uint64_t w2 = std::max<std::uint64_t>(1, (w1 + 1) / 2);
  const std::uint64_t h2 = std::max<std::uint64_t>(1, (h1 + 1) / 2);
  const std::uint64_t floats = times(plus(times(w1, h1), times(w2, h2)), times(c, 4));
  const std::uint64_t rows = plus(times(times(w1, c), 32), times(times(w, c), 4));
  return std::max(reading, plus(pyramid, plus(floats, rows)));
}

void checkImageSize(long long width, long long height, int channels, int fileBytesPerPixel,
                    const TextureDesc& desc, const std::string& what, TexelType type) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width < 1 || height < 1) throw TextureError(what + ": not a 2D image (" + size + ")");
  if (width > kMaxTextureSide || height > kMaxTextureSide) {
    throw TextureError(what + ": the image (" + size + ") is larger than " +
                       std::to_string(kMaxTextureSide) + " texels a side");
  }
  if (width * height > kMaxTexturePixels) {
    throw TextureError(what + ": the image (" + size + ") has more than " +
                       std::to_string(kMaxTexturePixels) + " texels");
  }
  const std::uint64_t needed = textureLoadBytes(width, height, channels, fileBytesPerPixel, type);
  if (desc.maxBytes != 0 && needed > desc.maxBytes) {
    throw TextureMemoryError(what + ": the image (" + size + ", " + std::to_string(channels) +
                             (channels == 1 ? " channel" : " channels") + ") needs " +
                             bytesText(needed) + ", more than the memory budget of " +
                             bytesText(desc.maxBytes));
  }
}

namespace detail {

void checkFinite(const MipLevel& level, TexelType type, int channels, const std::string& what) {
  if (type != TexelType::Half && type != TexelType::Float) return;
  const std::size_t values = static_cast<std::size_t>(level.width) * level.height * channels;
  std::vector<float> row;
  for (std::size_t i = 0; i < values; ++i) {
    float v;
    if (type == TexelType::Float) {
      std::memcpy(&v, level.data.data() + i * sizeof(float), sizeof v);
    } else {
      std::uint16_t h;
      std::memcpy(&h, level.data.data() + i * sizeof h, sizeof h);
      v = (h & 0x7c00u) == 0x7c00u ? NAN : 0.0f;  // exponent all ones: Inf or NaN
    }
    if (!std::isfinite(v)) {
      const std::size_t texel = i / channels;
      throw TextureError(what + ": NaN or infinite texel at (" +
                         std::to_string(texel % level.width) + ", " +
                         std::to_string(texel / level.width) + ")");
    }
  }
}

std::shared_ptr<const Texture> buildTexture(std::vector<MipLevel> levels, TexelType type,
                                            int channels, const TextureDesc& desc,
                                            const std::string& what) {
  TexelLayout layout;
  layout.type = type;
  layout.channels = channels;
  for (const MipLevel& level : levels) checkFinite(level, type, channels, what);
  // Colour space: 8/16-bit sRGB stays encoded (decoded by a table at lookup); half and float
  // are decoded to linear once, here, for every stored level.
  if (desc.colorSpace == ColorSpace::Srgb) {
    if (type == TexelType::Uint8 || type == TexelType::Uint16) {
      layout.srgb = true;
      layout.srgbTable = type == TexelType::Uint8 ? srgb8Table() : srgb16Table();
    } else {
      for (MipLevel& level : levels) {
        const std::size_t texels = static_cast<std::size_t>(level.width) * level.height;
        std::vector<float> linear(texels * channels);
        decodeTexels(level.data.data(), texels, layout, linear.data());
        decodeSrgbInPlace(linear.data(), texels, channels, layout.alphaChannel());
        encodeTexels(linear.data(), texels, layout, level.data.data());
      }
    }
  }
  completeMipPyramid(levels, layout);
  auto impl = std::make_unique<Texture::Impl>();
  impl->width = levels[0].width;
  impl->height = levels[0].height;
  impl->layout = layout;
  impl->desc = desc;
  impl->levels = std::move(levels);
  decodeRgba(impl->levels.back().data.data(), layout, impl->mean);
  return std::make_shared<const Texture>(std::move(impl));
}

}  // namespace detail

namespace {

// The argument checks both fromPixels() make.
void checkPixelArguments(int width, int height, int channels, const void* pixels) {
  if (width < 1 || height < 1)
    throw TextureError("Texture::fromPixels: size must be at least 1x1, got " +
                       std::to_string(width) + "x" + std::to_string(height));
  if (channels < 1 || channels > 4)
    throw TextureError("Texture::fromPixels: 1 to 4 channels supported, got " +
                       std::to_string(channels));
  if (pixels == nullptr) throw TextureError("Texture::fromPixels: null pixel pointer");
}

}  // namespace

std::shared_ptr<const Texture> Texture::fromPixels(int width, int height, int channels,
                                                   const float* pixels, const TextureDesc& desc) {
  return fromPixels(width, height, channels, TexelType::Float, pixels, desc);
}

std::shared_ptr<const Texture> Texture::fromPixels(int width, int height, int channels,
                                                   TexelType type, const void* pixels,
                                                   const TextureDesc& desc) {
  checkPixelArguments(width, height, channels, pixels);
  if (texelTypeBytes(type) == 0) throw TextureError("Texture::fromPixels: unknown texel type");
  checkImageSize(width, height, channels, 0, desc, "Texture::fromPixels", type);
  std::vector<MipLevel> levels(1);
  levels[0].width = width;
  levels[0].height = height;
  const std::size_t bytes = static_cast<std::size_t>(width) * height * channels *
                            static_cast<std::size_t>(texelTypeBytes(type));
  detail::resizeLevel(levels[0], bytes);
  std::memcpy(levels[0].data.data(), pixels, bytes);
  return detail::buildTexture(std::move(levels), type, channels, desc, "Texture::fromPixels");
}

Texture::Texture(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Texture::~Texture() = default;

int Texture::width() const {
  return impl_->width;
}
int Texture::height() const {
  return impl_->height;
}
int Texture::channels() const {
  return impl_->layout.channels;
}
TexelType Texture::texelType() const {
  return impl_->layout.type;
}
int Texture::levelCount() const {
  return static_cast<int>(impl_->levels.size());
}
const TextureDesc& Texture::desc() const {
  return impl_->desc;
}

const MipLevel& Texture::level(int index) const {
  if (index < 0) index = 0;
  if (index >= levelCount()) index = levelCount() - 1;
  return impl_->levels[index];
}

std::size_t Texture::texelBytes() const {
  std::size_t bytes = 0;
  for (const MipLevel& level : impl_->levels)
    bytes += static_cast<std::size_t>(level.width) * level.height * impl_->layout.bytesPerTexel();
  return bytes;
}

// A streamed texture's levels hold no texels: only the bookkeeping counts (texture_cache.h).
std::size_t Texture::memoryBytes() const {
  std::size_t bytes = sizeof(Texture) + sizeof(Impl) + impl_->levels.capacity() * sizeof(MipLevel);
  for (const MipLevel& level : impl_->levels) bytes += level.data.capacity();
  return bytes;
}

bool Texture::streamed() const {
  return impl_->streamed != nullptr;
}

Rgba Texture::texel(int levelIndex, int x, int y) const {
  const MipLevel& l = level(levelIndex);
  if (impl_->streamed) {
    const int wx = detail::wrapTexelIndex(x, l.width, impl_->desc.wrapU);
    const int wy = detail::wrapTexelIndex(y, l.height, impl_->desc.wrapV);
    if (wx < 0 || wy < 0) return Rgba{0, 0, 0, 0};
    float rgba[4];
    detail::streamedRgba(*impl_, std::clamp(levelIndex, 0, levelCount() - 1), wx, wx + 1, wy,
                         wy + 1, rgba);
    return Rgba{rgba[0], rgba[1], rgba[2], rgba[3]};
  }
  return detail::visitTexelFormat(impl_->layout, [&](const auto& format) {
    return detail::loadWrapped(format, l, impl_->desc, x, y).toRgba();
  });
}

std::vector<float> Texture::levelRgba(int levelIndex) const {
  levelIndex = std::clamp(levelIndex, 0, levelCount() - 1);
  const MipLevel& l = level(levelIndex);
  std::vector<float> rgba(static_cast<std::size_t>(l.width) * l.height * 4);
  detail::levelRowsRgba(*impl_, levelIndex, 0, l.height, rgba.data());
  return rgba;
}

namespace detail {

void levelRowsRgba(const Texture::Impl& texture, int levelIndex, int y0, int y1, float* out) {
  const MipLevel& l = texture.levels[static_cast<std::size_t>(levelIndex)];
  if (texture.streamed) {
    streamedRgba(texture, levelIndex, 0, l.width, y0, y1, out);
    return;
  }
  const std::size_t count = static_cast<std::size_t>(l.width) * static_cast<std::size_t>(y1 - y0);
  visitTexelFormat(texture.layout, [&](const auto& format) {
    using Format = std::decay_t<decltype(format)>;
    const auto* p = Format::at(l, 0, y0);
    for (std::size_t i = 0; i < count; ++i, p += Format::kChannels) {
      const Rgba c = format.load(p).toRgba();
      out[i * 4] = c.r, out[i * 4 + 1] = c.g, out[i * 4 + 2] = c.b, out[i * 4 + 3] = c.a;
    }
  });
}

}  // namespace detail

}  // namespace tessera::tex
