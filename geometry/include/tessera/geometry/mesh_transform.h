// Placing a mesh in the world.
#pragma once

#include "tessera/geometry/mesh.h"

#include <glm/glm.hpp>

namespace tessera {

// Transforms positions by `objectToWorld` (an affine matrix) and normals by its inverse
// transpose, renormalised. A mirroring matrix (negative determinant) also reverses every
// triangle's winding so the geometric normal keeps agreeing with the shading normals.
// Throws InputError if the matrix is singular or not finite.
void transformMesh(TriangleMesh& m, const glm::mat4& objectToWorld);

// True if `objectToWorld` can be used by transformMesh (finite, invertible upper 3x3).
bool isUsableTransform(const glm::mat4& objectToWorld);

}  // namespace tessera
