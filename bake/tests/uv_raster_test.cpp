// UV-space rasterisation and padding (label bake): texels along a shared edge and around a
// shared vertex are covered exactly once, overlapping UVs are counted, and padding fills
// exactly N rings past an island with the nearest covered texel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "tessera/bake/uv_raster.h"

namespace tessera::bake {
namespace {

// How many times each texel of an n x n map is covered by the triangles.
std::vector<int> coverCounts(const std::vector<glm::vec2>& uvs,
                             const std::vector<glm::uvec3>& triangles, int n) {
  std::vector<int> count(static_cast<std::size_t>(n) * n, 0);
  for (const glm::uvec3& t : triangles) {
    rasterizeUvTriangle(uvs[t.x], uvs[t.y], uvs[t.z], n,
                        [&](int x, int y, float, float) { ++count[y * n + x]; });
  }
  return count;
}

TEST(UvRaster, TheUnitSquareSplitAlongItsDiagonalCoversEveryTexelOnce) {
  // The diagonal passes exactly through the centres of texels (i, i): the top-left rule gives
  // each of them to one triangle.
  const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int n : {1, 2, 7, 8, 64}) {
    for (const auto& tris : {std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}},
                             std::vector<glm::uvec3>{{0, 2, 1}, {0, 3, 2}},  // clockwise
                             std::vector<glm::uvec3>{{1, 3, 0}, {1, 2, 3}}}) {
      const std::vector<int> count = coverCounts(uvs, tris, n);
      for (int i = 0; i < n * n; ++i)
        ASSERT_EQ(count[i], 1) << "texel " << i % n << "," << i / n << " of " << n;
    }
  }
}

TEST(UvRaster, ASharedEdgeAtAnyAngleIsCoveredOnce) {
  // A convex quad split along a diagonal, and a fan of triangles around an interior vertex
  // placed exactly on a texel centre.
  const int n = 40;
  const std::vector<glm::vec2> quad = {{0.1f, 0.13f}, {0.85f, 0.2f}, {0.77f, 0.91f}, {0.3f, 0.8f}};
  const std::vector<int> count = coverCounts(quad, {{0, 1, 2}, {0, 2, 3}}, n);
  EXPECT_LE(*std::max_element(count.begin(), count.end()), 1);
  int inside = 0;
  for (int c : count) inside += c;
  EXPECT_GT(inside, n * n / 3);

  const glm::vec2 centre{10.5f / 16.0f, 6.5f / 16.0f};  // a texel centre of a 16 x 16 map
  std::vector<glm::vec2> fan = {centre};
  std::vector<glm::uvec3> tris;
  const int sides = 7;
  for (int k = 0; k < sides; ++k) {
    const float a = 6.2831853f * k / sides;
    fan.push_back(centre + 0.3f * glm::vec2(std::cos(a), std::sin(a)));
    tris.push_back({0u, 1u + k, 1u + (k + 1) % sides});
  }
  const std::vector<int> fanCount = coverCounts(fan, tris, 16);
  EXPECT_EQ(fanCount[6 * 16 + 10], 1) << "the shared vertex's texel";
  EXPECT_LE(*std::max_element(fanCount.begin(), fanCount.end()), 1);
}

TEST(UvRaster, BarycentricsInterpolateTheCornersToTheTexelCentre) {
  const glm::vec2 a{0.05f, 0.1f}, b{0.9f, 0.2f}, c{0.4f, 0.95f};
  const int n = 32;
  int texels = 0;
  rasterizeUvTriangle(a, b, c, n, [&](int x, int y, float b1, float b2) {
    const glm::vec2 p = (1.0f - b1 - b2) * a + b1 * b + b2 * c;
    EXPECT_NEAR(p.x, (x + 0.5f) / n, 1e-5f);
    EXPECT_NEAR(p.y, (y + 0.5f) / n, 1e-5f);
    ++texels;
  });
  EXPECT_GT(texels, 0);
}

TEST(UvRaster, OverlappingUvsAreCountedAndTheFirstTriangleKept) {
  const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const UvCoverage c = rasterizeUvs(uvs, {{0, 1, 2}, {0, 2, 3}, {0, 1, 2}}, 16);
  EXPECT_EQ(c.coveredTexels, 256u);
  int third = 0;  // the texels the repeated triangle covers
  for (int k : coverCounts(uvs, {{0, 1, 2}}, 16)) third += k;
  EXPECT_GT(third, 0);
  EXPECT_EQ(c.overlappingTexels, static_cast<std::uint64_t>(third));
  for (std::size_t i = 0; i < c.triangle.size(); ++i) EXPECT_LT(c.triangle[i], 2);
}

TEST(UvRaster, FarOutUvsAndDegenerateTrianglesAreSkipped) {
  const std::vector<glm::vec2> uvs = {{0, 0}, {1, 0}, {1, 1}, {100, 0}, {0.5f, 0.5f}};
  const UvCoverage c = rasterizeUvs(uvs, {{0, 1, 3}, {0, 4, 2}}, 8);
  EXPECT_EQ(c.skippedTriangles, 1u);
  EXPECT_EQ(c.coveredTexels, 0u);  // the second triangle has no area
}

// Padding of a rectangular island [x0, x1) x [y0, y1): the nearest covered texel of (x, y) is
// its coordinates clamped into the island.
TEST(UvPadding, FillsExactlyNRingsWithTheNearestCoveredTexel) {
  const int n = 48, x0 = 12, x1 = 25, y0 = 3, y1 = 20;
  UvCoverage c;
  c.resolution = n;
  c.triangle.assign(n * n, -1);
  c.barycentrics.assign(n * n, glm::vec2(0.0f));
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) c.triangle[y * n + x] = 0;
  for (int rings : {0, 1, 4}) {
    const std::vector<int> source = paddingSources(c, rings);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const int cx = std::clamp(x, x0, x1 - 1), cy = std::clamp(y, y0, y1 - 1);
        const int distance = std::max(std::abs(x - cx), std::abs(y - cy));  // Chebyshev
        const int s = source[y * n + x];
        if (distance > rings) {
          ASSERT_EQ(s, -1) << x << "," << y << " with " << rings << " rings";
        } else {
          ASSERT_EQ(s, cy * n + cx) << x << "," << y << " with " << rings << " rings";
        }
      }
    }
  }
}

TEST(UvPadding, TwoIslandsEachPadTowardsTheirOwnTexels) {
  const int n = 16;
  UvCoverage c;
  c.resolution = n;
  c.triangle.assign(n * n, -1);
  c.barycentrics.assign(n * n, glm::vec2(0.0f));
  c.triangle[5 * n + 2] = 0;
  c.triangle[5 * n + 9] = 1;
  const std::vector<int> source = paddingSources(c, 3);
  EXPECT_EQ(source[5 * n + 4], 5 * n + 2);
  EXPECT_EQ(source[5 * n + 7], 5 * n + 9);
  EXPECT_EQ(source[5 * n + 13], -1);
}

}  // namespace
}  // namespace tessera::bake
