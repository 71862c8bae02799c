// Public types of the Tessera software rasterizer (namespace tessera::raster): view-space
// vertices with N perspective-interpolated attributes, the pinhole projection to pixels, the
// viewport, and the operation counters both traversals report.
//
// Conventions: view space has the eye at the origin, x to the right, y up and z = w = depth
// along the view axis (> 0 in front). Pixel (0, 0) is the top-left pixel; pixel (x, y) covers
// [x, x + 1) x [y, y + 1) and is sampled at its centre (x + 0.5, y + 0.5).
//
// Thread-safety: every type here is a plain value; nothing is shared. Allocation: none.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace tessera::raster {

// A triangle corner in view space with N attributes interpolated perspective-correctly
// (linear on the triangle in 3D, so linear in screen space only after division by w).
template <int N>
struct ViewVertex {
  glm::dvec3 position{0.0};  // view space; position.z is the depth w
  std::array<double, N> attributes{};
};

// Pinhole projection: pixel x = cx + fx * X / Z, pixel y = cy - fy * Y / Z (y down).
struct Projection {
  double fx = 1, fy = 1, cx = 0, cy = 0;
  glm::dvec2 toPixel(const glm::dvec3& p) const {
    return {cx + fx * p.x / p.z, cy - fy * p.y / p.z};
  }
};

// The pixels drawn: [0, width) x [0, height). Each side at most kMaxViewportSide.
struct Viewport {
  int width = 0, height = 0;
};
inline constexpr int kMaxViewportSide = 1 << 15;

// Operation counters (the thesis' CPU-operation methodology, §4). A traversal takes its counter
// type as a template parameter: NoCounters compiles every count away, OpCounters keeps them.
// Counted per drawn pixel (a "texel" of the thesis) and per line:
//   divisions       floating-point divisions of the perspective-correct interpolation (one per
//                   pixel for the scanline traversal, one per line for constant-depth lines);
//                   triangle setup is counted apart, in setupDivisions (the same for both);
//   pixelsWritten   pixels covered and handed to the fragment function;
//   pixelsVisited   pixels whose coverage was evaluated on the way (written or not);
//   linesWalked     rows (scanline) or constant-depth lines with at least one written pixel;
//   adds, muls      floating-point additions and multiplications of the interpolation per
//                   visited pixel (attribute accumulators, reciprocal refinement, products);
//   intOps          integer additions and comparisons of the walk (edge functions, stepping);
//   steepLines, steepPixels  constant-depth lines (and their pixels) too steep in depth to refine
//                   the line's reciprocal, divided per pixel instead (constant_depth.h).
struct OpCounters {
  static constexpr bool kEnabled = true;
  std::uint64_t divisions = 0, setupDivisions = 0, pixelsWritten = 0, pixelsVisited = 0,
                linesWalked = 0, adds = 0, muls = 0, intOps = 0, steepLines = 0, steepPixels = 0;
  void division(std::uint64_t n = 1) { divisions += n; }
  void setupDivision(std::uint64_t n = 1) { setupDivisions += n; }
  void written() { ++pixelsWritten; }
  void visited(std::uint64_t n = 1) { pixelsVisited += n; }
  void line() { ++linesWalked; }
  void add(std::uint64_t n) { adds += n; }
  void mul(std::uint64_t n) { muls += n; }
  void intOp(std::uint64_t n) { intOps += n; }
  OpCounters& operator+=(const OpCounters& o) {
    divisions += o.divisions;
    setupDivisions += o.setupDivisions;
    pixelsWritten += o.pixelsWritten;
    pixelsVisited += o.pixelsVisited;
    linesWalked += o.linesWalked;
    adds += o.adds;
    muls += o.muls;
    intOps += o.intOps;
    steepLines += o.steepLines;
    steepPixels += o.steepPixels;
    return *this;
  }
};

struct NoCounters {
  static constexpr bool kEnabled = false;
  void division(std::uint64_t = 1) {}
  void setupDivision(std::uint64_t = 1) {}
  void written() {}
  void visited(std::uint64_t = 1) {}
  void line() {}
  void add(std::uint64_t) {}
  void mul(std::uint64_t) {}
  void intOp(std::uint64_t) {}
};

}  // namespace tessera::raster
