// Height fields, rays and the brute-force reference intersection shared by the height-field
// tests and the parallax benchmark: procedural bricks, noise, a single spike, a flat field and
// thin walls; view rays at a given elevation; and dense sampling of a ray.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tessera/texturing/height_field.h"

namespace tessera::tex::testing {

// Bricks of 16 x 8 texels (times `scale`) in running bond, tops at 0.9 with a gentle seeded bump
// per texel, mortar grooves 2 (times `scale`) texels wide at 0.2.
inline std::vector<float> brickHeights(int w, int h, unsigned seed = 7, int scale = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> bump(-0.05f, 0.05f);
  std::vector<float> heights(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int row = y / (8 * scale);
      const int bx = (x + (row % 2) * 8 * scale) % (16 * scale);
      const bool mortar = y % (8 * scale) < 2 * scale || bx < 2 * scale;
      heights[static_cast<std::size_t>(y) * w + x] = mortar ? 0.2f : 0.9f + bump(rng);
    }
  }
  return heights;
}

inline std::vector<float> noiseHeights(int w, int h, unsigned seed = 11) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> heights(static_cast<std::size_t>(w) * h);
  for (float& v : heights) v = u(rng);
  return heights;
}

inline std::vector<float> spikeHeights(int w, int h) {
  std::vector<float> heights(static_cast<std::size_t>(w) * h, 0.0f);
  heights[static_cast<std::size_t>(h / 2) * w + w / 2] = 1.0f;
  return heights;
}

inline std::vector<float> flatHeights(int w, int h) {
  return std::vector<float>(static_cast<std::size_t>(w) * h, 0.5f);
}

// One-texel walls of height 0.95 across the field every 8 texels along both axes, floor 0.
inline std::vector<float> thinWallHeights(int w, int h) {
  std::vector<float> heights(static_cast<std::size_t>(w) * h, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (x % 8 == 3 || y % 8 == 5) heights[static_cast<std::size_t>(y) * w + x] = 0.95f;
  return heights;
}

// A view ray from (u, v, depth 0) at `elevationDeg` above the surface plane and azimuth
// `azimuth` (radians), for a field whose depth range spans `depthScale` in (u, v) units.
inline HeightRay viewRay(double u, double v, double elevationDeg, double azimuth,
                         double depthScale) {
  const double e = elevationDeg * 3.14159265358979323846 / 180.0;
  const double lateral = std::cos(e) / std::sin(e) * depthScale;
  return {u, v, 0.0, lateral * std::cos(azimuth), lateral * std::sin(azimuth), 1.0};
}

// The piecewise-constant height of the field at texel coordinates (x, y) (Repeat or Mirror).
inline float heightAtTexel(const HeightField& f, double x, double y) {
  const auto index = [](double p, int n, WrapMode wrap) {
    long long i = static_cast<long long>(std::floor(p));
    if (wrap == WrapMode::Mirror) {
      i %= 2LL * n;
      if (i < 0) i += 2LL * n;
      return static_cast<int>(i < n ? i : 2LL * n - 1 - i);
    }
    i %= n;
    return static_cast<int>(i < 0 ? i + n : i);
  };
  return f.texel(0, index(x, f.width(), f.wrapU()), index(y, f.height(), f.wrapV()));
}

// The reference first intersection with the piecewise-constant surface `height`(x, y) (texel
// coordinates, unwrapped) of a w x h grid: the ray sampled every 1/64 texel laterally (and every
// 1/4096 of the depth range), then 60 bisections of the first bracket. Returns the ray
// parameter t of the hit, or -1 if none before `tMax` (shadow rays: strictly below, stopping
// at the top). `step` receives the sampling interval in t.
template <class Height>
double referenceHitOf(const Height& height, int w, int h, const HeightRay& r, bool strict,
                      double& step) {
  const double dx = r.du * w, dy = r.dv * h, dz = -r.ddepth;
  const double z0 = 1.0 - r.depth;
  const double tEnd = dz < 0 ? z0 / -dz : (1.0 - z0) / dz;
  const double lateral = std::max(std::abs(dx), std::abs(dy));
  step = std::min(lateral > 0 ? 1.0 / 64.0 / lateral : tEnd, 1.0 / 4096.0 / std::abs(dz));
  const auto inside = [&](double t) {
    const double hh = height(r.u * w + t * dx, r.v * h + t * dy);
    const double z = z0 + t * dz;
    return strict ? z < hh : z <= hh;
  };
  double prev = 0;
  for (double t = 0;; t += step) {
    const double tc = std::min(t, tEnd);
    if (inside(tc)) {
      if (tc == 0) return 0;
      double a = prev, b = tc;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (a + b);
        (inside(m) ? b : a) = m;
      }
      return b;
    }
    if (tc >= tEnd) return strict ? -1 : tEnd;
    prev = tc;
  }
}

// referenceHitOf on one field.
inline double referenceHit(const HeightField& f, const HeightRay& r, bool strict, double& step) {
  return referenceHitOf([&](double x, double y) { return heightAtTexel(f, x, y); }, f.width(),
                        f.height(), r, strict, step);
}

// Whether the ray's point at t + 1e-7 texel lies in the field (strictly below the surface for
// `strict`): a reported hit must be a genuine point of the surface.
template <class Height>
bool insideAtOf(const Height& height, int w, int h, const HeightRay& r, double t, bool strict) {
  const double dx = r.du * w, dy = r.dv * h;
  const double lateral = std::max(std::abs(dx), std::abs(dy));
  const double tn = t + (lateral > 0 ? 1e-7 / lateral : 0.0);
  const double hh = height(r.u * w + tn * dx, r.v * h + tn * dy);
  const double z = 1.0 - r.depth - t * r.ddepth;
  return strict ? z < hh : z <= hh + 1e-12;
}

inline bool insideAt(const HeightField& f, const HeightRay& r, double t, bool strict) {
  return insideAtOf([&](double x, double y) { return heightAtTexel(f, x, y); }, f.width(),
                    f.height(), r, t, strict);
}

// Random view rays at elevations 5..85 degrees over a field whose depth spans 0.1 in (u, v):
// at 5 degrees a ray crosses up to ~73 texels of a 64-texel field.
inline std::vector<HeightRay> randomRays(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<HeightRay> rays;
  for (int i = 0; i < count; ++i) {
    const double u = unit(rng), v = unit(rng);
    const double elevation = 5.0 + 80.0 * unit(rng);
    rays.push_back(viewRay(u, v, elevation, 2 * 3.14159265358979 * unit(rng), 0.1));
  }
  return rays;
}

}  // namespace tessera::tex::testing
