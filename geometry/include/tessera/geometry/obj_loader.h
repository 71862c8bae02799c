// Wavefront OBJ (+ MTL) loading.
#pragma once

#include "tessera/geometry/mesh.h"

#include <string>
#include <vector>

namespace tessera {

// Whether the OBJ's own (MTL) materials will be rendered: a scene that gives the shape a
// material of its own does not need them.
enum class ObjMaterialUse { FromFile, Overridden };

// Loads an OBJ file with tinyobjloader, polygons kept and triangulated here: triangles as they
// are, quads along their shorter diagonal, larger convex polygons (on their best-fit plane) as
// a fan of any size, others by ear clipping up to 10 000 vertices —
// above that an InputError names the file and line. Positions, normals, texture
// coordinates (v flipped to the top-left convention: v' = 1 - v) and vertex colours
// (the `v x y z r g b` extension; kept only when every vertex has one) are read, and vertices
// are deduplicated by their (position, normal, uv) index triple. Materials of the MTL file
// become importedMaterials (Kd -> diffuse, map_Kd -> diffuseMap resolved relative to the OBJ's
// directory, Ke -> emission) with one triangleMaterial entry per triangle (-1 = none).
// Normals are dropped (with a warning) unless every face corner has one.
//
// Throws InputError for a missing/unreadable file, a parse error or invalid data (see
// validateMesh), and for an `mtllib` line none of whose files exists (naming the file, line and
// path looked for) unless `materialUse` is Overridden, when that is only a warning. Other
// non-fatal problems are appended to `warnings`, or printed to stderr when it is null.
// Degenerate triangles are removed.
TriangleMesh loadObj(const std::string& path, std::vector<std::string>* warnings = nullptr,
                     ObjMaterialUse materialUse = ObjMaterialUse::FromFile);

}  // namespace tessera
