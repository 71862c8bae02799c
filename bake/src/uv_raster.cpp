// Texture-space rasterisation (exact top-left rule in fixed point) and the padding rings:
// bake/uv_raster.h.
#include "tessera/bake/uv_raster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "tessera/core/memory_budget.h"

namespace tessera::bake {

namespace {

constexpr int kSubTexelBits = 8;  // UVs snapped to 1/256 of a texel
constexpr std::int64_t kSubTexel = std::int64_t{1} << kSubTexelBits;
constexpr float kMaxUv = 64.0f;

struct FixedPoint {
  std::int64_t x, y;
};

// Twice the signed area of (a, b, p): positive when p is to the left of a -> b. Exact: the
// coordinates are below 2^29 in magnitude, the products below 2^59.
std::int64_t edge(const FixedPoint& a, const FixedPoint& b, const FixedPoint& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Whether a centre exactly on edge a -> b (of a positively oriented triangle) belongs to this
// triangle. The edge b -> a of the neighbour across it gets the opposite answer, so a shared
// edge's centres are covered once.
bool ownsEdge(const FixedPoint& a, const FixedPoint& b) {
  const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
  return dy > 0 || (dy == 0 && dx < 0);
}

bool inside(std::int64_t w, bool owned) {
  return w > 0 || (w == 0 && owned);
}

}  // namespace

bool rasterizeUvTriangle(const glm::vec2& uv0, const glm::vec2& uv1, const glm::vec2& uv2,
                         int resolution,
                         const std::function<void(int x, int y, float b1, float b2)>& covered) {
  const glm::vec2 uv[3] = {uv0, uv1, uv2};
  FixedPoint p[3];
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(uv[i].x) <= kMaxUv && std::abs(uv[i].y) <= kMaxUv)) return false;
    const double scale = static_cast<double>(resolution) * kSubTexel;
    p[i] = {std::llround(uv[i].x * scale), std::llround(uv[i].y * scale)};
  }
  const std::int64_t area = edge(p[0], p[1], p[2]);
  if (area == 0) return true;
  if (area < 0) std::swap(p[1], p[2]);  // orient positively
  // Barycentrics from the unsnapped UVs (in the caller's corner order), in double.
  const glm::dvec2 a(uv0), d1 = glm::dvec2(uv1) - a, d2 = glm::dvec2(uv2) - a;
  const double det = d1.x * d2.y - d1.y * d2.x;
  const double invDet = det != 0.0 ? 1.0 / det : 0.0;
  const bool own0 = ownsEdge(p[1], p[2]), own1 = ownsEdge(p[2], p[0]), own2 = ownsEdge(p[0], p[1]);
  // Texels whose centre (x * 256 + 128) can lie in the triangle's bounding box.
  auto first = [](std::int64_t lo) {
    return static_cast<int>(
        std::max<std::int64_t>(0, (lo - kSubTexel / 2 + kSubTexel - 1) >> kSubTexelBits));
  };
  auto last = [&](std::int64_t hi) {
    return static_cast<int>(
        std::min<std::int64_t>(resolution - 1, (hi - kSubTexel / 2) >> kSubTexelBits));
  };
  const int x0 = first(std::min({p[0].x, p[1].x, p[2].x}));
  const int x1 = last(std::max({p[0].x, p[1].x, p[2].x}));
  const int y0 = first(std::min({p[0].y, p[1].y, p[2].y}));
  const int y1 = last(std::max({p[0].y, p[1].y, p[2].y}));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const FixedPoint c{x * kSubTexel + kSubTexel / 2, y * kSubTexel + kSubTexel / 2};
      const std::int64_t w0 = edge(p[1], p[2], c), w1 = edge(p[2], p[0], c),
                         w2 = edge(p[0], p[1], c);
      if (!inside(w0, own0) || !inside(w1, own1) || !inside(w2, own2)) continue;
      const glm::dvec2 q = glm::dvec2((x + 0.5) / resolution, (y + 0.5) / resolution) - a;
      covered(x, y, static_cast<float>((q.x * d2.y - q.y * d2.x) * invDet),
              static_cast<float>((d1.x * q.y - d1.y * q.x) * invDet));
    }
  }
  return true;
}

UvCoverage rasterizeUvs(const std::vector<glm::vec2>& uvs, const std::vector<glm::uvec3>& triangles,
                        int resolution) {
  UvCoverage c;
  c.resolution = resolution;
  const std::size_t texels = static_cast<std::size_t>(resolution) * resolution;
  requireMemory(texels * (sizeof(int) + sizeof(glm::vec2)), "bake coverage map");
  c.triangle.assign(texels, -1);
  c.barycentrics.assign(texels, glm::vec2(0.0f));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const glm::uvec3& tri = triangles[t];
    const bool drawn = rasterizeUvTriangle(
        uvs[tri.x], uvs[tri.y], uvs[tri.z], resolution, [&](int x, int y, float b1, float b2) {
          const std::size_t i = static_cast<std::size_t>(y) * resolution + x;
          if (c.triangle[i] >= 0) {
            ++c.overlappingTexels;
            return;
          }
          c.triangle[i] = static_cast<int>(t);
          c.barycentrics[i] = {b1, b2};
          ++c.coveredTexels;
        });
    if (!drawn) ++c.skippedTriangles;
  }
  return c;
}

std::vector<int> paddingSources(const UvCoverage& coverage, int rings) {
  const int n = coverage.resolution;
  const std::size_t texels = static_cast<std::size_t>(n) * n;
  requireMemory(3 * texels * sizeof(int), "bake padding map");
  std::vector<int> source(texels, -1);
  std::vector<int> ring(texels, -1);  // 0: covered; k: filled in ring k
  std::vector<int> frontier;
  for (std::size_t i = 0; i < texels; ++i) {
    if (coverage.triangle[i] >= 0) {
      source[i] = static_cast<int>(i);
      ring[i] = 0;
      frontier.push_back(static_cast<int>(i));
    }
  }
  std::vector<int> candidates;
  for (int k = 1; k <= rings && !frontier.empty(); ++k) {
    candidates.clear();
    for (int i : frontier) {
      const int x = i % n, y = i / n;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
          const int j = ny * n + nx;
          if (ring[j] < 0) candidates.push_back(j);
        }
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // Each candidate takes the nearest source among its neighbours of the previous ring
    // (neighbours in a fixed order, the first of equal distances kept), so the result does not
    // depend on the order candidates are visited.
    for (int j : candidates) {
      const int x = j % n, y = j / n;
      long long best = -1;
      int bestSource = -1;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
          const int i = ny * n + nx;
          if (ring[i] != k - 1) continue;
          const int s = source[i];
          const long long sx = s % n - x, sy = s / n - y;
          const long long d2 = sx * sx + sy * sy;
          if (best < 0 || d2 < best) {
            best = d2;
            bestSource = s;
          }
        }
      source[j] = bestSource;
    }
    for (int j : candidates) ring[j] = k;
    frontier.assign(candidates.begin(), candidates.end());
  }
  return source;
}

}  // namespace tessera::bake
