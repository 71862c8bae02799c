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

void transformMesh(TriangleMesh& m, const glm::mat4& objectToWorld) {
  if (!isUsableTransform(objectToWorld)) {
    throw InputError("transformMesh: the object-to-world matrix is singular or not finite");
  }
  // Positions: full affine transform (w = 1).
  for (glm::vec3& p : m.positions) {
    p = glm::vec3(objectToWorld * glm::vec4(p, 1.0f));
  }
  // Normals: inverse transpose of the linear part keeps them perpendicular to the surface
  // and on the same side of it; computed in double, then renormalised.
  const glm::dmat3 normalMatrix =
      glm::transpose(glm::inverse(glm::dmat3(glm::mat3(objectToWorld))));
  for (glm::vec3& n : m.normals) {
    const glm::dvec3 transformed = normalMatrix * glm::dvec3(n);
    const double len = glm::length(transformed);
    n = len > 0.0 ? glm::vec3(transformed / len) : n;
  }
  // Tangents lie in the surface: they take the linear part itself. Mirroring flips the sign of
  // cross(N, T) against the transformed bitangent, so the bitangent sign w flips with it.
  const bool mirrored = linearDeterminant(objectToWorld) < 0.0;
  const glm::dmat3 linear = glm::dmat3(glm::mat3(objectToWorld));
  for (glm::vec4& t : m.tangents) {
    const glm::dvec3 transformed = linear * glm::dvec3(glm::vec3(t));
    const double len = glm::length(transformed);
    const glm::vec3 xyz = len > 0.0 ? glm::vec3(transformed / len) : glm::vec3(t);
    t = glm::vec4(xyz, mirrored ? -t.w : t.w);
  }
  // Mirroring swaps handedness: reverse winding so cross(p1-p0, p2-p0) still points outward.
  if (mirrored) {
    for (glm::uvec3& tri : m.triangles) std::swap(tri.y, tri.z);
  }
}

}  // namespace tessera
