// Triangle setup shared by both traversals: clipping a view-space triangle to the near plane
// and a guard band, snapping the projected corners to fixed point, the three exact edge
// functions with the top-left fill rule, and the screen-space planes of 1/w and attribute/w.
//
// Coverage rule (the same for every traversal, so their pixel sets are identical): pixel
// (x, y) is covered when its centre (x + 0.5, y + 0.5) is strictly inside the triangle, or on
// an edge the triangle owns. Corners are snapped to 1/256 pixel (kSubPixelBits) and the edge
// functions are evaluated exactly in 64-bit integers (coordinates below 2^26 in magnitude after
// the guard band, products below 2^53), so the test has no rounding at all. Top-left rule in
// the y-down raster: with the corners ordered so that the signed area is positive, an edge is
// owned when it goes up (dy < 0), or is horizontal and goes right (the top edge). The reversed
// edge of the neighbour across it gets the opposite answer, so a shared edge's pixels are
// covered exactly once; a pixel centre on a shared vertex goes to exactly one of the triangles
// around it (the usual top-left argument: the rule is a strict total order on directions).
//
// Clipping: a triangle wholly behind the near plane (z < zNear) is dropped; one crossing it is
// cut to the part in front (a quadrilateral, drawn as two triangles sharing an edge); the
// guard band (one viewport size beyond each side) bounds the fixed-point coordinates. Where a
// clip plane cuts an edge, the new corner is computed from the edge's inside corner towards its
// outside corner, so two triangles sharing that edge get the same corner bit for bit.
//
// Degenerate input: non-finite corners, and triangles of zero area after snapping (edge-on to
// the viewer, collapsed, sub-pixel slivers between centres), draw nothing. Both windings are
// drawn; TriangleSetup::frontFacing says which one it was.
//
// Thread-safety: pure functions over values. Allocation: none.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "tessera/raster/raster_types.h"

namespace tessera::raster {

inline constexpr int kSubPixelBits = 8;
inline constexpr std::int64_t kSubPixel = std::int64_t{1} << kSubPixelBits;

// floor(a / b) and ceil(a / b) for b > 0, exact in integers.
inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
inline std::int64_t ceilDiv(std::int64_t a, std::int64_t b) {
  return -floorDiv(-a, b);
}

// An edge function in fixed point: E(X, Y) = ax X + ay Y + c, c already lowered by one when
// the edge is not owned, so that a centre (X, Y) is on the inner side exactly when E >= 0.
struct EdgeFunction {
  std::int64_t ax = 0, ay = 0, c = 0;
  std::int64_t at(std::int64_t X, std::int64_t Y) const { return ax * X + ay * Y + c; }
};

// The pixels of row n (alongX) or column n whose centres the three edges cover: [lo, hi],
// narrowed from the bounds given; lo > hi when there are none. Along the line the edge
// function at centre m is E(m) = M m + R, covered where E >= 0: exact integer bounds.
inline void coveredSpan(const std::array<EdgeFunction, 3>& edges, bool alongX, int n,
                        std::int64_t& lo, std::int64_t& hi) {
  const std::int64_t nc = n * kSubPixel + kSubPixel / 2;
  for (const EdgeFunction& e : edges) {
    const std::int64_t am = alongX ? e.ax : e.ay, an = alongX ? e.ay : e.ax;
    const std::int64_t M = am * kSubPixel, R = am * (kSubPixel / 2) + an * nc + e.c;
    if (M > 0) {
      lo = std::max(lo, ceilDiv(-R, M));
    } else if (M < 0) {
      hi = std::min(hi, floorDiv(R, -M));
    } else if (R < 0) {
      hi = lo - 1;
    }
  }
}

// A quantity linear in screen space (1/w, or an attribute divided by w), evaluated at pixel
// centres: value(x, y) = c + dx x + dy y for integer pixel indices x, y.
struct Plane {
  double dx = 0, dy = 0, c = 0;
  double at(double x, double y) const { return c + dx * x + dy * y; }
};

template <int N>
struct TriangleSetup {
  bool empty = true;
  bool frontFacing = true;  // corners counter-clockwise on screen as given (before reordering)
  std::array<std::int64_t, 3> X{}, Y{};  // snapped corners, fixed point, positive area order
  std::array<EdgeFunction, 3> edges{};   // edge i runs from corner i + 1 to corner i + 2
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;  // pixels whose centre can be covered, in the viewport
  Plane invW;                            // 1/w
  std::array<Plane, N> attributes{};     // attribute / w
  double minInvW = 0;                    // the smallest corner 1/w (> 0)

  bool covers(int x, int y) const {
    const std::int64_t Xc = x * kSubPixel + kSubPixel / 2, Yc = y * kSubPixel + kSubPixel / 2;
    return (edges[0].at(Xc, Yc) | edges[1].at(Xc, Yc) | edges[2].at(Xc, Yc)) >= 0;
  }
};

// Setup of a triangle whose corners are all in front of the camera (z > 0) and within the
// guard band (what clipTriangle hands on). Counts its three reciprocals of w and the plane
// solve's reciprocal of the area as setup divisions.
template <int N, class Counters>
TriangleSetup<N> setupTriangle(const std::array<ViewVertex<N>, 3>& v, const Projection& proj,
                               const Viewport& vp, Counters& counters) {
  TriangleSetup<N> t;
  std::array<glm::dvec2, 3> px;
  std::array<double, 3> invW;
  for (int i = 0; i < 3; ++i) {
    px[i] = proj.toPixel(v[i].position);
    if (!std::isfinite(px[i].x) || !std::isfinite(px[i].y) || !(v[i].position.z > 0)) return t;
    const double limit = 3.0 * kMaxViewportSide;
    if (std::abs(px[i].x) > limit || std::abs(px[i].y) > limit) return t;
    t.X[i] = std::llround(px[i].x * kSubPixel);
    t.Y[i] = std::llround(px[i].y * kSubPixel);
    invW[i] = 1.0 / v[i].position.z;
  }
  counters.setupDivision(3);
  std::array<int, 3> order{0, 1, 2};
  const std::int64_t area =
      (t.X[1] - t.X[0]) * (t.Y[2] - t.Y[0]) - (t.Y[1] - t.Y[0]) * (t.X[2] - t.X[0]);
  if (area == 0) return t;
  // Positive area in the y-down raster is clockwise on screen; view space is y-up, so a
  // counter-clockwise triangle (front face) has negative area here.
  t.frontFacing = area < 0;
  if (area < 0) {
    std::swap(order[1], order[2]);
    std::swap(t.X[1], t.X[2]);
    std::swap(t.Y[1], t.Y[2]);
  }
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const std::int64_t dx = t.X[b] - t.X[a], dy = t.Y[b] - t.Y[a];
    const bool owned = dy < 0 || (dy == 0 && dx > 0);
    t.edges[i] = {-dy, dx, dy * t.X[a] - dx * t.Y[a] - (owned ? 0 : 1)};
  }
  // Pixels whose centre x * 256 + 128 lies within the snapped bounding box.
  const auto [xlo, xhi] = std::minmax({t.X[0], t.X[1], t.X[2]});
  const auto [ylo, yhi] = std::minmax({t.Y[0], t.Y[1], t.Y[2]});
  auto first = [](std::int64_t lo) { return ceilDiv(lo - kSubPixel / 2, kSubPixel); };
  auto last = [](std::int64_t hi) { return floorDiv(hi - kSubPixel / 2, kSubPixel); };
  t.x0 = static_cast<int>(std::max<std::int64_t>(0, first(xlo)));
  t.x1 = static_cast<int>(std::min<std::int64_t>(vp.width - 1, last(xhi)));
  t.y0 = static_cast<int>(std::max<std::int64_t>(0, first(ylo)));
  t.y1 = static_cast<int>(std::min<std::int64_t>(vp.height - 1, last(yhi)));
  if (t.x0 > t.x1 || t.y0 > t.y1) return t;
  // Planes through the snapped corners (in pixels), so that value and coverage agree.
  std::array<glm::dvec2, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = glm::dvec2(t.X[i], t.Y[i]) / static_cast<double>(kSubPixel);
  const glm::dvec2 d1 = q[1] - q[0], d2 = q[2] - q[0];
  const double invDet = 1.0 / (d1.x * d2.y - d1.y * d2.x);
  counters.setupDivision();
  auto plane = [&](double f0, double f1, double f2) {
    Plane p;
    p.dx = ((f1 - f0) * d2.y - (f2 - f0) * d1.y) * invDet;
    p.dy = ((f2 - f0) * d1.x - (f1 - f0) * d2.x) * invDet;
    p.c = f0 + p.dx * (0.5 - q[0].x) + p.dy * (0.5 - q[0].y);
    return p;
  };
  const int o0 = order[0], o1 = order[1], o2 = order[2];
  t.invW = plane(invW[o0], invW[o1], invW[o2]);
  for (int k = 0; k < N; ++k) {
    t.attributes[k] = plane(v[o0].attributes[k] * invW[o0], v[o1].attributes[k] * invW[o1],
                            v[o2].attributes[k] * invW[o2]);
  }
  t.minInvW = std::min({invW[0], invW[1], invW[2]});
  t.empty = false;
  return t;
}

// Clips a view-space triangle to z >= zNear and to the guard band of the viewport, then calls
// emit(setup) for each triangle of the clipped polygon (none, one, or up to six, fanned from
// its first corner). zNear must be > 0.
template <int N, class Counters, class Emit>
void clipAndSetup(const std::array<ViewVertex<N>, 3>& tri, const Projection& proj,
                  const Viewport& vp, double zNear, Counters& counters, Emit&& emit) {
  // Planes as (n, d): inside when dot(n, p) + d >= 0. Near, then the guard band's sides
  // (pixel x >= -G, x <= W + G, y >= -G, y <= H + G with G = max(W, H)).
  const double g = std::max(vp.width, vp.height);
  const std::array<glm::dvec4, 5> planes{{
      {0.0, 0.0, 1.0, -zNear},
      {proj.fx, 0.0, proj.cx + g, 0.0},
      {-proj.fx, 0.0, -(proj.cx - vp.width - g), 0.0},
      {0.0, -proj.fy, proj.cy + g, 0.0},
      {0.0, proj.fy, -(proj.cy - vp.height - g), 0.0},
  }};
  auto dist = [](const glm::dvec4& p, const ViewVertex<N>& v) {
    return p.x * v.position.x + p.y * v.position.y + p.z * v.position.z + p.w;
  };
  bool allInside = true;
  for (const glm::dvec4& p : planes)
    for (const ViewVertex<N>& v : tri) allInside = allInside && dist(p, v) >= 0;
  if (allInside) {
    const TriangleSetup<N> s = setupTriangle<N>(tri, proj, vp, counters);
    if (!s.empty) emit(s);
    return;
  }
  constexpr int kMax = 8;
  std::array<ViewVertex<N>, kMax> poly, next;
  int count = 3;
  std::copy(tri.begin(), tri.end(), poly.begin());
  for (const glm::dvec4& p : planes) {
    int out = 0;
    for (int i = 0; i < count; ++i) {
      const ViewVertex<N>& a = poly[i];
      const ViewVertex<N>& b = poly[(i + 1) % count];
      const double da = dist(p, a), db = dist(p, b);
      if (da >= 0) next[out++] = a;
      if ((da >= 0) != (db >= 0)) {  // the edge crosses: from its inside corner outwards
        const ViewVertex<N>& in = da >= 0 ? a : b;
        const ViewVertex<N>& ou = da >= 0 ? b : a;
        const double din = da >= 0 ? da : db, dout = da >= 0 ? db : da;
        const double s = din / (din - dout);
        ViewVertex<N> c;
        c.position = in.position + s * (ou.position - in.position);
        for (int k = 0; k < N; ++k)
          c.attributes[k] = in.attributes[k] + s * (ou.attributes[k] - in.attributes[k]);
        next[out++] = c;
      }
    }
    count = out;
    std::swap(poly, next);
    if (count < 3) return;
  }
  for (int i = 1; i + 1 < count; ++i) {
    const TriangleSetup<N> s =
        setupTriangle<N>({poly[0], poly[i], poly[i + 1]}, proj, vp, counters);
    if (!s.empty) emit(s);
  }
}

}  // namespace tessera::raster
