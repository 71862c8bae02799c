#include "mip_pyramid.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "texel_codec.h"

namespace tessera::tex::detail {
namespace {

// Box-filter taps of one destination index: source texels [first, first + count) with weights.
struct BoxTaps {
  int first = 0;
  int count = 0;
  float weight[4] = {0, 0, 0, 0};
};

// Destination texel i covers the source interval [i * n / m, (i + 1) * n / m]; each source texel
// j is weighted by the length of its overlap with that interval, divided by n / m.
std::vector<BoxTaps> boxTaps(int sourceSize, int destinationSize) {
  std::vector<BoxTaps> taps(destinationSize);
  const double ratio = static_cast<double>(sourceSize) / destinationSize;
  for (int i = 0; i < destinationSize; ++i) {
    const double lo = i * ratio, hi = (i + 1) * ratio;
    BoxTaps& t = taps[i];
    t.first = static_cast<int>(std::floor(lo));
    const int last = std::min(sourceSize - 1, static_cast<int>(std::ceil(hi)) - 1);
    t.count = std::min(4, last - t.first + 1);
    for (int k = 0; k < t.count; ++k) {
      const double a = std::max(lo, static_cast<double>(t.first + k));
      const double b = std::min(hi, static_cast<double>(t.first + k + 1));
      t.weight[k] = static_cast<float>(std::max(0.0, b - a) / ratio);
    }
  }
  return taps;
}

// A level as linear floats, `channels` values a texel (left uninitialised when made, on huge
// pages when large: texel_memory.h; every value is written before it is read, and zero-filling
// tens of megabytes costs more than the filter pass that writes them).
struct FloatLevel {
  int width = 0, height = 0;
  std::vector<float, TexelAllocator<float>> values;
};

// One level down from a source of `width` x `height` texels of `channels` values, whose rows
// `sourceRow(y, scratch)` returns (a pointer to width * channels floats). Separable: along x into
// rows of doubles (each made once and kept while output rows need it: at most four), then along
// y; the same operations in the same order per channel as a whole-level pass.
template <class SourceRow>
FloatLevel downsample(int width, int height, int channels, SourceRow sourceRow) {
  const int w = nextLevelSize(width), h = nextLevelSize(height);
  const std::vector<BoxTaps> tapsX = boxTaps(width, w);
  const std::vector<BoxTaps> tapsY = boxTaps(height, h);
  const std::size_t rowValues = static_cast<std::size_t>(w) * channels;
  std::vector<double> rows(4 * rowValues);
  int rowHeld[4] = {-1, -1, -1, -1};
  std::vector<float> scratch(static_cast<std::size_t>(width) * channels);
  // Pass 1, in double for exact means: source row y filtered along x, in slot y mod 4.
  const auto filteredRow = [&](int y) -> const double* {
    double* dst = rows.data() + static_cast<std::size_t>(y & 3) * rowValues;
    if (rowHeld[y & 3] == y) return dst;
    rowHeld[y & 3] = y;
    std::fill(dst, dst + rowValues, 0.0);
    const float* src = sourceRow(y, scratch.data());
    for (int x = 0; x < w; ++x) {
      const BoxTaps& t = tapsX[x];
      for (int k = 0; k < t.count; ++k)
        for (int c = 0; c < channels; ++c)
          dst[x * channels + c] += t.weight[k] * src[(t.first + k) * channels + c];
    }
    return dst;
  };
  // Pass 2: along y.
  FloatLevel level{w, h, {}};
  level.values.resize(static_cast<std::size_t>(w) * h * channels);
  for (int y = 0; y < h; ++y) {
    const BoxTaps& t = tapsY[y];
    const double* taps[4] = {};
    for (int k = 0; k < t.count; ++k) taps[k] = filteredRow(t.first + k);
    float* dst = level.values.data() + static_cast<std::size_t>(y) * rowValues;
    for (std::size_t x = 0; x < rowValues; ++x) {
      double sum = 0.0;
      for (int k = 0; k < t.count; ++k) sum += t.weight[k] * taps[k][x];
      dst[x] = static_cast<float>(sum);
    }
  }
  return level;
}

MipLevel stored(const FloatLevel& f, const TexelLayout& layout) {
  MipLevel level;
  level.width = f.width;
  level.height = f.height;
  const std::size_t texels = static_cast<std::size_t>(f.width) * f.height;
  resizeLevel(level, texels * layout.bytesPerTexel());
  encodeTexels(f.values.data(), texels, layout, level.data.data());
  return level;
}

}  // namespace

void completeMipPyramid(std::vector<MipLevel>& levels, const TexelLayout& layout) {
  if (levels.back().width == 1 && levels.back().height == 1) return;
  const int channels = layout.channels;
  // The first new level from the last given one, its rows decoded as lookups read them.
  const MipLevel& last = levels.back();
  const std::size_t rowBytes = static_cast<std::size_t>(last.width) * layout.bytesPerTexel();
  FloatLevel current = downsample(last.width, last.height, channels, [&](int y, float* scratch) {
    decodeTexels(last.data.data() + y * rowBytes, static_cast<std::size_t>(last.width), layout,
                 scratch);
    return static_cast<const float*>(scratch);
  });
  for (;;) {
    levels.push_back(stored(current, layout));
    if (current.width == 1 && current.height == 1) break;
    const std::size_t rowValues = static_cast<std::size_t>(current.width) * channels;
    current = downsample(current.width, current.height, channels, [&](int y, float*) {
      return static_cast<const float*>(current.values.data() + y * rowValues);
    });
  }
}

}  // namespace tessera::tex::detail
