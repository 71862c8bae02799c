// Vertex normals for meshes that come without them.
#pragma once

#include "tessera/geometry/mesh.h"

namespace tessera {

// Replaces m.normals with angle-weighted averages of the adjacent faces' normals (faces
// oriented by their winding). Only vertices shared through the index buffer are smoothed:
// split vertices keep hard edges. Vertices touched by no usable triangle get +Z.
// Requires in-range indices.
void computeSmoothNormals(TriangleMesh& m);

}  // namespace tessera
