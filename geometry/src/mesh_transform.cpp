#include "tessera/geometry/mesh_transform.h"

#include "tessera/core/error.h"

#include <cmath>
#include <utility>

namespace tessera {
namespace {

// Determinant of the linear (upper 3x3) part, in double for robustness.
double linearDeterminant(const glm::mat4& m) {
  return glm::determinant(glm::dmat3(glm::mat3(m)));
}

}  // namespace

bool isUsableTransform(const glm::mat4& objectToWorld) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(objectToWorld[c][r])) return false;
    }
  }
  const double det = linearDeterminant(objectToWorld);
  return std::isfinite(det) && det != 0.0;
}

MeshPlacement::MeshPlacement(const glm::mat4& m)
    : objectToWorld(m),
      normalMatrix(glm::transpose(glm::inverse(glm::dmat3(glm::mat3(m))))),
      mirrored(linearDeterminant(m) < 0.0) {}

void transformMesh(TriangleMesh& m, const glm::mat4& objectToWorld) {
  if (!isUsableTransform(objectToWorld)) {
    throw InputError("transformMesh: the object-to-world matrix is singular or not finite");
  }
  // Positions: full affine transform (w = 1). Normals: inverse transpose of the linear part
  // keeps them perpendicular to the surface and on the same side of it. Tangents: the linear
  // part (see MeshPlacement).
  const MeshPlacement placement(objectToWorld);
  for (glm::vec3& p : m.positions) p = placement.point(p);
  for (glm::vec3& n : m.normals) n = placement.normal(n);
  for (glm::vec4& t : m.tangents) t = placement.tangent(t);
  // Mirroring swaps handedness: reverse winding so cross(p1-p0, p2-p0) still points outward.
  if (placement.mirrored) {
    for (glm::uvec3& tri : m.triangles) std::swap(tri.y, tri.z);
  }
}

}  // namespace tessera
