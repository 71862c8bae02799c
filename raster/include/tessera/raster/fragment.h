// What a traversal hands to the fragment function for each covered pixel, and the analytic
// screen-space derivatives of its attributes.
//
// Thread-safety: plain values. Allocation: none.
#pragma once

#include <glm/glm.hpp>

#include <array>

#include "tessera/raster/triangle_setup.h"

namespace tessera::raster {

template <int N>
struct Fragment {
  int x = 0, y = 0;
  double invW = 0;  // 1/w at the pixel centre, exact up to the additions (the depth-test key)
  double w = 0;  // its reciprocal: the view depth (refined, not divided, on constant-depth lines)
  std::array<double, N> attributes{};  // perspective-correct at the pixel centre
};

// d(attribute k)/dx and /dy at the fragment, in attribute units per pixel: the quotient rule on
// attribute = (attribute/w) / (1/w), both planes: (d(a/w) - a d(1/w)) * w (Heckbert 1989, §3.5).
// Exact for the planar mapping; no division beyond the fragment's w.
template <int N>
glm::dvec2 attributeDerivatives(const TriangleSetup<N>& t, const Fragment<N>& f, int k) {
  const double a = f.attributes[k];
  return {(t.attributes[k].dx - a * t.invW.dx) * f.w, (t.attributes[k].dy - a * t.invW.dy) * f.w};
}

}  // namespace tessera::raster
