// Placing a mesh in the world: a whole mesh at once, or vertex by vertex (instances).
#pragma once

#include "tessera/geometry/mesh.h"

#include <glm/glm.hpp>

namespace tessera {

// An object-to-world transform prepared for placing single points, normals and tangents with
// exactly the arithmetic transformMesh applies to a whole mesh, so a mesh read through a
// placement (an instance) gives the same numbers as a transformed copy of it.
//   objectToWorld  the affine matrix (must be usable: see isUsableTransform)
//   normalMatrix   inverse transpose of its linear part, in double
//   mirrored       negative determinant: transformMesh reverses the triangles' winding
struct MeshPlacement {
  glm::mat4 objectToWorld{1.0f};
  glm::dmat3 normalMatrix{1.0};
  bool mirrored = false;

  MeshPlacement() = default;
  explicit MeshPlacement(const glm::mat4& objectToWorld);

  glm::vec3 point(const glm::vec3& p) const {
    return glm::vec3(objectToWorld * glm::vec4(p, 1.0f));
  }
  // Inverse transpose, renormalised in double (a zero result keeps the input).
  glm::vec3 normal(const glm::vec3& n) const {
    const glm::dvec3 transformed = normalMatrix * glm::dvec3(n);
    const double len = glm::length(transformed);
    return len > 0.0 ? glm::vec3(transformed / len) : n;
  }
  // Tangents lie in the surface: the linear part itself, renormalised; mirroring flips the
  // bitangent sign w.
  glm::vec4 tangent(const glm::vec4& t) const {
    const glm::dvec3 transformed = glm::dmat3(glm::mat3(objectToWorld)) * glm::dvec3(glm::vec3(t));
    const double len = glm::length(transformed);
    const glm::vec3 xyz = len > 0.0 ? glm::vec3(transformed / len) : glm::vec3(t);
    return glm::vec4(xyz, mirrored ? -t.w : t.w);
  }
};

// Transforms positions by `objectToWorld` (an affine matrix) and normals by its inverse
// transpose, renormalised. A mirroring matrix (negative determinant) also reverses every
// triangle's winding so the geometric normal keeps agreeing with the shading normals.
// Throws InputError if the matrix is singular or not finite.
void transformMesh(TriangleMesh& m, const glm::mat4& objectToWorld);

// True if `objectToWorld` can be used by transformMesh (finite, invertible upper 3x3).
bool isUsableTransform(const glm::mat4& objectToWorld);

}  // namespace tessera
