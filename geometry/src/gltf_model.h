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

// Walks the node trees under `roots` depth first, in the order of each node's `children`,
// without recursion (a chain may be any number of nodes deep): `visit(index, parentWorld)` is
// called for every node before its children and returns the node's world transform, which its
// children receive. Throws InputError naming the node for a child that does not exist, a cycle,
// or a node reached twice (glTF nodes form disjoint trees; allowing shared children would also
// let a few nodes stand for exponentially many paths).
template <typename Visit>
void walkNodeTrees(const tinygltf::Model& model, const std::vector<int>& roots,
                   const std::string& path, Visit&& visit) {
  struct Frame {
    size_t node;
    glm::dmat4 world;
    size_t nextChild = 0;
  };
  std::vector<char> onPath(model.nodes.size(), 0), visited(model.nodes.size(), 0);
  std::vector<Frame> stack;
  const auto enter = [&](int index, const glm::dmat4& parent) {
    if (index < 0 || static_cast<size_t>(index) >= model.nodes.size()) {
      throw InputError(path + ": node " + std::to_string(index) + " does not exist");
    }
    const auto i = static_cast<size_t>(index);
    if (onPath[i]) {
      throw InputError(path + ": node hierarchy has a cycle through node " + std::to_string(index));
    }
    if (visited[i]) {
      throw InputError(path + ": node " + std::to_string(index) +
                       " is reached twice (a child of two nodes, or a root listed twice)");
    }
    visited[i] = onPath[i] = 1;
    stack.push_back(Frame{i, visit(i, parent)});
  };
  for (const int root : roots) {
    enter(root, glm::dmat4(1.0));
    while (!stack.empty()) {
      Frame& top = stack.back();
      const std::vector<int>& children = model.nodes[top.node].children;
      if (top.nextChild == children.size()) {
        onPath[top.node] = 0;
        stack.pop_back();
        continue;
      }
      const int child = children[top.nextChild++];
      const glm::dmat4 world = top.world;  // `top` moves when the stack grows
      enter(child, world);
    }
  }
}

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
