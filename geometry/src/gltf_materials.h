// Internal: glTF materials and textures to ImportedMaterial (docs/gltf.md). Not part of the
// public geometry interface.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "tessera/geometry/mesh.h"

namespace tessera::geometry_detail {

// Converts every material of the file, in file order (primitives refer to them by index). Embedded
// images keep their encoded bytes, shared by every material using them. Throws InputError for
// references to textures that do not exist; unusable textures are dropped with a warning.
std::vector<ImportedMaterial> convertMaterials(const tinygltf::Model& model,
                                               const std::string& path,
                                               std::vector<std::string>* warnings);

}  // namespace tessera::geometry_detail
