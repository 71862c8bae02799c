// Ray tracing through a HeightField in texture space: linear search + binary refinement
// (Tatarchuk 2006, "Dynamic parallax occlusion mapping with approximate soft shadows"), relief
// mapping's linear + secant search (Policarpo, Oliveira, Comba 2005, with the secant step of
// Risser et al. 2006), and the maximum-MIP quadtree traversal (Tevs, Ihrke, Seidel 2008), all
// over the same piecewise-constant surface (height_field.h), and the self-shadow query.
//
// Everything runs in level-0 texel units along u and v and in height (1 - depth) vertically,
// in double precision, so that cell boundaries of large fields are crossed exactly enough.
// The traversals are templates over the surface they read: one HeightField, or a blend of
// several by per-point weights (height_blend.h); for one field they are the plain texel reads.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "tessera/texturing/height_blend.h"
#include "tessera/texturing/height_field.h"

namespace tessera::tex {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A trace that has not ended after this many steps (a near-horizontal ray over a periodic
// field) ends as a miss.
constexpr int kMaxSteps = 1 << 20;

// The ray in texel units: position (x, y) in texels, z = height = 1 - depth.
struct TexelRay {
  double x0, y0, z0, dx, dy, dz;
  double x(double t) const { return x0 + t * dx; }
  double y(double t) const { return y0 + t * dy; }
  double z(double t) const { return z0 + t * dz; }
};

// One axis of the field folded into the image: the coordinate q in [0, size) and the direction
// dq there (reversed in a mirrored period); `inside` false past the edge of a Clamp or Black
// axis.
struct Folded {
  double q, dq;
  bool inside;
};

Folded fold(double p, double d, int size, WrapMode wrap) {
  const double n = size;
  switch (wrap) {
    case WrapMode::Repeat: {
      const double q = p - n * std::floor(p / n);
      return {q >= n ? 0.0 : q, d, true};
    }
    case WrapMode::Mirror: {
      const double r = p - 2 * n * std::floor(p / (2 * n));
      if (r < n) return {r, d, true};
      return {std::min(2 * n - r, std::nextafter(n, 0.0)), -d, true};
    }
    case WrapMode::Clamp:
    case WrapMode::Black:
      return {p, d, p >= 0 && p < n};
  }
  return {p, d, false};
}

int cellOf(double q, int level, int size) {
  const int texelIndex = std::clamp(static_cast<int>(q), 0, size - 1);
  return texelIndex >> level;
}

// One field: a cell's maximum is its max-MIP texel, a column its level-0 texel.
struct FieldSurface {
  const HeightField& field;
  const HeightField& grid() const { return field; }
  int fetchCost() const { return 1; }
  float cellMax(int level, int x, int y) const { return field.texel(level, x, y); }
  float column(int x, int y, double, double) const { return field.texel(0, x, y); }
  // What the max-MIP traversal reads at a level: one texel, whatever the level.
  float read(int level, int x, int y, double, double) const { return field.texel(level, x, y); }
};

// A blend (height_blend.h): a cell's bound is the largest of the layers' max-MIP texels (1 for
// a layer without a field), a column the weighted sum at its centre; (px, py) is the unwrapped
// texel position the column was found at.
struct BlendSurface {
  const HeightBlend& blend;
  const HeightField& first;  // the grid every field shares
  int fields;                // how many layers have a field
  const HeightField& grid() const { return first; }
  int fetchCost() const { return fields; }
  float cellMax(int level, int x, int y) const {
    float m = 0.0f;
    for (int i = 0; i < blend.count; ++i) {
      const HeightField* f = blend.fields[static_cast<std::size_t>(i)];
      m = std::max(m, f ? f->texel(level, x, y) : 1.0f);
    }
    return m;
  }
  float column(int x, int y, double px, double py) const {
    std::array<float, kMaxHeightLayers> w{};
    blend.weights->weights((std::floor(px) + 0.5) / first.width(),
                           (std::floor(py) + 0.5) / first.height(), w.data());
    float h = 0.0f;
    for (int i = 0; i < blend.count; ++i) {
      const HeightField* f = blend.fields[static_cast<std::size_t>(i)];
      h += w[static_cast<std::size_t>(i)] * (f ? f->texel(0, x, y) : 1.0f);
    }
    return std::clamp(h, 0.0f, 1.0f);
  }
  float read(int level, int x, int y, double px, double py) const {
    return level == 0 ? column(x, y, px, py) : cellMax(level, x, y);
  }
};

// The distance along t from q to the boundary of level-`level` cell `c` the ray leaves through,
// and whether that boundary is also one of the parent cell's (the traversal then ascends).
struct AxisExit {
  double dt;
  bool parentBoundary;
};

AxisExit axisExit(const Folded& f, int c, int level, int size) {
  if (f.dq == 0) return {kInf, false};
  const int lo = c << level;
  const int hi = std::min((c + 1) << level, size);
  const int boundary = f.dq > 0 ? hi : lo;
  const bool parent = boundary % (2 << level) == 0 || boundary == size;
  return {((f.dq > 0 ? hi : lo) - f.q) / f.dq, parent};
}

struct TraceSetup {
  TexelRay ray;
  double tEnd;     // where the ray reaches the floor (view) or the top (shadow)
  double epsilon;  // a nudge in t of 1e-7 texel, to pick the cell a boundary point enters
  bool strict;     // shadow rays hit only strictly below the surface
};

HeightHit finish(const HeightField& field, const TexelRay& ray, double t, HeightOutcome outcome,
                 int fetches) {
  HeightHit hit;
  hit.outcome = outcome;
  hit.t = t;
  hit.u = ray.x(t) / field.width();
  hit.v = ray.y(t) / field.height();
  hit.depth = std::clamp(1.0 - ray.z(t), 0.0, 1.0);
  hit.fetches = fetches;
  return hit;
}

// The level-0 height at the ray's point t (nudged by epsilon), or false past a Clamp or Black
// edge.
template <class Surface>
bool sampleHeight(const Surface& surface, const TraceSetup& s, double t, float& h) {
  const HeightField& field = surface.grid();
  const double px = s.ray.x(t + s.epsilon), py = s.ray.y(t + s.epsilon);
  const Folded fx = fold(px, s.ray.dx, field.width(), field.wrapU());
  const Folded fy = fold(py, s.ray.dy, field.height(), field.wrapV());
  if (!fx.inside || !fy.inside) return false;
  h = surface.column(cellOf(fx.q, 0, field.width()), cellOf(fy.q, 0, field.height()), px, py);
  return true;
}

bool below(const TraceSetup& s, double z, float h) {
  return s.strict ? z < h : z <= h;
}

// Linear search from t = 0 in steps over which the ray changes height by 1 / steps, then
// `refine` binary (or secant) iterations between the last sample above the surface and the
// first below; the hit is reported at the bracket's lower end (a point inside the field).
template <class Surface>
HeightHit linearTrace(const Surface& surface, const TraceSetup& s, const HeightTraceOptions& o) {
  const HeightField& field = surface.grid();
  const int steps = std::max(o.steps, 1);
  const double dt = 1.0 / (steps * std::abs(s.ray.dz));
  int fetches = 0;
  double tAbove = 0, fAbove = 0;
  for (int i = 0; i <= kMaxSteps; ++i) {
    const double t = std::min(i * dt, s.tEnd);
    float h = 0;
    if (!sampleHeight(surface, s, t, h)) {
      return finish(field, s.ray, t, HeightOutcome::SideExit, fetches);
    }
    fetches += surface.fetchCost();
    const double f = s.ray.z(t) - h;
    if (below(s, s.ray.z(t), h) || (!s.strict && t >= s.tEnd)) {
      if (i == 0 || s.strict) return finish(field, s.ray, t, HeightOutcome::Hit, fetches);
      double a = tAbove, fa = fAbove, b = t, fb = f;
      for (int r = 0; r < o.refineSteps; ++r) {
        double m = 0.5 * (a + b);
        if (o.method == HeightTraceMethod::Relief && fa - fb > 0) {
          m = std::clamp(a + (b - a) * fa / (fa - fb), a, b);
        }
        float hm = 0;
        if (!sampleHeight(surface, s, m, hm)) break;
        fetches += surface.fetchCost();
        const double fm = s.ray.z(m) - hm;
        if (below(s, s.ray.z(m), hm)) {
          b = m;
          fb = fm;
        } else {
          a = m;
          fa = fm;
        }
      }
      return finish(field, s.ray, b, HeightOutcome::Hit, fetches);
    }
    if (t >= s.tEnd) break;
    tAbove = t;
    fAbove = f;
  }
  return finish(field, s.ray, s.tEnd, HeightOutcome::Miss, fetches);
}

// The max-MIP traversal: at each step the cell of the current level that the ray is in; if
// the ray stays above that cell's maximum over its whole stretch in the cell, skip to the
// cell's exit (and go up a level if that exit is also the parent cell's boundary), otherwise
// move down to where the ray reaches the maximum and descend a level. At level 0 the
// intersection with the column is exact: its wall at entry, or its top.
template <class Surface>
HeightHit maxMipTrace(const Surface& surface, const TraceSetup& s) {
  const HeightField& field = surface.grid();
  const int top = field.levelCount() - 1;
  const int w = field.width(), hgt = field.height();
  int level = top, fetches = 0;
  double t = 0;
  for (int step = 0; step < kMaxSteps; ++step) {
    const double probe = t + s.epsilon;
    const double px = s.ray.x(probe), py = s.ray.y(probe);
    const Folded fx = fold(px, s.ray.dx, w, field.wrapU());
    const Folded fy = fold(py, s.ray.dy, hgt, field.wrapV());
    if (!fx.inside || !fy.inside) return finish(field, s.ray, t, HeightOutcome::SideExit, fetches);
    const int cx = cellOf(fx.q, level, w), cy = cellOf(fy.q, level, hgt);
    const AxisExit ex = axisExit(fx, cx, level, w), ey = axisExit(fy, cy, level, hgt);
    const bool exitX = ex.dt <= ey.dt;
    const double tOut = std::min(std::max(probe + std::min(ex.dt, ey.dt), t), s.tEnd);
    const float h = surface.read(level, cx, cy, px, py);
    fetches += surface.fetchCost();
    const double zIn = s.ray.z(t);
    const double zOut = (!s.strict && tOut >= s.tEnd) ? 0.0 : s.ray.z(tOut);
    if (!below(s, std::min(zIn, zOut), h)) {
      if (tOut >= s.tEnd) return finish(field, s.ray, s.tEnd, HeightOutcome::Miss, fetches);
      t = tOut;
      if (level < top && (exitX ? ex.parentBoundary : ey.parentBoundary)) ++level;
      continue;
    }
    if (level == 0) {
      if (below(s, zIn, h)) return finish(field, s.ray, t, HeightOutcome::Hit, fetches);
      const double tTop = std::clamp((h - s.ray.z0) / s.ray.dz, t, tOut);
      return finish(field, s.ray, tTop, HeightOutcome::Hit, fetches);
    }
    // No hit before the ray comes down to the cell's maximum.
    if (s.ray.dz < 0 && zIn > h) t = std::clamp((h - s.ray.z0) / s.ray.dz, t, tOut);
    --level;
  }
  return finish(field, s.ray, t, HeightOutcome::Miss, fetches);
}

template <class Surface>
HeightHit trace(const Surface& surface, const TraceSetup& s, const HeightTraceOptions& o) {
  if (o.method == HeightTraceMethod::MaxMip) return maxMipTrace(surface, s);
  return linearTrace(surface, s, o);
}

bool finiteRay(const HeightRay& r) {
  return std::isfinite(r.u) && std::isfinite(r.v) && std::isfinite(r.depth) &&
         std::isfinite(r.du) && std::isfinite(r.dv) && std::isfinite(r.ddepth);
}

TraceSetup setup(const HeightField& field, const HeightRay& r, bool strict) {
  TraceSetup s;
  s.ray = {r.u * field.width(),  r.v * field.height(),  1.0 - std::clamp(r.depth, 0.0, 1.0),
           r.du * field.width(), r.dv * field.height(), -r.ddepth};
  s.tEnd = s.ray.dz < 0 ? s.ray.z0 / -s.ray.dz : (1.0 - s.ray.z0) / s.ray.dz;
  const double lateral = std::max(std::abs(s.ray.dx), std::abs(s.ray.dy));
  s.epsilon = lateral > 0 ? 1e-7 / lateral : 0.0;
  s.strict = strict;
  return s;
}

template <class Surface>
HeightHit traceSurface(const Surface& surface, const HeightRay& ray,
                       const HeightTraceOptions& options) {
  const HeightField& field = surface.grid();
  HeightHit none;
  if (field.levelCount() == 0 || !finiteRay(ray)) return none;
  const TraceSetup s = setup(field, ray, false);
  if (ray.ddepth <= 0) {
    // Not going into the field: a hit only if it starts inside.
    float h = 0;
    if (sampleHeight(surface, s, 0, h) && below(s, s.ray.z0, h)) {
      return finish(field, s.ray, 0, HeightOutcome::Hit, surface.fetchCost());
    }
    return none;
  }
  return trace(surface, s, options);
}

template <class Surface>
HeightShadow surfaceShadow(const Surface& surface, double u, double v, double depth, double du,
                           double dv, double ddepth, const HeightTraceOptions& options) {
  const HeightField& field = surface.grid();
  HeightShadow result;
  HeightRay ray{u, v, depth, du, dv, ddepth};
  if (field.levelCount() == 0 || !finiteRay(ray)) return result;
  if (ddepth >= 0) {
    result.shadowed = true;
    return result;
  }
  // Move the origin 1e-6 texel along the light direction, off the surface it lies on.
  const double lateral = std::max(std::abs(du * field.width()), std::abs(dv * field.height()));
  const double nudge = lateral > 0 ? 1e-6 / lateral : 1e-9 / -ddepth;
  ray.u += du * nudge;
  ray.v += dv * nudge;
  ray.depth = std::clamp(ray.depth + ddepth * nudge, 0.0, 1.0);
  const HeightHit hit = trace(surface, setup(field, ray, true), options);
  result.shadowed = hit.outcome == HeightOutcome::Hit;
  result.fetches = hit.fetches;
  return result;
}

int fieldsOf(const HeightBlend& blend) {
  int n = 0;
  for (int i = 0; i < blend.count; ++i) n += blend.fields[static_cast<std::size_t>(i)] ? 1 : 0;
  return n;
}

const HeightField* firstField(const HeightBlend& blend) {
  for (int i = 0; i < blend.count; ++i)
    if (const HeightField* f = blend.fields[static_cast<std::size_t>(i)]) return f;
  return nullptr;
}

}  // namespace

HeightHit traceHeightField(const HeightField& field, const HeightRay& ray,
                           const HeightTraceOptions& options) {
  return traceSurface(FieldSurface{field}, ray, options);
}

HeightShadow heightFieldShadow(const HeightField& field, double u, double v, double depth,
                               double du, double dv, double ddepth,
                               const HeightTraceOptions& options) {
  return surfaceShadow(FieldSurface{field}, u, v, depth, du, dv, ddepth, options);
}

bool validHeightBlend(const HeightBlend& blend) {
  if (blend.count < 1 || blend.count > kMaxHeightLayers || blend.weights == nullptr) return false;
  const HeightField* first = firstField(blend);
  if (first == nullptr || first->levelCount() == 0) return false;
  for (int i = 0; i < blend.count; ++i) {
    const HeightField* f = blend.fields[static_cast<std::size_t>(i)];
    if (f && (f->width() != first->width() || f->height() != first->height() ||
              f->wrapU() != first->wrapU() || f->wrapV() != first->wrapV()))
      return false;
  }
  return true;
}

HeightHit traceBlendedHeightField(const HeightBlend& blend, const HeightRay& ray,
                                  const HeightTraceOptions& options) {
  if (!validHeightBlend(blend)) return {};
  return traceSurface(BlendSurface{blend, *firstField(blend), fieldsOf(blend)}, ray, options);
}

HeightShadow blendedHeightFieldShadow(const HeightBlend& blend, double u, double v, double depth,
                                      double du, double dv, double ddepth,
                                      const HeightTraceOptions& options) {
  if (!validHeightBlend(blend)) return {};
  return surfaceShadow(BlendSurface{blend, *firstField(blend), fieldsOf(blend)}, u, v, depth, du,
                       dv, ddepth, options);
}

float blendedHeightAt(const HeightBlend& blend, double u, double v) {
  if (!validHeightBlend(blend) || !std::isfinite(u) || !std::isfinite(v)) return 0.0f;
  const HeightField& grid = *firstField(blend);
  const double px = u * grid.width(), py = v * grid.height();
  const Folded fx = fold(px, 0, grid.width(), grid.wrapU());
  const Folded fy = fold(py, 0, grid.height(), grid.wrapV());
  // Past a Clamp edge the edge column, past a Black edge 0 (as HeightField::heightAt).
  if ((!fx.inside && grid.wrapU() == WrapMode::Black) ||
      (!fy.inside && grid.wrapV() == WrapMode::Black))
    return 0.0f;
  const BlendSurface surface{blend, grid, fieldsOf(blend)};
  return surface.column(cellOf(fx.q, 0, grid.width()), cellOf(fy.q, 0, grid.height()), px, py);
}

void blendedGradient(const HeightBlend& blend, double u, double v, float& dhdu, float& dhdv) {
  dhdu = 0.0f;
  dhdv = 0.0f;
  if (!validHeightBlend(blend) || !std::isfinite(u) || !std::isfinite(v)) return;
  const HeightField& grid = *firstField(blend);
  const double x = u * grid.width(), y = v * grid.height();
  const auto at = [&](double px, double py) {  // in texels
    std::array<float, kMaxHeightLayers> w{};
    blend.weights->weights(px / grid.width(), py / grid.height(), w.data());
    double h = 0.0;
    for (int i = 0; i < blend.count; ++i) {
      const HeightField* f = blend.fields[static_cast<std::size_t>(i)];
      h += static_cast<double>(w[static_cast<std::size_t>(i)]) *
           (f ? f->bilinearHeight(px, py) : 1.0);
    }
    return h;
  };
  // Central differences one texel apart, per unit of (u, v), as HeightField::gradient.
  dhdu = static_cast<float>((at(x + 0.5, y) - at(x - 0.5, y)) * grid.width());
  dhdv = static_cast<float>((at(x, y + 0.5) - at(x, y - 0.5)) * grid.height());
}

}  // namespace tessera::tex
