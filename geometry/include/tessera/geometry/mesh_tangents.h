// Per-vertex tangents for normal mapping, for meshes that come without them (a glTF primitive
// with a normal texture but no TANGENT).
#pragma once

#include "tessera/geometry/mesh.h"

namespace tessera {

// Replaces m.tangents with per-vertex tangents in the MikkTSpace manner (Mikkelsen 2008,
// "Simulation of wrinkled surfaces revisited"): each triangle's dp/du, made orthogonal to the
// vertex normal and normalised, is accumulated into its corners weighted by the corner angle;
// the sum is orthogonalised against the vertex normal again (Gram-Schmidt) and normalised. The
// bitangent sign w is the triangle's UV handedness: +1 when w cross(N, T) points along -dp/dv
// (image up, v = 0 being the top row; the TriangleMesh::tangents convention). A vertex shared
// by triangles of both handednesses (a mirrored-UV seam) is split: the triangles of the
// handedness with fewer corners there get a copy of the vertex (all attributes copied), so
// opposite tangents are never averaged and each triangle's three corners share one sign.
// Conversely, vertices that are the same surface point (same position, normal and sign) but
// were split for their UVs, e.g. a UV sphere's wrap-around seam, share their sums when their
// tangents agree within 45 degrees, so the field stays smooth across such seams (a seam
// between differently rotated UV islands stays one).
// Vertices without a usable tangent (only degenerate-UV triangles around them) get w = 0:
// normal mapping then derives the frame from the triangle. Needs normals and uvs (no-op
// without them) and in-range indices.
void generateTangents(TriangleMesh& m);

}  // namespace tessera
