// Simple measurements of a mesh: bounds and area.
#pragma once

#include "tessera/geometry/mesh.h"

#include <glm/glm.hpp>

#include <limits>

namespace tessera {

// Axis-aligned box; empty when lo > hi (the default).
struct MeshBounds {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
  bool empty() const { return lo.x > hi.x; }
};

// Bounds of the vertices referenced by at least one triangle. Requires in-range indices.
MeshBounds meshBounds(const TriangleMesh& m);

// Sum of the triangle areas. Requires in-range indices.
double surfaceArea(const TriangleMesh& m);

}  // namespace tessera
