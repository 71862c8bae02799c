// Streamed textures (texture_cache.h): the cache, opening a tiled MIP-mapped file as a Texture,
// and its lookups through the OpenImageIO module.
#include "tessera/texturing/texture_cache.h"

#include <algorithm>
#include <vector>

#include "image_io_module.h"
#include "pixel_formats.h"
#include "rgba_accumulator.h"
#include "streamed_texture.h"
#include "tessera/texturing/color_space.h"

namespace tessera::tex {
namespace {

constexpr std::size_t kMinCacheBytes = std::size_t{1} << 20;

int moduleWrap(WrapMode mode) {
  switch (mode) {
    case WrapMode::Clamp:
      return TESSERA_WRAP_CLAMP;
    case WrapMode::Mirror:
      return TESSERA_WRAP_MIRROR;
    case WrapMode::Black:
      return TESSERA_WRAP_BLACK;
    case WrapMode::Repeat:
      break;
  }
  return TESSERA_WRAP_REPEAT;
}

// The file's first `channels` values as linear RGBA, by the Texture conventions (1: grey,
// 2: grey + alpha, 3: RGB, 4: RGBA); sRGB colour decoded, alpha always linear.
detail::Rgba4 toLinearRgba(const float* v, int channels, bool srgb) {
  float c[4] = {v[0], v[0], v[0], 1.0f};
  if (channels >= 3) c[1] = v[1], c[2] = v[2];
  if (channels == 2) c[3] = v[1];
  if (channels == 4) c[3] = v[3];
  if (srgb) {
    for (int i = 0; i < 3; ++i) c[i] = srgbToLinear(c[i]);
  }
  return detail::Rgba4::load(c);
}

const TesseraImageIoTable& table() {
  return detail::imageIoTable();
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw TextureError(path + ": cannot stream the texture: " + why);
}

}  // namespace

TextureCache::TextureCache(std::unique_ptr<Handle> handle, std::size_t maxBytes)
    : handle_(std::move(handle)), maxBytes_(maxBytes) {}

TextureCache::~TextureCache() {
  handle_->table->closeTextureCache(handle_->cache);
}

std::shared_ptr<TextureCache> TextureCache::create(std::size_t maxBytes) {
  auto handle = std::make_unique<Handle>();
  handle->table = &table();
  maxBytes = std::max(maxBytes, kMinCacheBytes);
  handle->cache = handle->table->openTextureCache(maxBytes);
  if (handle->cache == nullptr) {
    throw TextureError("cannot create a texture cache: " + detail::imageIoError(*handle->table));
  }
  return std::shared_ptr<TextureCache>(new TextureCache(std::move(handle), maxBytes));
}

TextureCache::Stats TextureCache::stats() const {
  TesseraCacheStats s{};
  handle_->table->textureCacheStats(handle_->cache, &s);
  const auto count = [](std::int64_t v) {
    return static_cast<std::uint64_t>(std::max<std::int64_t>(v, 0));
  };
  return Stats{count(s.memoryBytes),
               count(s.bytesRead),
               count(s.tilesCreated),
               count(s.tilesPeak),
               s.files,
               handle_->failedLookups.load(std::memory_order_relaxed)};
}

bool isStreamable(const std::string& path) {
  const TesseraImageIoTable& t = table();
  TesseraImageReader* reader = t.openFile(path.c_str(), 0);
  if (reader == nullptr) return false;
  TesseraImageSpec level0{};
  t.spec(reader, &level0);
  const bool tiled = t.intAttribute(reader, "tile_width", 0) > 0;
  const bool single = level0.width == 1 && level0.height == 1;
  const bool mipmapped = single || t.seekLevel(reader, 1) != 0;
  t.closeReader(reader);
  return tiled && mipmapped;
}

namespace detail {

StreamedSource::~StreamedSource() {
  if (texture != nullptr) cache->handle().table->closeStreamedTexture(texture);
}

Rgba4 sampleStreamed(const Texture::Impl& texture, const Footprint& fp, bool pointFootprint) {
  float footprint[6] = {fp.u, fp.v, fp.dudx, fp.dvdx, fp.dudy, fp.dvdy};
  if (pointFootprint) footprint[2] = footprint[3] = footprint[4] = footprint[5] = 0.0f;
  float v[4];
  const StreamedSource& source = *texture.streamed;
  const TextureCache::Handle& cache = source.cache->handle();
  if (!cache.table->streamedLookup(source.texture, footprint, v)) {
    // A tile could not be read after the file was opened (it changed, was cut short or went).
    cache.failedLookups.fetch_add(1, std::memory_order_relaxed);
    return Rgba4::load(texture.mean);
  }
  return toLinearRgba(v, texture.layout.channels, texture.desc.colorSpace == ColorSpace::Srgb);
}

void streamedRgba(const Texture::Impl& texture, int level, int x0, int x1, int y0, int y1,
                  float* out) {
  const int channels = texture.layout.channels;
  const std::size_t count = static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0);
  std::vector<float> values(count * static_cast<std::size_t>(channels));
  const StreamedSource& source = *texture.streamed;
  if (!source.cache->handle().table->streamedTexels(source.texture, level, x0, x1, y0, y1,
                                                    values.data())) {
    throw TextureError("cannot read a streamed texture's texels: " +
                       imageIoError(*source.cache->handle().table));
  }
  const bool srgb = texture.desc.colorSpace == ColorSpace::Srgb;
  for (std::size_t i = 0; i < count; ++i) {
    const Rgba c = toLinearRgba(&values[i * channels], channels, srgb).toRgba();
    out[4 * i] = c.r, out[4 * i + 1] = c.g, out[4 * i + 2] = c.b, out[4 * i + 3] = c.a;
  }
}

}  // namespace detail

std::shared_ptr<const Texture> openStreamedTexture(const std::string& path, const TextureDesc& desc,
                                                   std::shared_ptr<TextureCache> cache) {
  if (!isStreamable(path)) return nullptr;
  const TesseraImageIoTable& t = *cache->handle().table;
  auto source = std::make_shared<detail::StreamedSource>();
  source->cache = cache;
  TesseraStreamedInfo info{};
  source->texture = t.openStreamedTexture(cache->handle().cache, path.c_str(),
                                          moduleWrap(desc.wrapU), moduleWrap(desc.wrapV), &info);
  if (source->texture == nullptr) fail(path, detail::imageIoError(t));
  if (info.channels < 1) fail(path, "the image has no channels");
  checkImageSize(info.width, info.height, std::min(info.channels, 4), 0, TextureDesc{}, path);
  auto impl = std::make_unique<Texture::Impl>();
  impl->width = info.width;
  impl->height = info.height;
  impl->layout.type = detail::texelTypeOf(detail::pixelFormatOfModule(info.format));
  impl->layout.channels = std::min(info.channels, 4);
  impl->desc = desc;
  impl->desc.maxBytes = 0;
  impl->levels.resize(static_cast<std::size_t>(std::max(info.levels, 1)));
  for (int i = 0; i < static_cast<int>(impl->levels.size()); ++i) {
    MipLevel& level = impl->levels[static_cast<std::size_t>(i)];
    if (!t.streamedLevelSize(source->texture, i, &level.width, &level.height))
      fail(path, detail::imageIoError(t));
  }
  impl->streamed = source;
  // The mean colour: the average of the smallest level (1 x 1 for a full pyramid).
  const MipLevel& last = impl->levels.back();
  std::vector<float> rgba(static_cast<std::size_t>(last.width) * last.height * 4);
  detail::streamedRgba(*impl, static_cast<int>(impl->levels.size()) - 1, 0, last.width, 0,
                       last.height, rgba.data());
  double sum[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < rgba.size(); ++i) sum[i % 4] += rgba[i];
  for (int c = 0; c < 4; ++c) impl->mean[c] = static_cast<float>(sum[c] / (rgba.size() / 4));
  return std::make_shared<const Texture>(std::move(impl));
}

namespace {

// Rows of a texture's level in its own channels, for the module's writer.
struct RowSource {
  const Texture* texture = nullptr;
  std::vector<float> rgba;

  static int rows(void* context, int level, int y0, int y1, float* out) {
    auto& self = *static_cast<RowSource*>(context);
    const Texture& t = *self.texture;
    const int channels = t.channels();
    self.rgba.resize(static_cast<std::size_t>(t.level(level).width) * (y1 - y0) * 4);
    try {
      detail::levelRowsRgba(t.impl(), level, y0, y1, self.rgba.data());
    } catch (const TextureError&) {
      return 0;
    }
    // Back to the texture's channels: grey (r), grey + alpha, RGB, RGBA.
    for (std::size_t i = 0, o = 0; i < self.rgba.size(); i += 4) {
      out[o++] = self.rgba[i];
      if (channels >= 3) out[o++] = self.rgba[i + 1], out[o++] = self.rgba[i + 2];
      if (channels == 2 || channels == 4) out[o++] = self.rgba[i + 3];
    }
    return 1;
  }
};

}  // namespace

void writeStreamableTexture(const Texture& texture, const std::string& path, TexelType type) {
  const int channels = texture.channels(), levels = texture.levelCount();
  std::vector<std::int32_t> widths, heights;
  for (int l = 0; l < levels; ++l) {
    widths.push_back(texture.level(l).width);
    heights.push_back(texture.level(l).height);
  }
  RowSource source{&texture, {}};
  TesseraImageDesc desc{};
  desc.width = texture.width();
  desc.height = texture.height();
  desc.channels = channels;
  desc.format = detail::modulePixelFormat(detail::pixelFormatOf(type));
  const TesseraImageIoTable& t = table();
  if (!t.writeTiledLevels(path.c_str(), &desc, levels, widths.data(), heights.data(),
                          &RowSource::rows, &source))
    throw TextureError(path + ": cannot write the streamable texture: " + detail::imageIoError(t));
}

}  // namespace tessera::tex
