#include "tessera/renderer/render/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tessera {

namespace {

void checkSameSize(std::size_t a, std::size_t b) {
  if (a != b) throw std::invalid_argument("image metrics: images differ in size");
  if (a == 0) throw std::invalid_argument("image metrics: empty image");
}

void checkSameSize(const Film& a, const Film& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("image metrics: images differ in size");
  }
  checkSameSize(a.beauty.size(), b.beauty.size());
}

// Orthonormal DCT-II basis of length n: basis[k * n + x] = c(k) cos(pi (x + 1/2) k / n).
std::vector<double> dctBasis(int n) {
  std::vector<double> basis(static_cast<std::size_t>(n) * n);
  const double c0 = std::sqrt(1.0 / n), ck = std::sqrt(2.0 / n);
  for (int k = 0; k < n; ++k) {
    for (int x = 0; x < n; ++x) {
      basis[static_cast<std::size_t>(k) * n + x] =
          (k == 0 ? c0 : ck) * std::cos(std::numbers::pi * (x + 0.5) * k / n);
    }
  }
  return basis;
}

}  // namespace

double rmse(std::span<const glm::vec3> image, std::span<const glm::vec3> reference) {
  checkSameSize(image.size(), reference.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(image[i][c]) - reference[i][c];
      sum += d * d;
    }
  }
  return std::sqrt(sum / (3.0 * static_cast<double>(image.size())));
}

double rmse(const Film& image, const Film& reference) {
  checkSameSize(image, reference);
  return rmse(image.beauty, reference.beauty);
}

Plane errorPlane(const Film& image, const Film& reference, int channel) {
  checkSameSize(image, reference);
  Plane p(image.width, image.height);
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    p.values[i] = image.beauty[i][channel] - reference.beauty[i][channel];
  }
  return p;
}

Plane errorMagnitude(const Film& image, const Film& reference) {
  checkSameSize(image, reference);
  Plane p(image.width, image.height);
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    const glm::vec3 d = image.beauty[i] - reference.beauty[i];
    p.values[i] = std::sqrt(glm::dot(d, d) / 3.0f);
  }
  return p;
}

Plane dct2(const Plane& p) {
  const int w = p.width, h = p.height;
  const std::vector<double> bx = dctBasis(w), by = dctBasis(h);
  // Rows first: r(k, y) = sum_x bx(k, x) p(x, y).
  std::vector<double> rows(static_cast<std::size_t>(w) * h, 0.0);
  for (int y = 0; y < h; ++y) {
    const float* src = &p.values[static_cast<std::size_t>(y) * w];
    for (int k = 0; k < w; ++k) {
      const double* b = &bx[static_cast<std::size_t>(k) * w];
      double s = 0.0;
      for (int x = 0; x < w; ++x) s += b[x] * src[x];
      rows[static_cast<std::size_t>(y) * w + k] = s;
    }
  }
  // Then columns: out(k, l) = sum_y by(l, y) r(k, y).
  Plane out(w, h);
  std::vector<double> acc(static_cast<std::size_t>(w));
  for (int l = 0; l < h; ++l) {
    std::fill(acc.begin(), acc.end(), 0.0);
    const double* b = &by[static_cast<std::size_t>(l) * h];
    for (int y = 0; y < h; ++y) {
      const double* r = &rows[static_cast<std::size_t>(y) * w];
      for (int k = 0; k < w; ++k) acc[k] += b[y] * r[k];
    }
    for (int k = 0; k < w; ++k) out.at(k, l) = static_cast<float>(acc[k]);
  }
  return out;
}

double dctFrequency(int k, int l, int width, int height) {
  const double fx = k / (2.0 * width), fy = l / (2.0 * height);
  return std::sqrt(fx * fx + fy * fy);
}

double highFrequencyEnergy(const Plane& p, double cutoff) {
  if (p.values.empty()) throw std::invalid_argument("image metrics: empty image");
  const Plane c = dct2(p);
  double sum = 0.0;
  for (int l = 0; l < c.height; ++l) {
    for (int k = 0; k < c.width; ++k) {
      if (dctFrequency(k, l, c.width, c.height) > cutoff) {
        const double v = c.at(k, l);
        sum += v * v;
      }
    }
  }
  return sum;
}

double highFrequencyRmse(const Film& image, const Film& reference, double cutoff) {
  checkSameSize(image, reference);
  double energy = 0.0;
  for (int c = 0; c < 3; ++c)
    energy += highFrequencyEnergy(errorPlane(image, reference, c), cutoff);
  return std::sqrt(energy / (3.0 * static_cast<double>(image.beauty.size())));
}

float percentile(const Plane& p, double q) {
  if (p.values.empty()) throw std::invalid_argument("image metrics: empty image");
  std::vector<float> v = p.values;
  const double clamped = std::clamp(q, 0.0, 1.0);
  const std::size_t rank =
      std::min(v.size() - 1, static_cast<std::size_t>(clamped * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
  return v[rank];
}

}  // namespace tessera
