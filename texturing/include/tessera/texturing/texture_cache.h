// Streamed textures: textures larger than memory, read tile by tile from tiled, MIP-mapped files
// (`maketx` .tx files, tiled TIFF / EXR with stored levels) into a tile cache of bounded size,
// evicting the least recently used tiles (OpenImageIO's TextureSystem and ImageCache, inside the
// OpenImageIO module).
//
// A streamed texture is a Texture like any other for the caller: sample() filters it, texel() and
// levelRgba() read it, width() ... levelCount() describe its file. What differs:
//   - Filtering is OpenImageIO's (its anisotropic filter with smart-bicubic interpolation within
//     a level), whatever FilterOptions::mode says; stochastic random numbers are ignored. The
//     degenerate-footprint rules of sample() hold (non-finite centre or infinite derivatives:
//     the mean colour; NaN derivatives: a point footprint).
//   - 8- and 16-bit sRGB data is filtered as stored and the filtered value is decoded (the
//     in-memory path decodes each texel before filtering): equal where the footprint covers
//     texels of one value, and within the transfer curve's bend across the covered values
//     elsewhere (docs/texturing.md).
//   - level(i).data is empty (levels hold only their sizes); memoryBytes() counts bookkeeping,
//     not the cache, whose tiles TextureCache::stats() reports.
// Results never depend on the cache's size or on which tiles it holds: a tile evicted and read
// again holds the same texels.
//
// Thread-safety: lookups, texel reads and stats() run on any number of threads at once.
// Allocation: the cache allocates tiles as lookups need them (at most its byte budget, plus
// OpenImageIO's bookkeeping); lookups allocate nothing else. Degenerate input: a file that is
// not tiled or has one level although larger than 1 x 1 is not streamed (openStreamedTexture
// returns null: load it with loadTexture()).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "tessera/texturing/texture.h"

namespace tessera::tex {

class TextureCache : public std::enable_shared_from_this<TextureCache> {
 public:
  // A cache holding at most maxBytes of tiles (at least 1 MiB is used). Loads the OpenImageIO
  // module: throws ImageIoModuleError (image_io.h) without it.
  static std::shared_ptr<TextureCache> create(std::size_t maxBytes);
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  std::size_t maxBytes() const { return maxBytes_; }

  struct Stats {
    std::uint64_t memoryBytes = 0;  // tile memory held now
    std::uint64_t bytesRead = 0;    // texel bytes read from files (decompressed)
    std::uint64_t tilesRead = 0;    // tiles read (one evicted and read again counts twice)
    std::uint64_t tilesPeak = 0;    // most tiles held at once
    int files = 0;                  // files opened
    // Lookups whose tiles could not be read (the file changed, was cut short or went after it
    // was opened): each returned the texture's mean colour.
    std::uint64_t failedLookups = 0;
  };
  Stats stats() const;

  // Implementation detail: the module's cache.
  struct Handle;
  const Handle& handle() const { return *handle_; }

 private:
  TextureCache(std::unique_ptr<Handle> handle, std::size_t maxBytes);
  std::unique_ptr<Handle> handle_;
  std::size_t maxBytes_;
};

// Whether `path` can be streamed: a file OpenImageIO reads whose subimage 0 is stored in tiles
// and has its MIP levels (or is 1 x 1). Reads only the header; false for unreadable files.
bool isStreamable(const std::string& path);

// The texture of a tiled, MIP-mapped file, its tiles read on demand through `cache` (which the
// texture keeps alive). Null when the file is not tiled and MIP-mapped. Throws TextureError
// naming the file when it cannot be read, has more than 4 or 0 channels, or is larger than
// kMaxTextureSide / kMaxTexturePixels. desc.maxBytes does not apply (the cache bounds memory).
std::shared_ptr<const Texture> openStreamedTexture(const std::string& path, const TextureDesc& desc,
                                                   std::shared_ptr<TextureCache> cache);

// Writes the texture's levels, linear (8/16-bit sRGB data decoded), as a tiled (64 x 64),
// MIP-mapped file that openStreamedTexture() streams: a path OpenImageIO writes tiled MIP
// levels to (.tx, .tif, .exr), its channels() channels stored as `type` (TIFF has no half: it
// stores half as float). Half or uint16 keep 8-bit sRGB data's precision in the darks once
// linear (uint8 would not), and a streamed texture of linear data is filtered exactly as its
// file holds it (no decode after the filter). Throws TextureError
// naming the path. Allocates a band of 64 rows at a time, as floats (plus the writer's tiles).
void writeStreamableTexture(const Texture& texture, const std::string& path,
                            TexelType type = TexelType::Half);

}  // namespace tessera::tex
