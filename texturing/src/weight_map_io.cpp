// Weight maps on disk: float EXR, and the thesis' lossless 32-bit integers in RGBA8 PNG.
#include <stdexcept>

#include "tessera/texturing/image_io.h"
#include "tessera/texturing/weight_map.h"

namespace tessera::tex {
namespace {

constexpr const char* kKindAttribute = "tessera:weightmap_kind";
constexpr const char* kResolutionAttribute = "tessera:weightmap_resolution";

void describe(ImageLayout& layout, const WeightMap& map) {
  layout.attributes.push_back({kKindAttribute, std::string(weightMapKindName(map.kind()))});
  layout.attributes.push_back({kResolutionAttribute, map.resolution()});
}

// Kind and resolution from the metadata, or inferred from the size (1 row: 1D, else 2D).
void identify(const ImageReader& in, const ImageInfo& info, WeightMapKind& kind, int& resolution) {
  const std::string name = in.stringAttribute(kKindAttribute);
  resolution = in.intAttribute(kResolutionAttribute, 0);
  if (name == "quarter") {
    kind = WeightMapKind::Quarter;
    if (resolution == 0) resolution = info.width * 2;
  } else if (name == "1d" || (name.empty() && info.height == 1)) {
    kind = WeightMapKind::Radial1D;
    if (resolution == 0) resolution = info.width;
  } else {
    kind = WeightMapKind::Full2D;
    if (resolution == 0) resolution = info.width;
  }
}

void writeImage(const std::string& path, const ImageLayout& layout, const void* pixels) {
  std::string error;
  if (!writeImageFile(path, layout, pixels, error))
    throw std::runtime_error(path + ": cannot write weight map: " + error);
}

std::unique_ptr<ImageReader> openWeightMap(const std::string& path, bool unassociatedAlpha) {
  std::string error;
  std::unique_ptr<ImageReader> in = ImageReader::openFile(path, error, unassociatedAlpha);
  if (!in) throw std::runtime_error(path + ": cannot open weight map: " + error);
  return in;
}

void readWeights(ImageReader& in, const std::string& path, int channels, PixelFormat format,
                 void* pixels) {
  std::string error;
  if (!in.readLevel(0, channels, format, pixels, error))
    throw std::runtime_error(path + ": cannot read weight map: " + error);
}

}  // namespace

void WeightMap::saveExr(const std::string& path) const {
  ImageLayout layout{width_, height_, 1, PixelFormat::Float, {"Y"}, {}};
  describe(layout, *this);
  writeImage(path, layout, weights_.data());
}

WeightMap WeightMap::loadExr(const std::string& path) {
  const std::unique_ptr<ImageReader> in = openWeightMap(path, false);
  const ImageInfo info = in->info();
  WeightMapKind kind;
  int resolution = 0;
  identify(*in, info, kind, resolution);
  std::vector<float> cells(static_cast<std::size_t>(info.width) * info.height);
  readWeights(*in, path, 1, PixelFormat::Float, cells.data());
  return fromCells(kind, resolution, std::move(cells));
}

void WeightMap::savePng(const std::string& path) const {
  // n = round(w (2^32 - 1)), bytes R G B A = bits 31..24, 23..16, 15..8, 7..0.
  std::vector<unsigned char> bytes(weights_.size() * 4);
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    const std::uint32_t n = encodeWeight(weights_[i]);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + b] = static_cast<unsigned char>(n >> (24 - 8 * b));
  }
  ImageLayout layout{width_, height_, 4, PixelFormat::Uint8, {}, {}};
  layout.attributes.push_back({"oiio:UnassociatedAlpha", 1});  // A is data: never premultiply
  describe(layout, *this);
  writeImage(path, layout, bytes.data());
}

WeightMap WeightMap::loadPng(const std::string& path) {
  const std::unique_ptr<ImageReader> in = openWeightMap(path, true);
  const ImageInfo info = in->info();
  if (info.channels != 4) throw std::runtime_error(path + ": weight map PNG must be RGBA8");
  WeightMapKind kind;
  int resolution = 0;
  identify(*in, info, kind, resolution);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(info.width) * info.height * 4);
  readWeights(*in, path, 4, PixelFormat::Uint8, bytes.data());
  std::vector<float> cells(static_cast<std::size_t>(info.width) * info.height);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::uint32_t n = 0;
    for (int b = 0; b < 4; ++b) n = (n << 8) | bytes[i * 4 + b];
    cells[i] = decodeWeight(n);
  }
  return fromCells(kind, resolution, std::move(cells));
}

}  // namespace tessera::tex
