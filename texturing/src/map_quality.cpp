// Quality of decoded maps against their sources (map_quality.h).
#include "tessera/texturing/map_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tessera/texturing/color_space.h"

namespace tessera::tex {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Accumulator {
  double sumSquares = 0, maxError = 0;
  long long count = 0;

  void add(double reference, double value) {
    const double d = std::abs(value - reference);
    sumSquares += d * d;
    maxError = std::max(maxError, d);
    ++count;
  }
};

// The unit normal the normal-xy encoder sees in an RGB texel (z below the horizon clamped).
void unitNormal(const float* p, double n[3]) {
  n[0] = 2.0 * p[0] - 1.0;
  n[1] = 2.0 * p[1] - 1.0;
  n[2] = std::max(0.0, 2.0 * p[2] - 1.0);
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 1e-20) {
    for (int i = 0; i < 3; ++i) n[i] /= len;
  } else {
    n[0] = n[1] = 0.0, n[2] = 1.0;
  }
}

double angleDeg(const double a[3], const double b[3]) {
  const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2];
  const double cz = a[0] * b[1] - a[1] * b[0];
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * 180.0 / kPi;
}

double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

void checkShapes(MapCodec codec, const std::vector<MapImage>& sources,
                 const std::vector<MapImage>& decoded) {
  const MapCodecInfo& info = mapCodecInfo(codec);
  if (static_cast<int>(sources.size()) != info.sources ||
      static_cast<int>(decoded.size()) != info.decodedMaps)
    throw TextureError(std::string(info.name) + ": wrong number of maps to compare");
  for (const MapImage& m : decoded)
    for (const MapImage& s : sources)
      if (m.width != s.width || m.height != s.height)
        throw TextureError(std::string(info.name) + ": decoded and source maps differ in size");
}

}  // namespace

Lab srgbToLab(double r, double g, double b) {
  const double lr = srgbToLinear(static_cast<float>(r)), lg = srgbToLinear(static_cast<float>(g));
  const double lb = srgbToLinear(static_cast<float>(b));
  // IEC 61966-2-1 linear sRGB -> XYZ (D65), normalised by the white point.
  const double x = (0.4124 * lr + 0.3576 * lg + 0.1805 * lb) / 0.95047;
  const double y = 0.2126 * lr + 0.7152 * lg + 0.0722 * lb;
  const double z = (0.0193 * lr + 0.1192 * lg + 0.9505 * lb) / 1.08883;
  const double fx = labF(x), fy = labF(y), fz = labF(z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

MapQuality compareDecodedMaps(MapCodec codec, const std::vector<MapImage>& sources,
                              const std::vector<MapImage>& decoded) {
  checkShapes(codec, sources, decoded);
  Accumulator acc;
  MapQuality q;
  const std::size_t n = static_cast<std::size_t>(sources[0].width) * sources[0].height;
  if (codec == MapCodec::NormalXy) {
    double sumAngle = 0, maxAngle = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double ref[3], dec[3];
      unitNormal(&sources[0].values[i * sources[0].channels], ref);
      for (int c = 0; c < 3; ++c) dec[c] = 2.0 * decoded[0].values[i * 3 + c] - 1.0;
      for (int c = 0; c < 3; ++c) acc.add(0.5 * (ref[c] + 1.0), decoded[0].values[i * 3 + c]);
      const double a = angleDeg(ref, dec);
      sumAngle += a;
      maxAngle = std::max(maxAngle, a);
    }
    q.meanAngleDeg = sumAngle / static_cast<double>(n);
    q.maxAngleDeg = maxAngle;
  } else if (codec == MapCodec::YCbCr420) {
    double sumDe = 0, maxDe = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const float* s = &sources[0].values[i * sources[0].channels];
      const float* d = &decoded[0].values[i * 3];
      double ref[3];
      for (int c = 0; c < 3; ++c) ref[c] = std::clamp(static_cast<double>(s[c]), 0.0, 1.0);
      for (int c = 0; c < 3; ++c) acc.add(ref[c], d[c]);
      const Lab a = srgbToLab(ref[0], ref[1], ref[2]), b = srgbToLab(d[0], d[1], d[2]);
      const double de = std::sqrt((a.l - b.l) * (a.l - b.l) + (a.a - b.a) * (a.a - b.a) +
                                  (a.b - b.b) * (a.b - b.b));
      sumDe += de;
      maxDe = std::max(maxDe, de);
    }
    q.meanDeltaE = sumDe / static_cast<double>(n);
    q.maxDeltaE = maxDe;
  } else {
    for (std::size_t m = 0; m < sources.size(); ++m)
      for (std::size_t i = 0; i < n; ++i)
        acc.add(
            std::clamp(static_cast<double>(sources[m].values[i * sources[m].channels]), 0.0, 1.0),
            decoded[m].values[i]);
  }
  const double mse = acc.count ? acc.sumSquares / static_cast<double>(acc.count) : 0.0;
  q.rmse = std::sqrt(mse);
  q.maxError = acc.maxError;
  q.psnrDb = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return q;
}

}  // namespace tessera::tex
