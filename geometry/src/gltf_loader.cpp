// glTF files to one world-space TriangleMesh: parsing (JSON or binary), the node hierarchy and
// its transforms, primitives and their vertex attributes. Materials are in gltf_materials.cpp.
#include "tessera/geometry/gltf_loader.h"

#include "gltf_accessor.h"
#include "gltf_materials.h"
#include "tessera/core/error.h"
#include "tessera/geometry/load_util.h"
#include "tessera/geometry/mesh_merge.h"
#include "tessera/geometry/mesh_transform.h"
#include "tessera/geometry/mesh_validate.h"

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <fstream>
#include <optional>

namespace tessera {
namespace {

using geometry_detail::AccessorData;
using geometry_detail::readAccessor;
using geometry_detail::reportWarnings;

// Image callback: pixels are never decoded here (the texturing library does it). An embedded
// image (a buffer view or a data URI: tinygltf sets `uri` only for external files) keeps its
// encoded bytes in `image`; an external one keeps only its uri.
bool keepImageEncoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->uri.empty() && bytes != nullptr && size > 0) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
  }
  return true;
}

// True if the file starts with the binary glTF magic "glTF".
bool hasBinaryMagic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && std::equal(magic, magic + 4, "glTF");
}

// Trims trailing newlines of a tinygltf message.
std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// Parses the file with tinygltf (buffers loaded, images left undecoded).
tinygltf::Model parseGltf(const std::string& path, std::vector<std::string>* warnings) {
  geometry_detail::requireReadableFile(path, "glTF");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keepImageEncoded, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = hasBinaryMagic(path) ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                       : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  reportWarnings(path, warn, warnings);
  if (!ok) throw InputError(path + ": cannot parse glTF: " + trimmed(err));
  reportWarnings(path, err, warnings);
  // Compressed geometry would decode to garbage without its (absent) decoder.
  for (const std::string& ext : model.extensionsRequired) {
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" ||
        ext == "KHR_meshopt_compression") {
      throw InputError(path + ": requires extension " + ext + ", which is not supported");
    }
  }
  return model;
}

// Node's local transform: its matrix (column-major) or translation * rotation * scale.
glm::dmat4 localTransform(const tinygltf::Node& node, const std::string& context) {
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

// Reads an optional vertex attribute; checks its element width and count.
std::optional<AccessorData> readAttribute(const tinygltf::Model& model,
                                          const tinygltf::Primitive& prim, const char* name,
                                          int minWidth, int maxWidth, size_t vertexCount,
                                          const std::string& context) {
  const auto it = prim.attributes.find(name);
  if (it == prim.attributes.end()) return std::nullopt;
  AccessorData data = readAccessor(model, it->second, context + " " + name);
  if (data.components < minWidth || data.components > maxWidth) {
    throw InputError(context + ": " + name + " has " + std::to_string(data.components) +
                     " components per element");
  }
  if (vertexCount != 0 && data.count != vertexCount) {
    throw InputError(context + ": " + name + " has " + std::to_string(data.count) +
                     " elements but POSITION has " + std::to_string(vertexCount));
  }
  return data;
}

// Copies POSITION, NORMAL, TEXCOORD_0, TEXCOORD_1, COLOR_0 and TANGENT into `mesh` (TANGENT
// only with NORMAL: its w is relative to the vertex normal).
void readVertices(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                  const std::string& context, TriangleMesh& mesh) {
  const AccessorData pos = *readAttribute(model, prim, "POSITION", 3, 3, 0, context);
  const size_t n = pos.count;
  const auto normal = readAttribute(model, prim, "NORMAL", 3, 3, n, context);
  const auto uv = readAttribute(model, prim, "TEXCOORD_0", 2, 2, n, context);
  const auto uv1 = readAttribute(model, prim, "TEXCOORD_1", 2, 2, n, context);
  const auto color = readAttribute(model, prim, "COLOR_0", 3, 4, n, context);
  const auto tangent =
      normal ? readAttribute(model, prim, "TANGENT", 4, 4, n, context) : std::nullopt;
  for (size_t i = 0; i < n; ++i) {
    mesh.positions.emplace_back(pos.at(i, 0), pos.at(i, 1), pos.at(i, 2));
    if (normal) mesh.normals.emplace_back(normal->at(i, 0), normal->at(i, 1), normal->at(i, 2));
    if (uv) mesh.uvs.emplace_back(uv->at(i, 0), uv->at(i, 1));
    if (uv1) mesh.uvs1.emplace_back(uv1->at(i, 0), uv1->at(i, 1));
    if (color) mesh.colors.emplace_back(color->at(i, 0), color->at(i, 1), color->at(i, 2));
    if (tangent) {
      mesh.tangents.emplace_back(tangent->at(i, 0), tangent->at(i, 1), tangent->at(i, 2),
                                 tangent->at(i, 3) < 0.0f ? -1.0f : 1.0f);
    }
  }
}

// The primitive's vertex indices (its index accessor, or 0..n-1), range-checked.
std::vector<uint32_t> readIndices(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                                  size_t vertexCount, const std::string& context) {
  std::vector<uint32_t> indices;
  if (prim.indices < 0) {
    indices.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) indices[i] = static_cast<uint32_t>(i);
    return indices;
  }
  const AccessorData data = readAccessor(model, prim.indices, context + " indices");
  const int type = data.componentType;
  if (data.components != 1 || (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                               type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                               type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    throw InputError(context + ": indices must be scalar unsigned 8/16/32-bit integers");
  }
  indices.reserve(data.count);
  for (size_t i = 0; i < data.count; ++i) {
    const double v = data.values[i];
    if (v >= static_cast<double>(vertexCount)) {
      throw InputError(context + ": index " + std::to_string(i) + " is " +
                       std::to_string(static_cast<uint64_t>(v)) + " but the primitive has " +
                       std::to_string(vertexCount) + " vertices");
    }
    indices.push_back(static_cast<uint32_t>(v));
  }
  return indices;
}

// Turns an index list into triangles according to the primitive mode (spec section 3.7.2.1).
std::vector<glm::uvec3> assembleTriangles(const std::vector<uint32_t>& idx, int mode) {
  std::vector<glm::uvec3> tris;
  const size_t n = idx.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (size_t i = 0; i + 2 < n; i += 3) tris.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // Every other triangle swaps its last two vertices to keep a consistent winding.
    for (size_t i = 0; i + 2 < n; ++i) {
      const size_t odd = i % 2;
      tris.emplace_back(idx[i], idx[i + 1 + odd], idx[i + 2 - odd]);
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (size_t i = 1; i + 1 < n; ++i) tris.emplace_back(idx[i], idx[i + 1], idx[0]);
  }
  return tris;
}

// Converts one primitive (in its mesh's space); nullopt (with a warning) if it is skipped.
std::optional<TriangleMesh> convertPrimitive(const tinygltf::Model& model,
                                             const tinygltf::Primitive& prim,
                                             const std::string& context,
                                             std::vector<std::string>* warnings) {
  const int mode = prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    reportWarnings(context, "mode " + std::to_string(mode) + " is not triangles; skipped",
                   warnings);
    return std::nullopt;
  }
  if (prim.extensions.count("KHR_draco_mesh_compression") != 0) {
    reportWarnings(context, "Draco-compressed primitive is not supported; skipped", warnings);
    return std::nullopt;
  }
  if (prim.attributes.count("POSITION") == 0) {
    reportWarnings(context, "primitive has no POSITION attribute; skipped", warnings);
    return std::nullopt;
  }
  if (prim.material < -1 || prim.material >= static_cast<int>(model.materials.size())) {
    throw InputError(context + ": material " + std::to_string(prim.material) + " does not exist");
  }
  // Vertices, then triangles, all tagged with the primitive's material.
  TriangleMesh mesh;
  readVertices(model, prim, context, mesh);
  mesh.triangles =
      assembleTriangles(readIndices(model, prim, mesh.positions.size(), context), mode);
  mesh.triangleMaterial.assign(mesh.triangles.size(), prim.material);
  return mesh;
}

// Walks the node hierarchy, collecting transformed primitives into one mesh.
class SceneCollector {
 public:
  SceneCollector(const tinygltf::Model& model, const std::string& path,
                 std::vector<std::string>* warnings)
      : model_(model),
        path_(path),
        warnings_(warnings),
        onPath_(model.nodes.size(), 0),
        meshCache_(model.meshes.size()) {}

  // Visits node `index` under the accumulated `parent` transform.
  void visit(int index, const glm::dmat4& parent) {
    if (index < 0 || static_cast<size_t>(index) >= model_.nodes.size()) {
      throw InputError(path_ + ": node " + std::to_string(index) + " does not exist");
    }
    const auto i = static_cast<size_t>(index);
    if (onPath_[i])
      throw InputError(path_ + ": node hierarchy has a cycle through node " +
                       std::to_string(index));
    const tinygltf::Node& node = model_.nodes[i];
    const std::string context = path_ + ": node " + std::to_string(index) +
                                (node.name.empty() ? "" : " '" + node.name + "'");
    const glm::dmat4 world = parent * localTransform(node, context);
    if (node.mesh >= 0) addMeshInstance(node.mesh, world, context);
    // Children inherit this node's transform.
    onPath_[i] = 1;
    for (int child : node.children) visit(child, world);
    onPath_[i] = 0;
  }

  TriangleMesh& result() { return result_; }

 private:
  // Appends every usable primitive of mesh `index`, placed by `world`.
  void addMeshInstance(int index, const glm::dmat4& world, const std::string& context) {
    if (static_cast<size_t>(index) >= model_.meshes.size()) {
      throw InputError(context + ": mesh " + std::to_string(index) + " does not exist");
    }
    const glm::mat4 toWorld(world);
    if (!isUsableTransform(toWorld)) {
      reportWarnings(context, "transform is singular; its mesh is skipped", warnings_);
      return;
    }
    for (TriangleMesh prim : primitivesOf(static_cast<size_t>(index))) {
      transformMesh(prim, toWorld);
      appendMesh(result_, prim);
    }
  }

  // The converted primitives of a mesh, converted once and cached for instancing.
  const std::vector<TriangleMesh>& primitivesOf(size_t index) {
    if (!meshCache_[index]) {
      const tinygltf::Mesh& mesh = model_.meshes[index];
      std::vector<TriangleMesh> prims;
      for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const std::string context = path_ + ": mesh " + std::to_string(index) +
                                    (mesh.name.empty() ? "" : " '" + mesh.name + "'") +
                                    " primitive " + std::to_string(p);
        auto prim = convertPrimitive(model_, mesh.primitives[p], context, warnings_);
        if (prim) prims.push_back(std::move(*prim));
      }
      meshCache_[index] = std::move(prims);
    }
    return *meshCache_[index];
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  std::vector<std::string>* warnings_;
  std::vector<char> onPath_;  // nodes on the current root-to-node path (cycle detection)
  std::vector<std::optional<std::vector<TriangleMesh>>> meshCache_;
  TriangleMesh result_;
};

// Root nodes to render: the default scene's, else scene 0's, else every parentless node.
std::vector<int> rootNodes(const tinygltf::Model& model, const std::string& path) {
  int scene = model.defaultScene;
  if (scene < 0 && !model.scenes.empty()) scene = 0;
  if (scene >= static_cast<int>(model.scenes.size())) {
    throw InputError(path + ": default scene " + std::to_string(scene) + " does not exist");
  }
  if (scene >= 0) return model.scenes[static_cast<size_t>(scene)].nodes;
  std::vector<char> isChild(model.nodes.size(), 0);
  for (const tinygltf::Node& node : model.nodes) {
    for (int c : node.children) {
      if (c >= 0 && static_cast<size_t>(c) < isChild.size()) isChild[static_cast<size_t>(c)] = 1;
    }
  }
  std::vector<int> roots;
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    if (!isChild[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

}  // namespace

TriangleMesh loadGltf(const std::string& path, std::vector<std::string>* warnings) {
  // Parse JSON/GLB and buffers.
  const tinygltf::Model model = parseGltf(path, warnings);

  // Collect every reachable triangle primitive in scene space.
  SceneCollector collector(model, path, warnings);
  for (int root : rootNodes(model, path)) collector.visit(root, glm::dmat4(1.0));
  TriangleMesh mesh = std::move(collector.result());
  if (mesh.triangles.empty()) {
    throw InputError(path + ": the scene contains no triangle primitives");
  }

  // Materials are file-wide: primitives already refer to them by their glTF index.
  mesh.importedMaterials = geometry_detail::convertMaterials(model, path, warnings);

  // Reject unusable data, drop degenerate triangles.
  sanitizeMesh(mesh, path);
  return mesh;
}

}  // namespace tessera
