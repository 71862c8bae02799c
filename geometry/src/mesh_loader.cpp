#include "tessera/geometry/mesh_loader.h"

#include "tessera/core/error.h"
#include "tessera/geometry/gltf_loader.h"
#include "tessera/geometry/load_util.h"
#include "tessera/geometry/obj_loader.h"

namespace tessera {

TriangleMesh loadMesh(const std::string& path, std::vector<std::string>* warnings) {
  const std::string ext = geometry_detail::lowerExtension(path);
  if (ext == ".obj") return loadObj(path, warnings);
  if (ext == ".gltf" || ext == ".glb") return loadGltf(path, warnings);
  throw InputError(path + ": unsupported mesh format '" + ext + "' (expected .obj, .gltf or .glb)");
}

}  // namespace tessera
