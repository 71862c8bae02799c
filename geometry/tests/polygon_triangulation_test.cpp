// Unit tests of the OBJ polygon triangulation (polygon_triangulation.h): the quad rule, fans of
// convex polygons of any size, ear clipping of concave ones, the size limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "polygon_triangulation.h"

namespace tessera::geometry_detail {
namespace {

// A polygon in the xz plane, counter-clockwise seen from +y, radius alternating r0, r1.
std::vector<glm::vec3> star(size_t n, float r0, float r1) {
  std::vector<glm::vec3> points;
  for (size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * double(i) / double(n);
    const double r = i % 2 == 0 ? r0 : r1;
    points.emplace_back(float(r * std::cos(a)), 0.0f, float(-r * std::sin(a)));
  }
  return points;
}

// Signed area (seen from +y) of the triangles, and the sum of their absolute areas.
std::pair<double, double> areas(const std::vector<glm::vec3>& p, const std::vector<glm::uvec3>& t) {
  double signedSum = 0.0, absSum = 0.0;
  for (const glm::uvec3& tri : t) {
    const glm::dvec3 a(p[tri.x]), b(p[tri.y]), c(p[tri.z]);
    const double area = 0.5 * glm::cross(b - a, c - a).y;
    signedSum += area;
    absSum += std::abs(area);
  }
  return {signedSum, absSum};
}

TEST(TriangulatePolygon, QuadsSplitAlongTheShorterDiagonal) {
  std::vector<glm::uvec3> out;
  // 0-2 shorter: (0 1 2) (0 2 3).
  const std::vector<glm::vec3> a = {{0, 0, 0}, {2, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  ASSERT_TRUE(triangulatePolygon(a, out));
  EXPECT_EQ(out, (std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}}));
  // Equal diagonals (a square): (0 1 3) (1 2 3), as tinyobjloader splits them.
  out.clear();
  const std::vector<glm::vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  ASSERT_TRUE(triangulatePolygon(square, out));
  EXPECT_EQ(out, (std::vector<glm::uvec3>{{0, 1, 3}, {1, 2, 3}}));
}

TEST(TriangulatePolygon, ConvexPolygonsOfAnySizeAreFanned) {
  const std::vector<glm::vec3> circle = star(200000, 1.0f, 1.0f);
  std::vector<glm::uvec3> out;
  ASSERT_TRUE(triangulatePolygon(circle, out));
  ASSERT_EQ(out.size(), circle.size() - 2);
  EXPECT_EQ(out[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(out.back(), glm::uvec3(0, circle.size() - 2, circle.size() - 1));
}

TEST(TriangulatePolygon, ConcavePolygonsAreEarClippedWithoutOverlap) {
  for (const size_t n : {6u, 10u, 1000u}) {
    const std::vector<glm::vec3> points = star(n, 1.0f, 0.4f);
    std::vector<glm::uvec3> out;
    ASSERT_TRUE(triangulatePolygon(points, out));
    ASSERT_EQ(out.size(), n - 2);
    // No triangle flipped or overlapping: signed area == absolute area == the polygon's (> 0).
    const auto [signedArea, absArea] = areas(points, out);
    EXPECT_GT(signedArea, 0.0);
    EXPECT_NEAR(signedArea, absArea, 1e-9 * absArea) << n;
  }
}

TEST(TriangulatePolygon, LargeConcaveOrSelfOverlappingPolygonsAreRefused) {
  std::vector<glm::uvec3> out;
  EXPECT_FALSE(triangulatePolygon(star(kMaxEarClippedVertices + 2, 1.0f, 0.5f), out));
  // One triangle walked round many times winds more than once: not convex.
  std::vector<glm::vec3> wound;
  for (size_t i = 0; i < 3 * 4000; ++i) {
    wound.push_back(i % 3 == 0   ? glm::vec3(0, 0, 0)
                    : i % 3 == 1 ? glm::vec3(1, 0, 0)
                                 : glm::vec3(0, 0, -1));
  }
  EXPECT_FALSE(triangulatePolygon(wound, out));
  EXPECT_TRUE(out.empty());
  // Up to the limit, concave polygons are clipped.
  EXPECT_TRUE(triangulatePolygon(star(kMaxEarClippedVertices, 1.0f, 0.5f), out));
}

}  // namespace
}  // namespace tessera::geometry_detail
