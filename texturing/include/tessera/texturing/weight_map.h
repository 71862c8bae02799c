// Weight maps: the thesis' precomputed EWA weights, read per texel instead of evaluating the
// weight function. Indexed in the footprint ellipse's own frame, where the ellipse is the unit
// disk: x = (d . axis1) / radius1, y = (d . axis2) / radius2 for a texel offset d from the centre.
//
// Layouts (N = resolution; every cell stores the weight function at its centre):
//  - Full2D   N x N cells over [-1, 1]^2:  cell (i, j) = f(-1 + (i + 0.5) 2/N, -1 + (j + 0.5) 2/N),
//             looked up at i = floor((x + 1) N / 2), j = floor((y + 1) N / 2).
//  - Quarter  N/2 x N/2 cells over [0, 1]^2 for functions symmetric in both axes:
//             cell (i, j) = f((i + 0.5) 2/N, (j + 0.5) 2/N), looked up at i = floor(|x| N / 2).
//  - Radial1D N cells over r^2 = x^2 + y^2 = Q/F in [0, 1] for radial functions:
//             cell k = f(sqrt((k + 0.5) / N), 0), looked up at k = floor(r^2 N) (no square root).
// Indices past the last cell are clamped to it. WeightMapKind is declared in filter_modes.h.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera::tex {

// A weight as a function of the ellipse-frame coordinates (x, y); it is evaluated over the whole
// square [-1, 1]^2 (the filter itself truncates at the ellipse, x^2 + y^2 <= 1).
using WeightFunction = std::function<float(float x, float y)>;

class WeightMap {
 public:
  WeightMap() = default;
  // Tabulates `weight`. Quarter needs an even resolution and a function symmetric in x and y;
  // Radial1D a radially symmetric one (both checked on a grid; std::invalid_argument otherwise).
  static WeightMap generate(WeightMapKind kind, int resolution, const WeightFunction& weight);
  // The EWA Gaussian exp(-alpha r^2).
  static WeightMap gaussian(WeightMapKind kind, int resolution, float alpha);

  WeightMapKind kind() const { return kind_; }
  int resolution() const { return resolution_; }
  int width() const { return width_; }    // cells along x (N, N/2 or N)
  int height() const { return height_; }  // cells along y (N, N/2 or 1)
  const float* data() const { return weights_.data(); }
  float at(int x, int y) const { return weights_[static_cast<std::size_t>(y) * width_ + x]; }
  // The weight this map returns for ellipse-frame coordinates (x, y) (same index math as EWA).
  float lookup(float x, float y) const;

  // Float EXR, one channel "Y", with the kind and resolution as metadata.
  void saveExr(const std::string& path) const;
  static WeightMap loadExr(const std::string& path);
  // The thesis' lossless encoding: each weight in [0, 1] as a 32-bit integer
  // n = round(w (2^32 - 1)) split big-endian over the R, G, B, A bytes of an RGBA8 PNG.
  // Throws std::invalid_argument if a weight lies outside [0, 1].
  void savePng(const std::string& path) const;
  static WeightMap loadPng(const std::string& path);
  static std::uint32_t encodeWeight(float weight);
  static float decodeWeight(std::uint32_t code);

  // Builds from raw cells (used by the loaders); throws std::invalid_argument on bad sizes.
  static WeightMap fromCells(WeightMapKind kind, int resolution, std::vector<float> cells);

 private:
  WeightMapKind kind_ = WeightMapKind::Full2D;
  int resolution_ = 0, width_ = 0, height_ = 0;
  std::vector<float> weights_;
};

const char* weightMapKindName(WeightMapKind kind);  // "2d", "quarter", "1d"

// The process-wide cache of Gaussian maps keyed by (kind, resolution, alpha): built once,
// thread-safely, on first request; lookups after that take no lock and allocate nothing.
// Returns null only if the cache is full (64 distinct keys); sample() then uses exact EWA.
const WeightMap* cachedGaussianWeightMap(WeightMapKind kind, int resolution, float alpha);

// EWA with a caller-supplied weight map (any kind, any weight function); options.mode is
// ignored, the anisotropy limit is honoured. Same degenerate-footprint rules as sample().
Rgba sample(const Texture& texture, const Footprint& footprint, const FilterOptions& options,
            const WeightMap& weightMap);

}  // namespace tessera::tex
