// Internal to the texturing library: a streamed texture's link to its file in the OpenImageIO
// module (texture_cache.h), and the lookups sample(), texel() and levelRgba() make through it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "image_io_abi.h"
#include "rgba_accumulator.h"
#include "tessera/texturing/texture_cache.h"
#include "texture_impl.h"

namespace tessera::tex {

struct TextureCache::Handle {
  const TesseraImageIoTable* table = nullptr;
  TesseraTextureCache* cache = nullptr;
  mutable std::atomic<std::uint64_t> failedLookups{0};  // Stats::failedLookups
};

namespace detail {

// The module's texture, closed with the last Texture that holds it; keeps its cache alive.
struct StreamedSource {
  std::shared_ptr<TextureCache> cache;
  TesseraStreamedTexture* texture = nullptr;
  StreamedSource() = default;
  StreamedSource(const StreamedSource&) = delete;
  StreamedSource& operator=(const StreamedSource&) = delete;
  ~StreamedSource();
};

// The module's filtered lookup of a streamed texture at a finite footprint centre, as linear
// RGBA (the mean colour should the tile be unreadable); `pointFootprint`: with zero derivatives
// (sample() passes it for NaN ones).
Rgba4 sampleStreamed(const Texture::Impl& texture, const Footprint& footprint, bool pointFootprint);

// Texels [x0, x1) x [y0, y1) of `level` (inside it) as linear RGBA, 4 floats a texel, into out.
void streamedRgba(const Texture::Impl& texture, int level, int x0, int x1, int y0, int y1,
                  float* out);

}  // namespace detail
}  // namespace tessera::tex
