// Baked maps to PNG or EXR files: bake/bake_output.h.
#include "tessera/bake/bake_output.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/texturing/color_space.h"
#include "tessera/texturing/image_io.h"

namespace tessera::bake {

namespace {

// Texels as fixed-point values of `maxValue` (255 or 65535), sRGB-encoded for colour maps.
template <class T>
std::vector<T> quantized(const BakedMap& map, float maxValue) {
  const bool srgb = bakeMapInfo(map.kind).srgb;
  std::vector<T> out(map.texels.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    float v = std::clamp(map.texels[i], 0.0f, 1.0f);
    if (srgb) v = tex::linearToSrgb(v);
    out[i] = static_cast<T>(std::lround(v * maxValue));
  }
  return out;
}

}  // namespace

bool parseMapFileFormat(std::string_view name, MapFileFormat& out) {
  if (name == "png")
    out = MapFileFormat::Png8;
  else if (name == "png16")
    out = MapFileFormat::Png16;
  else if (name == "exr")
    out = MapFileFormat::Exr;
  else
    return false;
  return true;
}

std::string mapFileName(BakeMapKind kind, MapFileFormat format) {
  return std::string(bakeMapInfo(kind).name) + (format == MapFileFormat::Exr ? ".exr" : ".png");
}

void writeBakedMap(const std::string& path, const BakedMap& map, int resolution,
                   MapFileFormat format) {
  const int channels = bakeMapInfo(map.kind).channels;
  tex::ImageLayout layout{resolution, resolution, channels, tex::PixelFormat::Float, {}, {}};
  if (channels == 1) layout.channelNames = {"Y"};
  std::vector<std::uint8_t> bytes8;
  std::vector<std::uint16_t> bytes16;
  const void* pixels = map.texels.data();
  if (format == MapFileFormat::Png8) {
    layout.format = tex::PixelFormat::Uint8;
    bytes8 = quantized<std::uint8_t>(map, 255.0f);
    pixels = bytes8.data();
  } else if (format == MapFileFormat::Png16) {
    layout.format = tex::PixelFormat::Uint16;
    bytes16 = quantized<std::uint16_t>(map, 65535.0f);
    pixels = bytes16.data();
  }
  writeAtomically(path, [&](const std::string& temp) {
    std::string error;
    if (!tex::writeImageFile(temp, layout, pixels, error))
      throw InputError(excerptForMessage(path) + ": cannot write the map: " + error);
  });
}

}  // namespace tessera::bake
