// Internal: what the glTF mesh loader (gltf_loader.cpp) shares with the camera and light reader
// (gltf_scene.cpp): parsing a file, the root nodes of its scene, and a node's local transform.
// Not part of the public geometry interface.
#pragma once

#include <tiny_gltf.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <string>
#include <vector>

#include "tessera/core/error.h"

namespace tessera::geometry_detail {

// Parses the file as the mesh loader does (JSON or binary, buffers loaded, images undecoded,
// unsupported required extensions refused). Throws InputError naming the file.
tinygltf::Model parseGltfModel(const std::string& path, std::vector<std::string>* warnings);

// Root nodes to render: the default scene's, else scene 0's, else every parentless node.
std::vector<int> gltfRootNodes(const tinygltf::Model& model, const std::string& path);

// Node's local transform: its matrix (column-major) or translation * rotation * scale.
inline glm::dmat4 localTransform(const tinygltf::Node& node, const std::string& context) {
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) throw InputError(context + ": matrix needs 16 numbers");
    return glm::make_mat4(node.matrix.data());
  }
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) throw InputError(context + ": translation needs 3 numbers");
    m = glm::translate(m, glm::make_vec3(node.translation.data()));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) throw InputError(context + ": rotation needs 4 numbers");
    // glTF stores (x, y, z, w); glm's constructor takes (w, x, y, z).
    const auto& r = node.rotation;
    m *= glm::mat4_cast(glm::normalize(glm::dquat(r[3], r[0], r[1], r[2])));
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) throw InputError(context + ": scale needs 3 numbers");
    m = glm::scale(m, glm::make_vec3(node.scale.data()));
  }
  return m;
}

}  // namespace tessera::geometry_detail
