// Checking meshes before they reach the renderer, and dropping harmless degenerate triangles.
#pragma once

#include "tessera/geometry/mesh.h"

#include <cstddef>
#include <string>

namespace tessera {

// Throws InputError ("<context>: ...") if the mesh cannot be rendered:
//  - no vertices or no triangles;
//  - an optional attribute array (normals, uvs, colors) that is neither empty nor one entry
//    per position, or triangleMaterial that is neither empty nor one entry per triangle;
//  - a non-finite position / normal / uv / color, or a zero-length normal;
//  - a triangle index out of range, or a material index outside importedMaterials (or -1);
//  - every triangle having zero area.
// Individual zero-area triangles among good ones are not errors (see removeDegenerateTriangles).
void validateMesh(const TriangleMesh& m, const std::string& context);

// True if the triangle repeats a vertex index or its area is zero up to float rounding.
// The indices must be in range.
bool isDegenerateTriangle(const TriangleMesh& m, size_t triangle);

// Removes degenerate triangles (and their triangleMaterial entries), keeping the order of the
// rest. Vertices are left in place. Requires in-range indices. Returns how many were removed.
size_t removeDegenerateTriangles(TriangleMesh& m);

// validateMesh followed by removeDegenerateTriangles: what the loaders apply to their output.
void sanitizeMesh(TriangleMesh& m, const std::string& context);

}  // namespace tessera
