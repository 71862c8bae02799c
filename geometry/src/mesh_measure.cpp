#include "tessera/geometry/mesh_measure.h"

namespace tessera {

MeshBounds meshBounds(const TriangleMesh& m) {
  MeshBounds b;
  for (const glm::uvec3& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      b.lo = glm::min(b.lo, m.positions[tri[k]]);
      b.hi = glm::max(b.hi, m.positions[tri[k]]);
    }
  }
  return b;
}

double surfaceArea(const TriangleMesh& m) {
  double area = 0.0;
  for (const glm::uvec3& tri : m.triangles) {
    const glm::dvec3 p0(m.positions[tri.x]);
    const glm::dvec3 e1 = glm::dvec3(m.positions[tri.y]) - p0;
    const glm::dvec3 e2 = glm::dvec3(m.positions[tri.z]) - p0;
    area += 0.5 * glm::length(glm::cross(e1, e2));
  }
  return area;
}

}  // namespace tessera
