// Loading a mesh file by its extension.
#pragma once

#include "tessera/geometry/mesh.h"

#include <string>
#include <vector>

namespace tessera {

// Dispatches on the (case-insensitive) extension: .obj -> loadObj, .gltf/.glb -> loadGltf.
// Throws InputError naming the file for any other extension (and whatever the loader throws).
TriangleMesh loadMesh(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace tessera
