// Piecewise-constant distributions for importance sampling (pbrt-v4 §A.5 style): a discrete /
// 1D distribution over cells, and a 2D one as a marginal over rows times conditionals.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <vector>

namespace tessera {

class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(std::vector<float> weights);

  int size() const { return static_cast<int>(weights_.size()); }
  float total() const { return total_; }
  // Chooses a cell with probability weight / total; `remapped` is u rescaled into the cell.
  // Inline for a single cell (e.g. one light): nothing to search.
  int sampleDiscrete(float u, float* pmf = nullptr, float* remapped = nullptr) const {
    if (weights_.size() != 1) return sampleDiscreteSearch(u, pmf, remapped);
    if (pmf) *pmf = this->pmf(0);
    if (remapped) *remapped = weights_[0] > 0.0f ? std::min(u, 0.99999994f) : 0.0f;
    return 0;
  }
  float pmf(int index) const { return total_ > 0.0f ? weights_[index] / total_ : 0.0f; }
  // Continuous sample in [0, 1) with density pdf (relative to the unit interval).
  float sampleContinuous(float u, float* pdf, int* cell) const;
  float pdfContinuous(float x) const;

 private:
  int sampleDiscreteSearch(float u, float* pmf, float* remapped) const;

  std::vector<float> weights_;
  std::vector<double> cdf_;  // size + 1 entries
  float total_ = 0.0f;
};

class Distribution2D {
 public:
  Distribution2D() = default;
  // weights: width * height, row-major, row 0 first.
  Distribution2D(const std::vector<float>& weights, int width, int height);
  // Returns (x, y) in [0,1)^2 with density pdf over the unit square.
  glm::vec2 sample(const glm::vec2& u, float* pdf) const;
  float pdf(const glm::vec2& p) const;

 private:
  std::vector<Distribution1D> rows_;
  Distribution1D marginal_;
};

}  // namespace tessera
