// Wavefront OBJ (+ MTL) loading.
#pragma once

#include "tessera/geometry/mesh.h"

#include <string>
#include <vector>

namespace tessera {

// Loads an OBJ file with tinyobjloader: polygons are triangulated; positions, normals, texture
// coordinates (v flipped to the top-left convention: v' = 1 - v) and vertex colours
// (the `v x y z r g b` extension; kept only when every vertex has one) are read, and vertices
// are deduplicated by their (position, normal, uv) index triple. Materials of the MTL file
// become importedMaterials (Kd -> diffuse, map_Kd -> diffuseMap resolved relative to the OBJ's
// directory, Ke -> emission) with one triangleMaterial entry per triangle (-1 = none).
// Normals are dropped (with a warning) unless every face corner has one.
//
// Throws InputError for a missing/unreadable file, a parse error or invalid data (see
// validateMesh). Non-fatal problems (e.g. a missing MTL file, which leaves the default
// material) are appended to `warnings`, or printed to stderr when it is null.
// Degenerate triangles are removed.
TriangleMesh loadObj(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace tessera
