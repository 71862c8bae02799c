// The files a scene's image depends on besides the scene file itself: what the SceneDesc names
// and what its mesh files pull in. Used to key caches of rendered images (compare-filters'
// reference) so that editing a texture or mesh invalidates them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

// Every file the image of `desc` can depend on, as the loaders open them (same path
// resolution), sorted and without duplicates:
//  - image textures, mesh files (triangle meshes and subdivision control meshes), the
//    environment map and the glTF file of a glTF camera named by the SceneDesc;
//  - for OBJ files: the `mtllib` libraries (beside the OBJ, as tinyobjloader looks them up) and
//    every texture map those libraries name (resolved against the OBJ, as the OBJ loader does);
//  - for glTF (.gltf and .glb): the external buffers and images (data URIs are inside the file).
// Conservative: a map the renderer does not use is listed too. Never throws; files that do not
// exist or cannot be parsed are listed as they are named (parsing errors are the loaders' to
// report when the scene is built).
std::vector<std::string> sceneInputFiles(const SceneDesc& desc);

// What a cache key records about one input file.
struct InputFileStamp {
  std::string path;
  bool exists = false;            // a readable regular file
  std::uintmax_t size = 0;        // bytes
  std::uint64_t contentHash = 0;  // fnv1a() of the whole content
};

// Reads and hashes the file (not found, not a regular file or unreadable: exists = false).
InputFileStamp stampInputFile(const std::string& path);

}  // namespace tessera
