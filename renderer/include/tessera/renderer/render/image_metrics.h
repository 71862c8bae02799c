// Error metrics between rendered images (pure functions on films and float planes), used by
// `tessera compare-filters` (docs/filtering.md defines every metric).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

#include "tessera/renderer/render/film.h"

namespace tessera {

// A single-channel float image, row-major, (0, 0) = top-left.
struct Plane {
  int width = 0, height = 0;
  std::vector<float> values;

  Plane() = default;
  Plane(int w, int h, float fill = 0.0f)
      : width(w), height(h), values(static_cast<std::size_t>(w) * h, fill) {}
  float& at(int x, int y) { return values[static_cast<std::size_t>(y) * width + x]; }
  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

// Root-mean-square difference over every pixel and the three RGB channels (linear radiance).
// Throws std::invalid_argument if the sizes differ or the images are empty.
double rmse(std::span<const glm::vec3> image, std::span<const glm::vec3> reference);
double rmse(const Film& image, const Film& reference);  // of the beauty

// One colour channel (0 = R, 1 = G, 2 = B) of `image - reference`, signed.
Plane errorPlane(const Film& image, const Film& reference, int channel);

// Per pixel: sqrt(mean over R, G, B of the squared error), for heat maps.
Plane errorMagnitude(const Film& image, const Film& reference);

// Orthonormal 2D DCT-II (separable, direct O(W H (W + H))): coefficient (k, l) is
//   c(k) c(l) sum_{x,y} p(x, y) cos(pi (x + 1/2) k / W) cos(pi (y + 1/2) l / H),
// c(0) = sqrt(1/N), c(k > 0) = sqrt(2/N). Orthonormal, so the sum of squares is preserved
// (Parseval). Coefficient (k, l) has the spatial frequency (k / 2W, l / 2H) cycles per pixel.
Plane dct2(const Plane& p);

// Radial frequency of DCT coefficient (k, l) of a W x H image in cycles per pixel:
// sqrt((k / 2W)^2 + (l / 2H)^2); 0 for the mean, about 0.5 at the Nyquist limit per axis.
double dctFrequency(int k, int l, int width, int height);

// Sum of squared DCT coefficients whose radial frequency is above `cutoff` (cycles per pixel).
// With cutoff < 0 this is the plane's total energy (the sum of its squared values).
double highFrequencyEnergy(const Plane& p, double cutoff);

// High-frequency RMSE of `image` against `reference`: sqrt(sum over R, G, B of the energy of the
// error plane above `cutoff`, divided by 3 W H). With cutoff < 0 it equals rmse(image, reference);
// it never exceeds it.
double highFrequencyRmse(const Film& image, const Film& reference, double cutoff);

// The value below which a fraction q in [0, 1] of the plane's values lie (nearest rank).
float percentile(const Plane& p, double q);

}  // namespace tessera
