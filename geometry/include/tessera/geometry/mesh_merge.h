// Concatenating meshes (e.g. the primitives of a glTF scene) into one TriangleMesh.
#pragma once

#include "tessera/geometry/mesh.h"

namespace tessera {

// Appends `src` to `dst`: vertices, triangles (indices offset), imported materials (material
// indices offset; -1 stays -1). Optional attributes present on only one side are completed:
// missing uvs become (0, 0), missing colors white, missing normals are computed with
// computeSmoothNormals. If one side has per-triangle materials and the other not, the other
// side's triangles get -1. Both meshes must have in-range indices.
void appendMesh(TriangleMesh& dst, const TriangleMesh& src);

}  // namespace tessera
