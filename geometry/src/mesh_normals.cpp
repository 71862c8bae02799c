#include "tessera/geometry/mesh_normals.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace tessera {
namespace {

// Angle between unit-length-agnostic edge vectors a and b, robust near 0 and pi.
double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace

void computeSmoothNormals(TriangleMesh& m) {
  std::vector<glm::dvec3> sum(m.positions.size(), glm::dvec3(0.0));
  // Accumulate each face's unit normal, weighted by the face's corner angle at each vertex.
  for (const glm::uvec3& tri : m.triangles) {
    const glm::dvec3 p[3] = {glm::dvec3(m.positions[tri.x]), glm::dvec3(m.positions[tri.y]),
                             glm::dvec3(m.positions[tri.z])};
    const glm::dvec3 faceNormal = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(faceNormal);
    if (!(len > 0.0)) continue;  // degenerate triangle: no direction to contribute
    const glm::dvec3 unitNormal = faceNormal / len;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& corner = p[k];
      const double angle = angleBetween(p[(k + 1) % 3] - corner, p[(k + 2) % 3] - corner);
      sum[tri[k]] += unitNormal * angle;
    }
  }
  // Normalise; isolated vertices get an arbitrary but valid unit normal.
  m.normals.resize(m.positions.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    m.normals[i] = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

}  // namespace tessera
