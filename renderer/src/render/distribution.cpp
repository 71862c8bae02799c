#include "tessera/renderer/render/distribution.h"

#include <algorithm>

namespace tessera {

Distribution1D::Distribution1D(std::vector<float> weights) : weights_(std::move(weights)) {
  cdf_.assign(weights_.size() + 1, 0.0);
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    weights_[i] = std::max(0.0f, weights_[i]);
    cdf_[i + 1] = cdf_[i] + weights_[i];
  }
  total_ = static_cast<float>(cdf_.back());
}

int Distribution1D::sampleDiscreteSearch(float u, float* pmfOut, float* remapped) const {
  const int n = size();
  if (n == 0) return -1;
  const double target = static_cast<double>(u) * cdf_.back();
  // First cell whose upper CDF bound exceeds the target (cells of zero weight are never chosen).
  int index =
      static_cast<int>(std::upper_bound(cdf_.begin() + 1, cdf_.end(), target) - cdf_.begin()) - 1;
  index = std::clamp(index, 0, n - 1);
  while (index > 0 && weights_[index] <= 0.0f) --index;
  if (pmfOut) *pmfOut = pmf(index);
  if (remapped) {
    const double w = weights_[index];
    *remapped = w > 0.0
                    ? static_cast<float>(std::clamp((target - cdf_[index]) / w, 0.0, 0.99999994))
                    : 0.0f;
  }
  return index;
}

float Distribution1D::sampleContinuous(float u, float* pdfOut, int* cell) const {
  float remapped = 0.0f;
  const int i = sampleDiscrete(u, nullptr, &remapped);
  if (cell) *cell = i;
  if (pdfOut) *pdfOut = total_ > 0.0f ? weights_[i] * size() / total_ : 0.0f;
  return std::min((i + remapped) / static_cast<float>(size()), 0.99999994f);
}

float Distribution1D::pdfContinuous(float x) const {
  if (total_ <= 0.0f) return 0.0f;
  const int i = std::clamp(static_cast<int>(x * size()), 0, size() - 1);
  return weights_[i] * size() / total_;
}

Distribution2D::Distribution2D(const std::vector<float>& weights, int width, int height) {
  std::vector<float> rowTotals(height);
  rows_.reserve(height);
  for (int y = 0; y < height; ++y) {
    std::vector<float> row(weights.begin() + static_cast<std::ptrdiff_t>(y) * width,
                           weights.begin() + static_cast<std::ptrdiff_t>(y + 1) * width);
    rows_.emplace_back(std::move(row));
    rowTotals[y] = rows_.back().total();
  }
  marginal_ = Distribution1D(std::move(rowTotals));
}

glm::vec2 Distribution2D::sample(const glm::vec2& u, float* pdfOut) const {
  float pdfY = 0.0f, pdfX = 0.0f;
  int row = 0;
  const float y = marginal_.sampleContinuous(u.y, &pdfY, &row);
  const float x = rows_[row].sampleContinuous(u.x, &pdfX, nullptr);
  if (pdfOut) *pdfOut = pdfX * pdfY;
  return {x, y};
}

float Distribution2D::pdf(const glm::vec2& p) const {
  const int row = std::clamp(static_cast<int>(p.y * marginal_.size()), 0, marginal_.size() - 1);
  return marginal_.pdfContinuous(p.y) * rows_[row].pdfContinuous(p.x);
}

}  // namespace tessera
