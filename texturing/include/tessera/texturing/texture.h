// Public API of the Tessera texturing library (namespace tessera::tex).
// An image texture with its MIP pyramid, loaded once and then sampled, thread-safely and
// without allocation, through sample() with a footprint and filter options.
// Texture coordinates: u to the right, v downwards (v = 0 is the first row of the image file),
// the OpenImageIO (s, t) convention. A renderer flips v for OBJ-style bottom-left UVs.
//
// Allocation: only loading allocates: the pyramid in the source's precision (its channel count
// and texel type: 1 byte a channel for 8-bit files, 2 for 16-bit and half, 4 for float; a third
// more for the smaller levels), plus, while loading, the decoder's buffers and the float copies
// of two levels the pyramid is computed from (textureLoadBytes()). Before any pixel is read,
// the image's size from its header is checked: each side at most kMaxTextureSide texels, at most
// kMaxTexturePixels texels in all, and, when TextureDesc::maxBytes is set, the memory the load
// needs (textureLoadBytes()) within that budget; otherwise TextureError (TextureMemoryError for
// the budget), naming the file and the size. sample() and footprintLod() never allocate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/texturing/filter_modes.h"
#include "tessera/texturing/texel_memory.h"

namespace tessera::tex {

// Raised for unreadable files, unsupported data or NaN/Inf texels.
struct TextureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Raised, before any pixel is read, when loading an image would need more memory than
// TextureDesc::maxBytes allows.
struct TextureMemoryError : TextureError {
  using TextureError::TextureError;
};

// The largest image a texture loads: each side at most 65536 texels, and at most 2^28 texels
// (a 16384 x 16384 image; 4 GiB of level 0 as RGBA float) in all.
inline constexpr int kMaxTextureSide = 65536;
inline constexpr long long kMaxTexturePixels = 1LL << 28;

enum class ColorSpace { Srgb, Linear };
enum class WrapMode { Repeat, Clamp, Mirror, Black };

// How a texture stores its texels, in the precision of its source: 8- and 16-bit unsigned
// integers (normalised: value / 255 or / 65535), IEEE half and float. 8- and 16-bit sRGB data
// stays encoded and is decoded at lookup (by a table); half and float sRGB data is decoded to
// linear once, when the texture is built.
enum class TexelType { Uint8, Uint16, Half, Float };
// "uint8", "uint16", "half", "float"; "unknown" outside the enum.
const char* texelTypeName(TexelType type);
// Bytes of one channel value: 1, 2, 2, 4 (0 outside the enum).
int texelTypeBytes(TexelType type);

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

// Random numbers for a stochastic filter (FilterMode::EwaStochastic): two independent uniforms
// in [0, 1) that the caller draws for this lookup — a renderer from the pixel sample's own
// random sequence, so that an image depends only on scene, spp and seed. The filter uses u0 to
// choose the MIP level and hashes the bits of both into the further numbers its texel choice
// needs, so the result is a pure function of the footprint and these two numbers. Any bit
// pattern is safe (NaN, values outside [0, 1): a valid, though no longer uniform, choice).
// `present` false: a stochastic filter returns its expectation. Other filters ignore this.
struct LookupRandom {
  float u0 = 0, u1 = 0;
  bool present = false;
};

// A pixel's footprint in texture coordinates (not texels): the lookup point and the
// derivatives of (u, v) with respect to screen x and y, as derived from ray differentials;
// and the lookup's random numbers, read only by stochastic filters.
struct Footprint {
  float u = 0, v = 0;
  float dudx = 0, dvdx = 0;
  float dudy = 0, dvdy = 0;
  LookupRandom random;
};

// How sample() filters; the modes and their names are in filter_modes.h.
struct FilterOptions {
  FilterMode mode = FilterMode::EwaWeightMap;
  float maxAnisotropy = 16.0f;  // excess eccentricity widens the minor axis
  float gaussianAlpha = 2.0f;   // weight exp(-alpha r^2), r^2 = Q/F
  // Weight-map cells across the ellipse (2D: N x N, quarter: N/2 x N/2, 1D: N). 256 keeps all
  // three maps within RMSE 7.08e-4 of exact EWA even on a full-contrast 1-texel checker.
  int weightMapResolution = 256;
};

struct TextureDesc {
  ColorSpace colorSpace = ColorSpace::Linear;
  WrapMode wrapU = WrapMode::Repeat;
  WrapMode wrapV = WrapMode::Repeat;
  // Memory budget of loading this texture in bytes (textureLoadBytes() of the image must not
  // exceed it, else TextureMemoryError before any pixel is read); 0 = no budget.
  std::size_t maxBytes = 0;
};

// The memory, in bytes, that loading a width x height image of `channels` channels (1..4)
// stored as `type` needs at most: the larger of reading (the stored level 0 and the decoder's
// copy of the file's pixels, `fileBytesPerPixel`: all its channels at their stored size; 0 for
// pixels already in memory) and building the pyramid (every level in `type`, plus the float
// copies of the two levels being downsampled and the double-precision rows of the pass).
// Saturates at the largest std::uint64_t instead of wrapping.
std::uint64_t textureLoadBytes(long long width, long long height, int channels,
                               int fileBytesPerPixel, TexelType type = TexelType::Float);

// The check the loaders make from an image's header, for callers that make pixels themselves
// (before allocating them): throws TextureError "<what>: the image (W x H) ..." outside
// kMaxTextureSide / kMaxTexturePixels, and TextureMemoryError when textureLoadBytes() exceeds
// desc.maxBytes.
void checkImageSize(long long width, long long height, int channels, int fileBytesPerPixel,
                    const TextureDesc& desc, const std::string& what,
                    TexelType type = TexelType::Float);

// One level of the pyramid as stored: width x height texels, row-major, each the texture's
// channels() values of its texelType(), interleaved (8/16-bit sRGB data still encoded). Read
// texels through Texture::texel() or Texture::levelRgba(), which decode them.
struct MipLevel {
  int width = 0, height = 0;
  // width * height * channels * texelTypeBytes(type) bytes, then a few zero bytes of padding
  // (texel_memory.h: large levels on huge pages; resize() leaves the bytes unwritten).
  std::vector<std::byte, TexelAllocator<std::byte>> data;
};

// An immutable texture: level 0 and its MIP pyramid (levels down to 1x1), each level stored with
// the source's channel count and texel type. Every lookup returns linear RGBA: 1 channel is
// grey (v, v, v, 1), 2 channels grey + alpha (v, v, v, a), 3 channels (r, g, b, 1); alpha is
// always linear. MIP levels are computed from linear float values and then rounded to the
// texel type (8/16-bit sRGB: the code whose decoded value is nearest).
class Texture {
 public:
  // Builds a texture from interleaved float pixels (channels 1..4; 1 = grey, 2 = grey+alpha),
  // already in `desc.colorSpace` (sRGB data is decoded to linear here), stored as float.
  // Throws TextureError (TextureMemoryError: the pyramid would exceed desc.maxBytes).
  static std::shared_ptr<const Texture> fromPixels(int width, int height, int channels,
                                                   const float* pixels, const TextureDesc& desc);
  // The same from pixels of any texel type (uint8 / uint16 as std::uint8_t / std::uint16_t
  // normalised integers, half as its 16 bits, float), stored as that type: 8/16-bit sRGB data
  // is kept encoded. The pixels are only read during the call.
  static std::shared_ptr<const Texture> fromPixels(int width, int height, int channels,
                                                   TexelType type, const void* pixels,
                                                   const TextureDesc& desc);
  int width() const;
  int height() const;
  int channels() const;  // channels of the source image, as stored (1..4)
  TexelType texelType() const;
  int levelCount() const;
  const MipLevel& level(int index) const;  // index clamped to [0, levelCount())
  const TextureDesc& desc() const;
  // Bytes of every level's texels as stored: the sum over levels of width * height *
  // channels() * texelTypeBytes(texelType()).
  std::size_t texelBytes() const;
  // Memory the texture holds: texelBytes() and its bookkeeping (under 1 KiB); for a streamed
  // texture only the bookkeeping (its tiles are the cache's).
  std::size_t memoryBytes() const;
  // Whether the texels are read from the file through a tile cache (texture_cache.h) rather
  // than held: then level(i).data is empty, and texelBytes() is the size the levels take in
  // the file's precision.
  bool streamed() const;
  // One texel of a level, linear RGBA, with the texture's wrap modes applied to (x, y).
  Rgba texel(int level, int x, int y) const;
  // A whole level (index clamped) as linear RGBA floats, width * height * 4; allocates.
  std::vector<float> levelRgba(int level) const;

  // Implementation detail; use fromPixels() or loadTexture().
  struct Impl;
  explicit Texture(std::unique_ptr<Impl> impl);
  ~Texture();
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Loads any image OpenImageIO reads (8/16-bit, half, float; 1-4 channels; tiled .tx with stored
// MIP levels, each at most half the size of the one before, rounded up). The texels keep the
// file's type (uint8, uint16, half, float; any other type, e.g. int16 or double, and files whose
// channels differ in type are stored as float) and channel count. Throws TextureError
// naming the file on failure; the size limits and desc.maxBytes are checked from the file's
// header before any pixel is read.
std::shared_ptr<const Texture> loadTexture(const std::string& path, const TextureDesc& desc);

// Decodes an encoded image held in memory (PNG, JPEG, EXR, ... — whatever OpenImageIO reads
// from memory), e.g. one embedded in a glTF file. The format is recognised from the bytes'
// signature; `nameForMessages` (e.g. "model.glb#image3") names it in errors. The bytes are only
// read during the call. The same bytes give the same texels as loadTexture() of their file.
std::shared_ptr<const Texture> loadTextureFromMemory(const void* bytes, std::size_t size,
                                                     std::string_view nameForMessages,
                                                     const TextureDesc& desc);

// Filters the texture over the footprint. Thread-safe, allocation-free; never returns NaN.
// The Gaussian weight maps of the ewa-weightmap* modes come from a process-wide cache that is
// filled on first use (call prepareFilter() up front to keep allocation off the hot path).
// Degenerate footprints (see docs/texturing.md): non-finite (u, v) -> the texture's mean colour
// (its 1x1 MIP level); NaN derivatives -> bilinear at level 0; infinite derivatives or a
// footprint wider than the whole texture -> the mean colour; zero derivatives -> magnification.
// A stochastic mode with footprint.random present returns one texel (see LookupRandom) whose
// expectation over the random numbers is the mode's deterministic filter; the degenerate rules
// are the same (they return what the deterministic filter returns).
Rgba sample(const Texture& texture, const Footprint& footprint, const FilterOptions& options);

// Level of detail of a footprint on this texture, as the footprint filters see it: the
// continuous MIP level chosen from the ellipse's minor axis (0 = full resolution, clamped to
// the pyramid) and the ellipse's anisotropy major / minor after the max-anisotropy clamp
// (1 = isotropic). Non-finite or zero footprints report level 0 and anisotropy 1.
struct FootprintLod {
  float mipLevel = 0.0f;
  float anisotropy = 1.0f;
};
FootprintLod footprintLod(const Texture& texture, const Footprint& footprint,
                          const FilterOptions& options);

// Builds (once, thread-safely) whatever sample() needs for these options, e.g. the weight map.
void prepareFilter(const FilterOptions& options);

}  // namespace tessera::tex
