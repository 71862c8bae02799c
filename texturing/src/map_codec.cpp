// The map codecs' table and the channel codecs normal-xy, pack44 and orm (map_codec.h); the
// Y'CbCr codec is in map_codec_ycbcr.cpp, files and textures in map_codec_io.cpp.
#include "tessera/texturing/map_codec.h"

#include <cmath>

#include "map_codec_detail.h"

namespace tessera::tex {

namespace {

constexpr bool tableIndexedByEnum() {
  for (std::size_t i = 0; i < kMapCodecTable.size(); ++i)
    if (static_cast<std::size_t>(kMapCodecTable[i].codec) != i) return false;
  return true;
}
static_assert(tableIndexedByEnum(), "kMapCodecTable rows must follow the MapCodec order");

std::string what(MapCodec codec) {
  return std::string(mapCodecInfo(codec).name) + ": ";
}

void checkSources(MapCodec codec, const MapCodecParams& params,
                  const std::vector<MapImage>& sources) {
  const MapCodecInfo& info = mapCodecInfo(codec);
  if (static_cast<int>(sources.size()) != info.sources)
    throw TextureError(what(codec) + "takes " + std::to_string(info.sources) + " source map" +
                       (info.sources > 1 ? "s" : "") + ", got " + std::to_string(sources.size()));
  const int minChannels = codec == MapCodec::NormalXy || codec == MapCodec::YCbCr420 ? 3 : 1;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const MapImage& s = sources[i];
    const std::string which = "source " + std::to_string(i + 1);
    if (s.width < 1 || s.height < 1) throw TextureError(what(codec) + which + " is empty");
    if (s.values.size() != static_cast<std::size_t>(s.width) * s.height * s.channels)
      throw TextureError(what(codec) + which + " has the wrong number of values");
    if (s.channels < minChannels)
      throw TextureError(what(codec) + which + " has " + std::to_string(s.channels) +
                         " channel(s), needs at least " + std::to_string(minChannels));
    if (s.width != sources[0].width || s.height != sources[0].height)
      throw TextureError(what(codec) + which + " is " + std::to_string(s.width) + " x " +
                         std::to_string(s.height) + ", source 1 " +
                         std::to_string(sources[0].width) + " x " +
                         std::to_string(sources[0].height) + ": the maps must be one size");
  }
  if (params.bits != 8 && params.bits != 16)
    throw TextureError(what(codec) + "bits must be 8 or 16, not " + std::to_string(params.bits));
  if (codec == MapCodec::Pack44 && params.bits != 8)
    throw TextureError(what(codec) + "stores 8 bits (two 4-bit values), not " +
                       std::to_string(params.bits));
  if (codec == MapCodec::YCbCr420) detail::checkYCbCrParams(params);
}

EncodedMap header(MapCodec codec, const MapCodecParams& params, const MapImage& first,
                  int channels) {
  EncodedMap e;
  e.codec = codec;
  e.params = params;
  e.width = e.fileWidth = first.width;
  e.height = e.fileHeight = first.height;
  e.fileChannels = channels;
  e.codes.resize(static_cast<std::size_t>(first.width) * first.height * channels);
  return e;
}

// The unit tangent-space normal of an RGB texel (n = 2 rgb - 1, below-horizon z clamped to 0),
// as X, Y codes.
void encodeNormalXy(const MapImage& s, EncodedMap& e) {
  const std::size_t n = static_cast<std::size_t>(s.width) * s.height;
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &s.values[i * s.channels];
    float x = 2.0f * p[0] - 1.0f, y = 2.0f * p[1] - 1.0f, z = 2.0f * p[2] - 1.0f;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) x = y = 0.0f, z = 1.0f;
    z = std::max(z, 0.0f);
    const float len = std::sqrt(x * x + y * y + z * z);
    if (len > 1e-20f) {
      x /= len;
      y /= len;
    } else {
      x = y = 0.0f;
    }
    e.codes[i * 2] = detail::toCode(0.5f * (x + 1.0f), e.params.bits);
    e.codes[i * 2 + 1] = detail::toCode(0.5f * (y + 1.0f), e.params.bits);
  }
}

MapImage image(int width, int height, int channels) {
  MapImage m;
  m.width = width;
  m.height = height;
  m.channels = channels;
  m.values.resize(static_cast<std::size_t>(width) * height * channels);
  return m;
}

MapImage decodeNormalXyMap(const EncodedMap& e) {
  MapImage out = image(e.width, e.height, 3);
  const float scale = detail::codeScale(e.params.bits);
  const std::size_t n = static_cast<std::size_t>(e.width) * e.height;
  for (std::size_t i = 0; i < n; ++i) {
    const TangentNormal t = decodeNormalXy(e.codes[i * 2] * scale, e.codes[i * 2 + 1] * scale);
    out.values[i * 3] = 0.5f * (t.x + 1.0f);
    out.values[i * 3 + 1] = 0.5f * (t.y + 1.0f);
    out.values[i * 3 + 2] = 0.5f * (t.z + 1.0f);
  }
  return out;
}

// Channel c of every map `c` (its first channel), each quantised to `levels`: pack44 two 4-bit
// nibbles of one byte, orm one code per channel.
void encodeScalars(const std::vector<MapImage>& sources, EncodedMap& e) {
  const std::size_t n = static_cast<std::size_t>(e.width) * e.height;
  for (std::size_t i = 0; i < n; ++i) {
    if (e.codec == MapCodec::Pack44) {
      const float a = sources[0].values[i * sources[0].channels];
      const float b = sources[1].values[i * sources[1].channels];
      const auto q = [](float v) { return static_cast<unsigned>(detail::toCode(v, 4)); };
      e.codes[i] = static_cast<std::uint16_t>((q(a) << 4) | q(b));  // thesis: C = (I << 4) | a
    } else {
      for (int c = 0; c < 3; ++c)
        e.codes[i * 3 + c] =
            detail::toCode(sources[c].values[i * sources[c].channels], e.params.bits);
    }
  }
}

std::vector<MapImage> decodeScalars(const EncodedMap& e) {
  const int maps = mapCodecInfo(e.codec).decodedMaps;
  std::vector<MapImage> out(maps, image(e.width, e.height, 1));
  const std::size_t n = static_cast<std::size_t>(e.width) * e.height;
  const float scale = detail::codeScale(e.params.bits);
  for (std::size_t i = 0; i < n; ++i) {
    if (e.codec == MapCodec::Pack44) {
      // I = C >> 4, a = C & 15, as the 8-bit codes 17 n (n / 15) a texture holds.
      out[0].values[i] = static_cast<float>(17 * (e.codes[i] >> 4)) * detail::codeScale(8);
      out[1].values[i] = static_cast<float>(17 * (e.codes[i] & 15)) * detail::codeScale(8);
    } else {
      for (int c = 0; c < 3; ++c) out[c].values[i] = e.codes[i * 3 + c] * scale;
    }
  }
  return out;
}

}  // namespace

const MapCodecInfo& mapCodecInfo(MapCodec codec) {
  const auto i = static_cast<std::size_t>(codec);
  return kMapCodecTable[i < kMapCodecTable.size() ? i : 0];
}

std::optional<MapCodec> parseMapCodec(std::string_view name) {
  for (const MapCodecInfo& info : kMapCodecTable)
    if (name == info.name) return info.codec;
  return std::nullopt;
}

std::string mapCodecNames() {
  std::string names;
  for (const MapCodecInfo& info : kMapCodecTable)
    names += (names.empty() ? "" : ", ") + std::string(info.name);
  return names;
}

TangentNormal decodeNormalXy(float r, float g) {
  const float x = 2.0f * r - 1.0f, y = 2.0f * g - 1.0f;
  const float z = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
  const float len2 = x * x + y * y + z * z;
  if (!(len2 > 1e-20f) || !std::isfinite(len2)) return {};
  const float inv = 1.0f / std::sqrt(len2);
  return {x * inv, y * inv, z * inv};
}

EncodedMap encodeMaps(MapCodec codec, const MapCodecParams& params,
                      const std::vector<MapImage>& sources) {
  checkSources(codec, params, sources);
  switch (codec) {
    case MapCodec::NormalXy: {
      EncodedMap e = header(codec, params, sources[0], 2);
      encodeNormalXy(sources[0], e);
      return e;
    }
    case MapCodec::YCbCr420:
      return detail::encodeYCbCr420(params, sources[0]);
    case MapCodec::Pack44:
    case MapCodec::Orm: {
      EncodedMap e = header(codec, params, sources[0], codec == MapCodec::Pack44 ? 1 : 3);
      encodeScalars(sources, e);
      return e;
    }
  }
  throw TextureError("unknown map codec");
}

std::vector<MapImage> decodeMaps(const EncodedMap& encoded) {
  static constexpr int kFileChannels[] = {2, 1, 1, 3};
  const int channels = kFileChannels[static_cast<std::size_t>(encoded.codec) % 4];
  const bool planar = encoded.codec == MapCodec::YCbCr420;
  if (encoded.fileChannels != channels || encoded.width < 1 || encoded.height < 1 ||
      encoded.codes.size() !=
          static_cast<std::size_t>(encoded.fileWidth) * encoded.fileHeight * encoded.fileChannels ||
      (!planar && (encoded.fileWidth != encoded.width || encoded.fileHeight != encoded.height)))
    throw TextureError(what(encoded.codec) + "the encoded image has " +
                       std::to_string(encoded.fileChannels) + " channel(s) of " +
                       std::to_string(encoded.fileWidth) + " x " +
                       std::to_string(encoded.fileHeight) + " texels; the codec stores " +
                       std::to_string(channels) + " channel(s)");
  switch (encoded.codec) {
    case MapCodec::NormalXy:
      return {decodeNormalXyMap(encoded)};
    case MapCodec::YCbCr420:
      return {detail::decodeYCbCr420(encoded)};
    case MapCodec::Pack44:
    case MapCodec::Orm:
      return decodeScalars(encoded);
  }
  throw TextureError("unknown map codec");
}

}  // namespace tessera::tex
