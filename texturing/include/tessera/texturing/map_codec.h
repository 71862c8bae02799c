// Public API of the Tessera texturing library: map codecs, the compact file forms of texture maps
// (thesis §3.4) and their decoding into the textures a renderer samples. Every codec has one row
// in kMapCodecTable (its name on the command line and in scene files, how many source maps it
// packs and how many maps it decodes to, a help line); parseMapCodec, the --help text and the
// tests iterate it.
//
//   normal-xy  a tangent-space normal map as two channels X, Y (8 or 16 bit); Z is reconstructed
//              as sqrt(max(0, 1 - x^2 - y^2)) (decodeNormalXy, the one definition).
//   ycbcr420   a colour map as Y'CbCr (ITU-R BT.601 or BT.709 matrix, full or limited range) of
//              the file's code values, chroma subsampled 4:2:0 (box mean over each 2x2 block,
//              sited at the block's centre; bilinear reconstruction between sample centres),
//              Y' and chroma quantised to a chosen number of levels; planar in one grey PNG.
//   pack44     two scalar maps quantised to 4 bits in one 8-bit channel: C = (a << 4) | b.
//   orm        occlusion, roughness, metalness in the R, G, B channels (the glTF packing).
//
// Thread-safety: everything is a pure function of its arguments (file functions read or write
// only the named file). Allocation: encoders and decoders allocate their results; the loaders
// check an image's size from its header against TextureDesc::maxBytes before reading pixels.
// Degenerate input: empty images, mismatched sizes, wrong channel counts and out-of-range
// parameters throw TextureError naming the problem (and the file, for file functions); NaN
// values encode as 0.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::tex {

enum class MapCodec { NormalXy, YCbCr420, Pack44, Orm };

// One row of the codec table.
struct MapCodecInfo {
  MapCodec codec;
  const char* name;  // on the command line (--codec) and in scene files ("encoding")
  int sources;       // maps the encoder packs into one file
  int decodedMaps;   // maps the decoder gives back
  const char* help;  // one line for --help texts
};

// Indexed by the enum value (checked in map_codec.cpp).
inline constexpr std::array kMapCodecTable = {
    MapCodecInfo{MapCodec::NormalXy, "normal-xy", 1, 1,
                 "RGB normal map -> X, Y (8/16 bit), Z reconstructed"},
    MapCodecInfo{MapCodec::YCbCr420, "ycbcr420", 1, 1,
                 "RGB colour -> Y'CbCr 4:2:0, quantised (BT.601/709)"},
    MapCodecInfo{MapCodec::Pack44, "pack44", 2, 2, "two scalar maps -> 4 + 4 bits in one byte"},
    MapCodecInfo{MapCodec::Orm, "orm", 3, 3, "occlusion, roughness, metal -> R, G, B"},
};

const MapCodecInfo& mapCodecInfo(MapCodec codec);
std::optional<MapCodec> parseMapCodec(std::string_view name);
std::string mapCodecNames();  // "normal-xy, ycbcr420, pack44, orm"

enum class YCbCrMatrix { Bt601, Bt709 };
enum class YCbCrRange { Full, Limited };

// Parameters of an encoding. Defaults: 8 bits, BT.709, full range, every code of the range.
struct MapCodecParams {
  int bits = 8;  // bits of each stored channel: 8 or 16 (pack44: 8 only)
  YCbCrMatrix matrix = YCbCrMatrix::Bt709;
  YCbCrRange range = YCbCrRange::Full;
  // ycbcr420: quantisation levels of Y' and of Cb/Cr, 2 .. the codes of the range (full: 2^bits,
  // limited: 219 * 2^(bits-8) + 1 for Y', 224 * 2^(bits-8) + 1 for chroma); 0 = all of them.
  // The step is 1 / (levels - 1) of Y' (of the chroma's [-0.5, 0.5]); neutral chroma is exact.
  int lumaLevels = 0;
  int chromaLevels = 0;
};

// A map in memory: width x height texels of `channels` interleaved values, normally in [0, 1]
// (a file's code values divided by 2^bits - 1; colour stays as encoded, e.g. sRGB).
struct MapImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;

  float at(int x, int y, int c) const {
    return values[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

// What an encoder stores: a grey / grey+alpha / RGB image of integer codes (each < 2^bits) and
// the parameters that decode it, written into the file as the text chunk "TesseraCodec".
struct EncodedMap {
  MapCodec codec = MapCodec::NormalXy;
  MapCodecParams params;
  int width = 0, height = 0;  // of the encoded maps (ycbcr420's file is larger: planar)
  int fileWidth = 0, fileHeight = 0, fileChannels = 0;
  std::vector<std::uint16_t> codes;  // fileWidth * fileHeight * fileChannels
};

// Encodes `sources` (mapCodecInfo(codec).sources maps of one size; scalar codecs read each map's
// first channel, normal-xy and ycbcr420 the first three). Throws TextureError on bad input.
EncodedMap encodeMaps(MapCodec codec, const MapCodecParams& params,
                      const std::vector<MapImage>& sources);
// The decoded maps, in the file's precision: normal-xy one RGB map (n + 1) / 2 of the unit
// normal; ycbcr420 one RGB map; pack44 two grey maps (value / 15); orm three grey maps.
std::vector<MapImage> decodeMaps(const EncodedMap& encoded);

// Z of a two-channel normal from its stored channels r, g in [0, 1]: x = 2r - 1, y = 2g - 1,
// z = sqrt(max(0, 1 - x^2 - y^2)), normalised (points outside the unit disc come back to it);
// (0, 0, 1) when degenerate. Green up (OpenGL); a renderer flips y for DirectX maps.
struct TangentNormal {
  float x = 0, y = 0, z = 1;
};
TangentNormal decodeNormalXy(float r, float g);

// The parameter text of the "TesseraCodec" chunk ("ycbcr420 width=5 height=3 matrix=bt709 ...")
// and its inverse (throws TextureError, prefixed with `what`, on malformed text).
std::string codecDescription(const EncodedMap& encoded);
void parseCodecDescription(const std::string& text, EncodedMap& encoded, const std::string& what);

// Any image file as a MapImage (alpha read as data, never premultiplied); `bits` receives the
// file's bits per channel (8, 16; 32 for half/float and other types). Throws TextureError.
MapImage readMapImage(const std::string& path, int* bits = nullptr);
// Writes a MapImage as 8- or 16-bit codes round(v * (2^bits - 1)), alpha as data.
void writeMapImage(const std::string& path, const MapImage& image, int bits);
// Writes / reads an encoded map's file (PNG: 8/16-bit grey, grey+alpha or RGB with its
// "TesseraCodec" text). Reading checks the file's size against `desc` (limits, maxBytes)
// before its pixels are read; a file without the chunk is read as `fallback` with default
// parameters (ycbcr420 needs the chunk); a chunk naming another codec than `fallback` (when
// given) is an error.
void writeEncodedMap(const std::string& path, const EncodedMap& encoded);
EncodedMap readEncodedMap(const std::string& path, std::optional<MapCodec> fallback,
                          const TextureDesc& desc = {});

// How a scene's texture is encoded, and which of its decoded maps it is.
struct TextureEncoding {
  MapCodec codec = MapCodec::NormalXy;
  // pack44: 0 = the high nibble (a), 1 = the low nibble (b), required; orm: 0, 1, 2 = occlusion,
  // roughness, metal, or -1 for the RGB texture as stored; unused otherwise.
  int map = -1;
};

// The texture a renderer samples from an encoded file, in the file's precision: normal-xy as a
// two-channel texture (lookups return (x, x, x, y): X grey, Y alpha, linear), which the renderer
// decodes with decodeNormalXy after filtering; ycbcr420 decoded to RGB (colour space from
// `desc`); pack44 one channel of 8-bit codes 17 n (exactly n / 15); orm the RGB texture or one of
// its channels (linear). Throws TextureError naming the file.
std::shared_ptr<const Texture> loadEncodedTexture(const std::string& path,
                                                  const TextureEncoding& encoding,
                                                  const TextureDesc& desc);

}  // namespace tessera::tex
