// Splitting OBJ polygons into triangles (polygon_triangulation.h): the quad rule of
// tinyobjloader, a linear convexity test on the best-fit plane with a fan for convex polygons,
// and ear clipping for the others up to a bounded size.
#include "polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tessera::geometry_detail {
namespace {

// Relative tolerance of the convexity test: a corner that dents inwards by less than this
// fraction of the polygon's extent still counts as convex (coordinates written with few digits
// make a fine circle wobble by about that much).
constexpr double kConvexTolerance = 1e-5;

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}

// The corners projected onto the plane through the polygon perpendicular to its Newell normal,
// with axes chosen so that the polygon winds counter-clockwise (positive area).
std::vector<glm::dvec2> projectOntoBestPlane(std::span<const glm::vec3> points) {
  const glm::dvec3 origin(points[0]);
  glm::dvec3 normal(0.0);
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3 a = glm::dvec3(points[i]) - origin;
    const glm::dvec3 b = glm::dvec3(points[(i + 1) % points.size()]) - origin;
    normal +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double length = glm::length(normal);
  // No area at all: any split gives degenerate triangles, which the mesh check drops.
  const glm::dvec3 w =
      length > 0.0 && std::isfinite(length) ? normal / length : glm::dvec3(0, 0, 1);
  const glm::dvec3 helper = std::abs(w.x) > 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, w));
  const glm::dvec3 v = glm::cross(w, u);  // u x v = w
  std::vector<glm::dvec2> projected(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3 p = glm::dvec3(points[i]) - origin;
    projected[i] = glm::dvec2(glm::dot(p, u), glm::dot(p, v));
  }
  return projected;
}

// True if the projected polygon turns left (or straight, within the tolerance) at every corner
// and winds exactly once around: then a fan from any corner covers it without overlap.
bool isConvex(const std::vector<glm::dvec2>& q) {
  glm::dvec2 lo = q[0], hi = q[0];
  for (const glm::dvec2& p : q) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double tolerance = kConvexTolerance * glm::length(hi - lo);
  // Edges of nonzero length, in order (repeated corners contribute none).
  std::vector<glm::dvec2> edges;
  edges.reserve(q.size());
  for (size_t i = 0; i < q.size(); ++i) {
    const glm::dvec2 e = q[(i + 1) % q.size()] - q[i];
    if (e.x != 0.0 || e.y != 0.0) edges.push_back(e);
  }
  if (edges.size() < 3) return true;  // degenerate: fanned, then dropped by the mesh check
  double turning = 0.0;
  for (size_t i = 0; i < edges.size(); ++i) {
    const glm::dvec2& a = edges[i];
    const glm::dvec2& b = edges[(i + 1) % edges.size()];
    const double c = cross2(a, b), d = glm::dot(a, b);
    if (c < 0.0 || (c == 0.0 && d < 0.0)) {
      // A right turn: by more than a right angle (or straight back) it is a dent; else it is
      // one when its corner lies farther than the tolerance from the chord it cuts off.
      if (d < 0.0 || -c / glm::length(a + b) > tolerance) return false;
    }
    turning += std::atan2(c, d);
  }
  return std::abs(turning - 2.0 * std::numbers::pi) < std::numbers::pi;
}

// Ear clipping of a counter-clockwise polygon: repeatedly cuts off a convex corner whose
// triangle contains no reflex corner. When no such corner exists (a self-intersecting
// polygon), the current corner is cut off anyway so the loop always ends.
class EarClipper {
 public:
  explicit EarClipper(const std::vector<glm::dvec2>& q)
      : q_(q), next_(q.size()), prev_(q.size()), reflex_(q.size(), 0) {
    const size_t n = q.size();
    for (size_t i = 0; i < n; ++i) {
      next_[i] = (i + 1) % n;
      prev_[i] = (i + n - 1) % n;
    }
    for (size_t i = 0; i < n; ++i) {
      reflex_[i] = !convexCorner(i);
      if (reflex_[i]) reflexCorners_.push_back(i);
    }
  }

  void run(std::vector<glm::uvec3>& out) {
    size_t remaining = q_.size(), corner = 0, misses = 0;
    while (remaining > 3) {
      if (misses < remaining && !isEar(corner)) {
        corner = next_[corner];
        ++misses;
        continue;
      }
      const size_t before = prev_[corner], after = next_[corner];
      out.emplace_back(before, corner, after);
      next_[before] = after;
      prev_[after] = before;
      --remaining;
      misses = 0;
      // Cutting an ear can only make its neighbours more convex.
      reflex_[before] = reflex_[before] && !convexCorner(before);
      reflex_[after] = reflex_[after] && !convexCorner(after);
      corner = after;
    }
    out.emplace_back(prev_[corner], corner, next_[corner]);
  }

 private:
  bool convexCorner(size_t i) const {
    return cross2(q_[i] - q_[prev_[i]], q_[next_[i]] - q_[i]) > 0.0;
  }

  // A convex corner whose triangle holds no reflex corner (on its edges counts as inside).
  bool isEar(size_t i) const {
    if (reflex_[i]) return false;
    const glm::dvec2 a = q_[prev_[i]], b = q_[i], c = q_[next_[i]];
    for (const size_t r : reflexCorners_) {
      if (!reflex_[r] || r == prev_[i] || r == next_[i]) continue;
      const glm::dvec2 p = q_[r];
      if (p == a || p == b || p == c) continue;
      if (cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 &&
          cross2(a - c, p - c) >= 0.0) {
        return false;
      }
    }
    return true;
  }

  const std::vector<glm::dvec2>& q_;
  std::vector<size_t> next_, prev_;
  std::vector<char> reflex_;
  std::vector<size_t> reflexCorners_;  // every corner reflex at the start (some no longer are)
};

}  // namespace

bool triangulatePolygon(std::span<const glm::vec3> points, std::vector<glm::uvec3>& out) {
  const size_t n = points.size();
  if (n < 3) return true;
  if (n == 3) {
    out.emplace_back(0, 1, 2);
    return true;
  }
  if (n == 4) {
    // Squared diagonals in float, as tinyobjloader computes them.
    const glm::vec3 d02 = points[2] - points[0];
    const glm::vec3 d13 = points[3] - points[1];
    const float sqr02 = d02.x * d02.x + d02.y * d02.y + d02.z * d02.z;
    const float sqr13 = d13.x * d13.x + d13.y * d13.y + d13.z * d13.z;
    if (sqr02 < sqr13) {
      out.emplace_back(0, 1, 2);
      out.emplace_back(0, 2, 3);
    } else {
      out.emplace_back(0, 1, 3);
      out.emplace_back(1, 2, 3);
    }
    return true;
  }
  const std::vector<glm::dvec2> projected = projectOntoBestPlane(points);
  if (isConvex(projected)) {
    for (size_t k = 1; k + 1 < n; ++k) out.emplace_back(0, k, k + 1);
    return true;
  }
  if (n > kMaxEarClippedVertices) return false;
  EarClipper(projected).run(out);
  return true;
}

}  // namespace tessera::geometry_detail
