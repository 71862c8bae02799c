// Per-vertex mean curvature of a triangle mesh, for cavity and curvature masks.
#pragma once

#include <vector>

#include "tessera/geometry/mesh.h"

namespace tessera {

// Signed mean curvature H at every vertex (1 / scene length; a sphere of radius r gives 1/r,
// positive where the surface is convex along its normals, negative in creases). Discrete
// mean-curvature normal of Meyer et al. 2003 ("Discrete Differential-Geometry Operators for
// Triangulated 2-Manifolds"): K_i = 1/(2 A_i) sum_j (cot a_ij + cot b_ij)(p_i - p_j),
// H_i = (K_i . n_i) / 2, with the barycentric area A_i (a third of the incident triangle areas).
// Vertices at the same position are welded first, so meshes with split normals or UV seams
// (e.g. a box with per-face normals) get the curvature of the connected surface.
std::vector<float> meanCurvature(const TriangleMesh& mesh);

}  // namespace tessera
