// The thesis' traversal (§2.3): a planar triangle walked along its lines of constant depth,
// one division per line and additions along it.
//
// 1/w is linear in screen space, (1/w)(x, y) = a x + b y + c, so its level sets are parallel
// lines perpendicular to the gradient (a, b), with one slope over the whole triangle. They are
// walked as digital lines along their major axis (x when |a| <= |b|, else y): with m the major
// and n the minor pixel index and s = d(minor)/d(major) along the lines (|s| <= 1, held as the
// exact rational P / 2^24), line k is the set of pixels
//     n = k + g(m),   g(m) = round(s (m + 1/2)) = floor((P (2m + 1) + 2^24) / 2^25),
// stepped with Bresenham's integer carry. Every line is the same digital line shifted along the
// minor axis, so pixel (m, n) is on exactly one line, k = n - g(m): the lines partition the
// plane (no gaps, no double visits between neighbours: the "wavy line" problem is solved by
// construction). The pixel's line is the one through its centre's rounded iso-depth
// parameter t = (n + 1/2) - s (m + 1/2), k = ceil(t) - 1.
//
// Coverage is the exact edge-function test of triangle_setup.h, evaluated incrementally along
// the line (three integer additions per pixel), so the pixel set is the scanline traversal's.
// Each line is walked over the major-axis range where its strip of the (m, t) plane meets the
// triangle, widened by one pixel; the division is made at the line's first covered pixel, so
// divisions = lines with a covered pixel = q, and T covered pixels save T - q divisions.
//
// Exactness at pixel centres: a digital line's pixels are up to half a pixel off its true
// iso-depth line, so their 1/w differs from the line's by up to |b| / 2 (relative
// eps = |b| / (2 (1/w))). The line's reciprocal r = 1/(1/w of the line) is refined per pixel by
// Newton's iteration r <- r (2 - (1/w) r) (relative error eps -> eps^2; no division), as many
// steps as the line's worst eps needs for a relative error below 1e-13 (none when 1/w is
// constant along rows or columns, e.g. a triangle parallel to the image plane). A line whose
// depth changes by half its value or more within half a pixel (eps >= 1/2: the far end of
// near-edge-on triangles) cannot be refined safely and takes a division per pixel instead
// (counted as divisions, and in OpCounters::steepLines / steepPixels).
//
// Parallel to the image plane (gradient of 1/w exactly zero): the affine case; any direction
// is a constant-depth line, rows are taken (x-major, s = 0), and the walk is the scanline one
// with one division per row.
//
// Thread-safety: reads the setup, calls the fragment function on the calling thread.
// Allocation: none.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "tessera/raster/fragment.h"
#include "tessera/raster/triangle_setup.h"

namespace tessera::raster {

inline constexpr int kSlopeBits = 24;
inline constexpr std::int64_t kSlopeOne = std::int64_t{1} << kSlopeBits;

// How a triangle's constant-depth lines are laid out (exposed for tests and docs).
struct ConstantDepthPlan {
  bool xMajor = true;    // lines run along x (|a| <= |b|), else along y
  double slope = 0;      // d(minor)/d(major) of the iso-depth lines, exact
  std::int64_t P = 0;    // the digital lines' slope, P / 2^24 (|P| <= 2^24)
  double deviation = 0;  // bound of |1/w(pixel) - 1/w(its line)|: |minor gradient| (1/2 + slop)
};

template <int N>
ConstantDepthPlan planConstantDepth(const TriangleSetup<N>& t) {
  ConstantDepthPlan p;
  const double a = t.invW.dx, b = t.invW.dy;
  p.xMajor = std::abs(a) <= std::abs(b);
  const double gm = p.xMajor ? a : b, gn = p.xMajor ? b : a;
  p.slope = gn != 0 ? std::clamp(-gm / gn, -1.0, 1.0) : 0.0;
  // Lines within half a pixel of a row (or column) over the whole triangle are walked as rows
  // (P = 0, exact spans): floors and walls seen by a level camera, whose slope is zero but for
  // the corners' snapping, and triangles parallel to the image plane.
  const double span = p.xMajor ? t.x1 - t.x0 + 2 : t.y1 - t.y0 + 2;
  p.P =
      std::abs(p.slope) * span <= 0.5 ? 0 : std::llround(p.slope * static_cast<double>(kSlopeOne));
  // A pixel is within 1/2 of its digital line's centre line along the minor axis; the digital
  // slope's rounding adds |P / 2^24 - slope| per pixel of distance from the line's middle.
  const double slopeError = std::abs(static_cast<double>(p.P) / kSlopeOne - p.slope);
  // With P = 0 the digital lines are exact rows (or columns): no half-pixel offset at all.
  p.deviation = std::abs(gn) * ((p.P == 0 ? 0.0 : 0.5) + slopeError * span + 1e-9);
  return p;
}

// Newton steps a line needs: the fewest s with eps^(2^s) <= 1e-13 for eps = deviation / (1/w
// of the line), as thresholds on eps (1e-13^(2^-s), rounded down); -1 when eps >= 1/2 (the line
// takes a division per pixel).
inline int newtonSteps(double deviation, double lineInvW) {
  constexpr double kThreshold[] = {1e-13, 3.16e-7, 5.62e-4, 0.0237, 0.154, 0.392, 0.5};
  if (!(lineInvW > 0)) return -1;
  for (int s = 0; s < 7; ++s)
    if (deviation <= kThreshold[s] * lineInvW) return s < 6 ? s : -1;
  return -1;
}

namespace cd_detail {

// The major-axis extent of the triangle inside the strip lo <= t <= hi of the (m, t) plane.
struct StripEdge {
  double m0, t0, tLo, tHi, dmdt;  // from corner (m0, t0); t range of the edge; dm/dt
  bool flat;                      // t constant along the edge
  double m1;
};

inline bool stripRange(const std::array<StripEdge, 3>& edges, double lo, double hi, double& mMin,
                       double& mMax) {
  mMin = 1e300;
  mMax = -1e300;
  for (const StripEdge& e : edges) {
    if (e.tHi < lo || e.tLo > hi) continue;
    if (e.flat) {
      mMin = std::min({mMin, e.m0, e.m1});
      mMax = std::max({mMax, e.m0, e.m1});
      continue;
    }
    const double ma = e.m0 + (std::max(lo, e.tLo) - e.t0) * e.dmdt;
    const double mb = e.m0 + (std::min(hi, e.tHi) - e.t0) * e.dmdt;
    mMin = std::min({mMin, ma, mb});
    mMax = std::max({mMax, ma, mb});
  }
  return mMin <= mMax;
}

// Lines that are exact rows or columns (P = 0: a level camera's floors and walls, triangles
// parallel to the image plane): each line's covered span is computed exactly from the edge
// functions, as the scanline traversal does, so no pixel outside is visited; then one division
// per line and the additions along it. Kept out of line: inlined beside the sloped walk, its
// loop lost its registers (2.5x slower per texel in bench_raster).
template <bool kOnLine, int N, class Counters, class FragmentFn>
[[gnu::noinline]] void walkAxisLines(const TriangleSetup<N>& t, const ConstantDepthPlan& plan,
                                     Counters& counters, FragmentFn& fragment) {
  const bool xm = plan.xMajor;
  const int m0 = xm ? t.x0 : t.y0, m1 = xm ? t.x1 : t.y1;
  const int n0 = xm ? t.y0 : t.x0, n1 = xm ? t.y1 : t.x1;
  auto planeAt = [xm](const Plane& p, double m, double n) { return xm ? p.at(m, n) : p.at(n, m); };
  const double dInvW = xm ? t.invW.dx : t.invW.dy;
  std::array<double, N> dNum;  // along the row (exact), or along the true line (on-line)
  for (int i = 0; i < N; ++i) {
    const Plane& a = t.attributes[i];
    dNum[i] = (xm ? a.dx : a.dy) + (kOnLine ? (xm ? a.dy : a.dx) * plan.slope : 0.0);
  }
  Fragment<N> f;
  for (int n = n0; n <= n1; ++n) {
    std::int64_t lo = m0, hi = m1;
    coveredSpan(t.edges, xm, n, lo, hi);
    if constexpr (Counters::kEnabled) counters.intOp(9);
    if (lo > hi) continue;
    const int ms = static_cast<int>(lo), me = static_cast<int>(hi);
    const double lineInvW = planeAt(t.invW, 0.5 * (ms + me), n);
    const int steps = kOnLine ? 0 : newtonSteps(plan.deviation, lineInvW);
    double r0 = 0;
    if (steps >= 0) {
      r0 = 1.0 / lineInvW;
      counters.division();
    }
    counters.line();
    double invW = planeAt(t.invW, ms, n);
    std::array<double, N> num;
    for (int i = 0; i < N; ++i) num[i] = planeAt(t.attributes[i], ms, n);
    if constexpr (kOnLine) {  // on the true iso-depth line through the line's middle
      const double nStart = n + plan.slope * (ms - 0.5 * (ms + me));
      for (int i = 0; i < N; ++i) num[i] = planeAt(t.attributes[i], ms, nStart);
      invW = lineInvW;
    }
    for (int m = ms; m <= me; ++m) {
      double r = r0;
      if (kOnLine) {
      } else if (steps < 0) {
        r = 1.0 / invW;
        counters.division();
      } else {
        for (int s = 0; s < steps; ++s) r = r * (2.0 - invW * r);
      }
      f.x = xm ? m : n;
      f.y = xm ? n : m;
      f.invW = invW;
      f.w = r;
      for (int i = 0; i < N; ++i) f.attributes[i] = num[i] * r;
      fragment(static_cast<const Fragment<N>&>(f));
      if constexpr (!kOnLine) invW += dInvW;
      for (int i = 0; i < N; ++i) num[i] += dNum[i];
    }
    if constexpr (Counters::kEnabled) {
      const std::uint64_t written = static_cast<std::uint64_t>(me - ms + 1);
      const std::uint64_t refine = steps > 0 ? static_cast<std::uint64_t>(steps) : 0;
      counters.visited(written);
      counters.pixelsWritten += written;
      counters.add(2 * (N + 1) + 2 + written * (N + 1 + refine));
      counters.mul(2 * (N + 1) + 2 + written * (N + 2 * refine));
      counters.intOp(2 * written);
      if (steps < 0) {
        ++counters.steepLines;
        counters.steepPixels += written;
      }
    }
  }
}

// The sloped constant-depth lines of one triangle: the walk's per-triangle state in (major m,
// minor n) coordinates, and the walk of one line.
template <bool kOnLine, int N>
struct SlopedLines {
  static constexpr std::int64_t kTwoQ = 2 * kSlopeOne;
  const TriangleSetup<N>& t;
  const ConstantDepthPlan& plan;
  bool xm = true;
  int m0 = 0, m1 = 0, n0 = 0, n1 = 0;
  std::int64_t P = 0, low = 0, carryAdd = 0;  // slope P / 2^24; minor step -1/0/1; carry add
  double slopeF = 0;
  std::array<StripEdge, 3> strip{};
  double tMin = 1e300, tMax = -1e300;  // the triangle's range of t = n - slopeF m
  // Edge functions and planes: their steps to (m + 1, n + low [+ 1]); attribute/w steps along
  // the true iso-depth line (on-line sampling).
  std::array<std::int64_t, 3> em{}, en{}, eLow{}, eHigh{};
  double dLow = 0, dHigh = 0;
  std::array<double, N> aLow{}, aHigh{}, aLine{};

  SlopedLines(const TriangleSetup<N>& tri, const ConstantDepthPlan& p) : t(tri), plan(p) {
    xm = plan.xMajor;
    // Everything in (major m, minor n) coordinates.
    m0 = xm ? t.x0 : t.y0;
    m1 = xm ? t.x1 : t.y1;
    n0 = xm ? t.y0 : t.x0;
    n1 = xm ? t.y1 : t.x1;
    auto pm = [this](const Plane& p) { return xm ? p.dx : p.dy; };
    auto pn = [this](const Plane& p) { return xm ? p.dy : p.dx; };
    P = plan.P;
    low = floorDiv(P, kSlopeOne);    // minor step without carry: -1, 0 or 1
    carryAdd = 2 * P - low * kTwoQ;  // in [0, 2Q)
    slopeF = static_cast<double>(P) / kSlopeOne;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const double ma = static_cast<double>(xm ? t.X[i] : t.Y[i]) / kSubPixel;
      const double na = static_cast<double>(xm ? t.Y[i] : t.X[i]) / kSubPixel;
      const double mb = static_cast<double>(xm ? t.X[j] : t.Y[j]) / kSubPixel;
      const double nb = static_cast<double>(xm ? t.Y[j] : t.X[j]) / kSubPixel;
      const double ta = na - slopeF * ma, tb = nb - slopeF * mb;
      strip[i] = {ma, ta, std::min(ta, tb), std::max(ta, tb), 0.0, ta == tb, mb};
      if (ta != tb) strip[i].dmdt = (mb - ma) / (tb - ta);
      tMin = std::min(tMin, ta);
      tMax = std::max(tMax, ta);
    }
    // Edge functions and planes: value at (m, n), and their steps to (m + 1, n + low [+ 1]).
    for (int i = 0; i < 3; ++i) {
      em[i] = xm ? t.edges[i].ax : t.edges[i].ay;
      en[i] = xm ? t.edges[i].ay : t.edges[i].ax;
      eLow[i] = kSubPixel * (em[i] + en[i] * low);
      eHigh[i] = eLow[i] + kSubPixel * en[i];
    }
    dLow = pm(t.invW) + pn(t.invW) * static_cast<double>(low);
    dHigh = dLow + pn(t.invW);
    for (int k = 0; k < N; ++k) {
      aLow[k] = pm(t.attributes[k]) + pn(t.attributes[k]) * static_cast<double>(low);
      aHigh[k] = aLow[k] + pn(t.attributes[k]);
    }
    for (int k = 0; k < N; ++k) aLine[k] = pm(t.attributes[k]) + pn(t.attributes[k]) * plan.slope;
  }

  double planeAt(const Plane& p, double m, double n) const { return xm ? p.at(m, n) : p.at(n, m); }

  // The walk's state at pixel (m, n = k + g(m)).
  struct Cursor {
    int m = 0;
    std::int64_t n = 0, rem = 0;  // rem: Bresenham's remainder of P (2m + 1) + 2^24 by 2^25
    std::array<std::int64_t, 3> e{};
    double invW = 0;
    std::array<double, N> num{};
  };

  [[gnu::always_inline]] Cursor start(std::int64_t k, int m) const {
    Cursor c;
    c.m = m;
    const std::int64_t num0 = P * (2 * static_cast<std::int64_t>(m) + 1) + kSlopeOne;
    const std::int64_t g = floorDiv(num0, kTwoQ);
    c.rem = num0 - g * kTwoQ;
    c.n = k + g;
    const std::int64_t mc = m * kSubPixel + kSubPixel / 2, nc = c.n * kSubPixel + kSubPixel / 2;
    for (int i = 0; i < 3; ++i) c.e[i] = em[i] * mc + en[i] * nc + t.edges[i].c;
    c.invW = planeAt(t.invW, m, static_cast<double>(c.n));
    for (int i = 0; i < N; ++i) c.num[i] = planeAt(t.attributes[i], m, static_cast<double>(c.n));
    return c;
  }

  [[gnu::always_inline]] bool covered(const Cursor& c) const {
    return (c.e[0] | c.e[1] | c.e[2]) >= 0 && c.n >= n0 && c.n <= n1;
  }

  // One pixel along the major axis; the minor axis by Bresenham's carry.
  [[gnu::always_inline]] void step(Cursor& c) const {
    ++c.m;
    c.rem += carryAdd;
    const bool carry = c.rem >= kTwoQ;
    c.rem -= carry ? kTwoQ : 0;
    c.n += low + (carry ? 1 : 0);
    for (int i = 0; i < 3; ++i) c.e[i] += carry ? eHigh[i] : eLow[i];
    if constexpr (kOnLine) {
      for (int i = 0; i < N; ++i) c.num[i] += aLine[i];
    } else {
      c.invW += carry ? dHigh : dLow;
      for (int i = 0; i < N; ++i) c.num[i] += carry ? aHigh[i] : aLow[i];
    }
  }

  // Line k: from its strip's range, the first covered pixel, the division, the rest.
  template <class Counters, class FragmentFn>
  // Always inlined into the triangle's loop, where this object is a local: its fields stay in
  // registers across the fragment function's stores.
  [[gnu::always_inline]] void walk(std::int64_t k, Counters& counters, FragmentFn& fragment) const {
    Fragment<N> f;
    double mLo, mHi;
    if constexpr (Counters::kEnabled) {
      counters.add(12);
      counters.mul(6);
    }
    if (!cd_detail::stripRange(strip, static_cast<double>(k) - 1e-7,
                               static_cast<double>(k) + 1 + 1e-7, mLo, mHi))
      return;
    const int ms = std::max<int>(m0, static_cast<int>(std::ceil(mLo - 0.5)) - 1);
    const int me = std::min<int>(m1, static_cast<int>(std::floor(mHi - 0.5)) + 1);
    if (ms > me) return;
    Cursor c = start(k, ms);
    int& m = c.m;
    const std::int64_t& n = c.n;
    double& invW = c.invW;
    std::array<double, N>& num = c.num;
    if constexpr (Counters::kEnabled) {
      counters.add(2 * (N + 1));
      counters.mul(2 * (N + 1));
      counters.intOp(12);
    }
    auto covered = [&] { return this->covered(c); };
    auto step = [&] { this->step(c); };
    std::uint64_t visited = 0, written = 0;
    while (m <= me && !covered()) {
      step();
      ++visited;
    }
    if (m > me) {
      if constexpr (Counters::kEnabled) {
        counters.visited(visited);
        counters.add(visited * (N + 1));
        counters.intOp(visited * 9);
      }
      return;
    }
    // The line's own 1/w, at the middle of its walk, and the one division of the line.
    const double mMid = 0.5 * (ms + me + 1);
    const double nMid = static_cast<double>(k) + 0.5 + slopeF * mMid;
    const double lineInvW = planeAt(t.invW, mMid - 0.5, nMid - 0.5);
    const int steps = kOnLine ? 0 : newtonSteps(plan.deviation, lineInvW);
    double r0 = 0;
    if constexpr (kOnLine) {
      // The true iso-depth line through (m + 1/2, k + 1/2 + slope (m + 1/2)): 1/w constant.
      const double nLine = static_cast<double>(k) + plan.slope * (m + 0.5);
      invW = std::max(planeAt(t.invW, m, nLine), t.minInvW * 0.5);
      for (int i = 0; i < N; ++i) num[i] = planeAt(t.attributes[i], m, nLine);
      r0 = 1.0 / invW;
      counters.division();
    } else if (steps >= 0) {
      r0 = 1.0 / lineInvW;
      counters.division();
    }
    counters.line();
    for (; m <= me; step()) {
      ++visited;
      if (!covered()) continue;
      ++written;
      double r;
      if (kOnLine) {
        r = r0;
      } else if (steps < 0) {
        r = 1.0 / invW;
        counters.division();
      } else {
        r = r0;
        for (int s = 0; s < steps; ++s) r = r * (2.0 - invW * r);
      }
      f.x = static_cast<int>(xm ? m : n);
      f.y = static_cast<int>(xm ? n : m);
      f.invW = invW;
      f.w = r;
      for (int i = 0; i < N; ++i) f.attributes[i] = num[i] * r;
      fragment(static_cast<const Fragment<N>&>(f));
    }
    if constexpr (Counters::kEnabled) {
      counters.visited(visited);
      counters.pixelsWritten += written;
      const std::uint64_t refine = steps > 0 ? static_cast<std::uint64_t>(steps) : 0;
      counters.add(visited * (kOnLine ? N : N + 1) + written * refine + 3);
      counters.mul(written * (N + 2 * refine) + 3);
      if (steps < 0) {
        ++counters.steepLines;
        counters.steepPixels += written;
      }
      counters.intOp(visited * 9);
    }
  }
};

}  // namespace cd_detail

// Where a line's pixels are sampled.
//   PixelCentres  each pixel at its centre, exactly (the line's reciprocal refined per pixel);
//   OnLine        the thesis' form: each pixel at the point of the line's true iso-depth line
//                 nearest its centre along the minor axis (at most half a pixel away), where
//                 1/w is the line's constant: one division per line, one addition per
//                 attribute and one multiplication per attribute per pixel, no refinement. The
//                 fragment's invW and w are the line's (the depth test is then half a pixel
//                 off too). Coverage is the same exact test.
enum class LineSampling { PixelCentres, OnLine };

// Calls fragment(const Fragment<N>&) for every covered pixel of t, line by line.
template <LineSampling kSampling = LineSampling::PixelCentres, int N, class Counters,
          class FragmentFn>
void rasterizeConstantDepth(const TriangleSetup<N>& t, Counters& counters, FragmentFn&& fragment) {
  constexpr bool kOnLine = kSampling == LineSampling::OnLine;
  if (t.empty) return;
  const ConstantDepthPlan plan = planConstantDepth(t);
  if constexpr (Counters::kEnabled) counters.mul(7);
  if (plan.P == 0) {
    cd_detail::walkAxisLines<kOnLine>(t, plan, counters, fragment);
    return;
  }
  const cd_detail::SlopedLines<kOnLine, N> lines(t, plan);
  counters.setupDivision(3);
  const auto kFirst = static_cast<std::int64_t>(std::floor(lines.tMin)) - 1;
  const auto kLast = static_cast<std::int64_t>(std::ceil(lines.tMax));
  for (std::int64_t k = kFirst; k <= kLast; ++k) lines.walk(k, counters, fragment);
}

}  // namespace tessera::raster
