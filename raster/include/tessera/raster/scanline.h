// The baseline traversal: rows of pixels, perspective-correct attributes by one division per
// pixel (Heckbert 1989, "Fundamentals of Texture Mapping and Image Warping", §3.5: u = (u/w) /
// (1/w), with u/w and 1/w linear in screen space and stepped by one addition per pixel).
//
// Each row's span is computed exactly from the three edge functions (integer floor/ceil
// divisions per row and edge), so no pixel outside the triangle is visited. The one division
// per pixel is a reciprocal of 1/w, then one multiplication per attribute (Heckbert divides
// each of u/w and v/w: one division fewer for two attributes, the same count of adds).
//
// Thread-safety: reads the setup, calls the fragment function on the calling thread.
// Allocation: none.
#pragma once

#include <array>
#include <cstdint>

#include "tessera/raster/fragment.h"
#include "tessera/raster/triangle_setup.h"

namespace tessera::raster {

// Calls fragment(const Fragment<N>&) for every covered pixel of t, rows top to bottom, left to
// right within a row.
template <int N, class Counters, class FragmentFn>
void rasterizeScanline(const TriangleSetup<N>& t, Counters& counters, FragmentFn&& fragment) {
  if (t.empty) return;
  Fragment<N> f;
  for (int y = t.y0; y <= t.y1; ++y) {
    std::int64_t lo = t.x0, hi = t.x1;
    coveredSpan(t.edges, true, y, lo, hi);
    if constexpr (Counters::kEnabled) counters.intOp(9);
    if (lo > hi) continue;
    counters.line();
    const int x0 = static_cast<int>(lo), x1 = static_cast<int>(hi);
    double invW = t.invW.at(x0, y);
    std::array<double, N> num;
    for (int k = 0; k < N; ++k) num[k] = t.attributes[k].at(x0, y);
    if constexpr (Counters::kEnabled) {
      counters.add(2 * (N + 1));  // the row's start values
      counters.mul(2 * (N + 1));
    }
    f.y = y;
    for (int x = x0; x <= x1; ++x) {
      const double w = 1.0 / invW;
      f.x = x;
      f.invW = invW;
      f.w = w;
      for (int k = 0; k < N; ++k) f.attributes[k] = num[k] * w;
      fragment(static_cast<const Fragment<N>&>(f));
      invW += t.invW.dx;
      for (int k = 0; k < N; ++k) num[k] += t.attributes[k].dx;
    }
    if constexpr (Counters::kEnabled) {
      const std::uint64_t n = static_cast<std::uint64_t>(x1 - x0 + 1);
      counters.division(n);
      counters.visited(n);
      counters.pixelsWritten += n;
      counters.add(n * (N + 1));
      counters.mul(n * N);
      counters.intOp(n * 2);  // the loop's counter and compare
    }
  }
}

}  // namespace tessera::raster
