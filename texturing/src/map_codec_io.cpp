// Map codec files and textures (map_codec.h): images read and written as plain [0, 1] maps, the
// encoded files with their "TesseraCodec" text, and the textures a renderer loads from them.
#include <sstream>

#include "map_codec_detail.h"
#include "png_chunks.h"
#include "tessera/texturing/image_io.h"

namespace tessera::tex {

namespace {

constexpr const char* kCodecAttribute = "TesseraCodec";

const char* matrixName(YCbCrMatrix m) {
  return m == YCbCrMatrix::Bt601 ? "bt601" : "bt709";
}
const char* rangeName(YCbCrRange r) {
  return r == YCbCrRange::Full ? "full" : "limited";
}

int bitsOf(PixelFormat f) {
  return f == PixelFormat::Uint8 ? 8 : f == PixelFormat::Uint16 ? 16 : 32;
}

std::unique_ptr<ImageReader> open(const std::string& path) {
  detail::checkPngFileChunks(path);
  std::string error;
  std::unique_ptr<ImageReader> in = ImageReader::openFile(path, error, /*unassociatedAlpha=*/true);
  if (!in) throw TextureError(path + ": cannot open image: " + error);
  return in;
}

// Codes as 8- or 16-bit pixels, written with alpha as data (no premultiplication).
void writeCodes(const std::string& path, int width, int height, int channels, int bits,
                const std::vector<std::uint16_t>& codes, const std::string& description) {
  ImageLayout layout;
  layout.width = width;
  layout.height = height;
  layout.channels = channels;
  layout.format = bits == 8 ? PixelFormat::Uint8 : PixelFormat::Uint16;
  layout.attributes.push_back({"oiio:UnassociatedAlpha", 1});
  if (!description.empty()) layout.attributes.push_back({kCodecAttribute, description});
  std::string error;
  bool ok = false;
  if (bits == 8) {
    const std::vector<std::uint8_t> bytes(codes.begin(), codes.end());
    ok = writeImageFile(path, layout, bytes.data(), error);
  } else {
    ok = writeImageFile(path, layout, codes.data(), error);
  }
  if (!ok) throw TextureError(path + ": cannot write image: " + error);
}

int fileChannelsOf(MapCodec codec) {
  switch (codec) {
    case MapCodec::NormalXy:
      return 2;
    case MapCodec::Orm:
      return 3;
    default:
      return 1;
  }
}

std::shared_ptr<const Texture> textureOfCodes(int width, int height, int channels, int bits,
                                              const std::vector<std::uint16_t>& codes,
                                              const TextureDesc& desc) {
  if (bits == 8) {
    const std::vector<std::uint8_t> bytes(codes.begin(), codes.end());
    return Texture::fromPixels(width, height, channels, TexelType::Uint8, bytes.data(), desc);
  }
  return Texture::fromPixels(width, height, channels, TexelType::Uint16, codes.data(), desc);
}

}  // namespace

std::string codecDescription(const EncodedMap& e) {
  std::ostringstream s;
  s << mapCodecInfo(e.codec).name << " width=" << e.width << " height=" << e.height
    << " bits=" << e.params.bits;
  if (e.codec == MapCodec::YCbCr420) {
    s << " matrix=" << matrixName(e.params.matrix) << " range=" << rangeName(e.params.range)
      << " luma_levels=" << e.params.lumaLevels << " chroma_levels=" << e.params.chromaLevels;
  }
  return s.str();
}

void parseCodecDescription(const std::string& text, EncodedMap& e, const std::string& what) {
  std::istringstream s(text);
  std::string token;
  s >> token;
  const std::optional<MapCodec> codec = parseMapCodec(token);
  if (!codec) throw TextureError(what + ": unknown codec '" + token + "' in its TesseraCodec text");
  e.codec = *codec;
  while (s >> token) {
    const std::size_t eq = token.find('=');
    const std::string key = token.substr(0, eq),
                      value = eq == std::string::npos ? "" : token.substr(eq + 1);
    const auto number = [&] {
      try {
        return std::stoi(value);
      } catch (const std::exception&) {
        throw TextureError(what + ": TesseraCodec '" + key + "' is not a number: " + value);
      }
    };
    if (key == "width")
      e.width = number();
    else if (key == "height")
      e.height = number();
    else if (key == "bits")
      e.params.bits = number();
    else if (key == "luma_levels")
      e.params.lumaLevels = number();
    else if (key == "chroma_levels")
      e.params.chromaLevels = number();
    else if (key == "matrix" && (value == "bt601" || value == "bt709"))
      e.params.matrix = value == "bt601" ? YCbCrMatrix::Bt601 : YCbCrMatrix::Bt709;
    else if (key == "range" && (value == "full" || value == "limited"))
      e.params.range = value == "full" ? YCbCrRange::Full : YCbCrRange::Limited;
    else
      throw TextureError(what + ": TesseraCodec text has a bad entry '" + token + "'");
  }
}

MapImage readMapImage(const std::string& path, int* bits) {
  const std::unique_ptr<ImageReader> in = open(path);
  const ImageInfo info = in->info();
  MapImage m;
  m.width = info.width;
  m.height = info.height;
  m.channels = std::min(info.channels, 4);
  if (m.channels < 1) throw TextureError(path + ": image has no channels");
  checkImageSize(info.width, info.height, m.channels, static_cast<int>(info.pixelBytes),
                 TextureDesc{}, path);
  m.values.resize(static_cast<std::size_t>(m.width) * m.height * m.channels);
  std::string error;
  if (!in->readLevel(0, m.channels, PixelFormat::Float, m.values.data(), error))
    throw TextureError(path + ": cannot read image: " + error);
  for (const float v : m.values)
    if (!std::isfinite(v)) throw TextureError(path + ": image holds a NaN or infinite value");
  if (bits) *bits = info.uniformFormat ? bitsOf(info.format) : 32;
  return m;
}

void writeMapImage(const std::string& path, const MapImage& image, int bits) {
  if (bits != 8 && bits != 16) throw TextureError(path + ": bits must be 8 or 16");
  std::vector<std::uint16_t> codes(image.values.size());
  for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = detail::toCode(image.values[i], bits);
  writeCodes(path, image.width, image.height, image.channels, bits, codes, "");
}

void writeEncodedMap(const std::string& path, const EncodedMap& e) {
  writeCodes(path, e.fileWidth, e.fileHeight, e.fileChannels, e.params.bits, e.codes,
             codecDescription(e));
}

EncodedMap readEncodedMap(const std::string& path, std::optional<MapCodec> fallback,
                          const TextureDesc& desc) {
  const std::unique_ptr<ImageReader> in = open(path);
  const ImageInfo info = in->info();
  if (!info.uniformFormat ||
      (info.format != PixelFormat::Uint8 && info.format != PixelFormat::Uint16))
    throw TextureError(path + ": an encoded map is an 8- or 16-bit image");
  EncodedMap e;
  e.params.bits = bitsOf(info.format);
  e.width = e.fileWidth = info.width;
  e.height = e.fileHeight = info.height;
  const std::string text = in->stringAttribute(kCodecAttribute);
  if (!text.empty()) {
    parseCodecDescription(text, e, path);
    if (fallback && e.codec != *fallback)
      throw TextureError(path + ": encoded as " + mapCodecInfo(e.codec).name + ", not " +
                         mapCodecInfo(*fallback).name);
    if (e.params.bits != bitsOf(info.format))
      throw TextureError(path + ": its TesseraCodec text says " + std::to_string(e.params.bits) +
                         " bits, the image has " + std::to_string(bitsOf(info.format)));
  } else if (!fallback) {
    throw TextureError(path + ": no TesseraCodec text says how it is encoded: name the codec");
  } else if (*fallback == MapCodec::YCbCr420) {
    throw TextureError(path +
                       ": a ycbcr420 file carries its size and parameters in its "
                       "TesseraCodec text, which this file lacks");
  } else {
    e.codec = *fallback;
  }
  e.fileChannels = fileChannelsOf(e.codec);
  if (info.channels < e.fileChannels)
    throw TextureError(path + ": " + mapCodecInfo(e.codec).name + " needs " +
                       std::to_string(e.fileChannels) + " channel(s), the image has " +
                       std::to_string(info.channels));
  checkImageSize(info.width, info.height, e.fileChannels, static_cast<int>(info.pixelBytes), desc,
                 path, e.params.bits == 8 ? TexelType::Uint8 : TexelType::Uint16);
  const std::size_t count = static_cast<std::size_t>(info.width) * info.height * e.fileChannels;
  std::string error;
  bool ok = false;
  if (e.params.bits == 8) {
    std::vector<std::uint8_t> bytes(count);
    ok = in->readLevel(0, e.fileChannels, PixelFormat::Uint8, bytes.data(), error);
    e.codes.assign(bytes.begin(), bytes.end());
  } else {
    e.codes.resize(count);
    ok = in->readLevel(0, e.fileChannels, PixelFormat::Uint16, e.codes.data(), error);
  }
  if (!ok) throw TextureError(path + ": cannot read image: " + error);
  return e;
}

std::shared_ptr<const Texture> loadEncodedTexture(const std::string& path,
                                                  const TextureEncoding& encoding,
                                                  const TextureDesc& desc) {
  const EncodedMap e = readEncodedMap(path, encoding.codec, desc);
  TextureDesc linear = desc;
  linear.colorSpace = ColorSpace::Linear;
  try {
    switch (e.codec) {
      case MapCodec::NormalXy:
        return textureOfCodes(e.width, e.height, 2, e.params.bits, e.codes, linear);
      case MapCodec::YCbCr420: {
        const MapImage rgb = decodeMaps(e)[0];
        std::vector<std::uint16_t> codes(rgb.values.size());
        for (std::size_t i = 0; i < codes.size(); ++i)
          codes[i] = detail::toCode(rgb.values[i], e.params.bits);
        return textureOfCodes(e.width, e.height, 3, e.params.bits, codes, desc);
      }
      case MapCodec::Pack44: {
        if (encoding.map != 0 && encoding.map != 1)
          throw TextureError("pack44: say which nibble (high or low)");
        std::vector<std::uint16_t> codes(e.codes.size());
        for (std::size_t i = 0; i < codes.size(); ++i)
          codes[i] = static_cast<std::uint16_t>(
              17 * (encoding.map == 0 ? e.codes[i] >> 4 : e.codes[i] & 15));  // n / 15 exactly
        return textureOfCodes(e.width, e.height, 1, 8, codes, linear);
      }
      case MapCodec::Orm: {
        if (encoding.map < 0)
          return textureOfCodes(e.width, e.height, 3, e.params.bits, e.codes, linear);
        if (encoding.map > 2) throw TextureError("orm: map must be occlusion, roughness or metal");
        std::vector<std::uint16_t> codes(e.codes.size() / 3);
        for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = e.codes[i * 3 + encoding.map];
        return textureOfCodes(e.width, e.height, 1, e.params.bits, codes, linear);
      }
    }
  } catch (const TextureMemoryError&) {
    throw;
  } catch (const TextureError& error) {
    throw TextureError(path + ": " + error.what());
  }
  throw TextureError(path + ": unknown map codec");
}

}  // namespace tessera::tex
