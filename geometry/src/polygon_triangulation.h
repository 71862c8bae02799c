// Internal: splitting one OBJ polygon into triangles in linear time for the common cases. Used by
// the OBJ loader (obj_loader.cpp), which reads polygons untriangulated.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace tessera::geometry_detail {

// Polygons that are not convex are ear-clipped (quadratic in the vertex count), so only up to
// this many vertices; convex polygons of any size are fanned in linear time.
inline constexpr std::size_t kMaxEarClippedVertices = 10000;

// Appends the triangles of the polygon with corners `points` (in order) to `out`, as triples of
// corner indices (0 .. points.size() - 1), keeping the polygon's winding:
//   3 corners: the triangle itself;
//   4 corners: split along the shorter diagonal (0-2 when strictly shorter than 1-3, computed in
//              float: the split tinyobjloader makes, so existing scenes keep their triangles);
//   more:      projected onto the polygon's best-fit plane (Newell normal); a fan from corner 0
//              if the projection is convex (up to a tolerance of 1e-5 of its size, for rounded
//              coordinates), else ear clipping when at most kMaxEarClippedVertices corners.
// Returns false (nothing appended) for a non-convex polygon with more corners than that.
// A self-intersecting polygon still gets triangles (ear clipping then takes the corner it is at).
bool triangulatePolygon(std::span<const glm::vec3> points, std::vector<glm::uvec3>& out);

}  // namespace tessera::geometry_detail
