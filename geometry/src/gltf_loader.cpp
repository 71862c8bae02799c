// glTF files to one world-space TriangleMesh, or to prototypes and their instances: parsing
// (JSON or binary), the node hierarchy and its transforms, primitives and their vertex
// attributes. Materials are in gltf_materials.cpp.
#include "tessera/geometry/gltf_loader.h"

#include "gltf_accessor.h"
#include "gltf_materials.h"
#include "gltf_model.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/geometry/load_util.h"
#include "tessera/geometry/mesh_merge.h"
#include "tessera/geometry/mesh_tangents.h"
#include "tessera/geometry/mesh_transform.h"
#include "tessera/geometry/mesh_validate.h"

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <fstream>
#include <limits>
#include <optional>

namespace tessera {
namespace {

using geometry_detail::AccessorData;
using geometry_detail::localTransform;
using geometry_detail::positionsAllZero;
using geometry_detail::PrimitiveCost;
using geometry_detail::primitiveCost;
using geometry_detail::readAttribute;
using geometry_detail::readIndices;
using geometry_detail::reportWarnings;

// Image callback: pixels are never decoded here (the texturing library does it). An embedded
// image (a buffer view or a data URI: tinygltf sets `uri` only for external files) keeps its
// encoded bytes in `image`; an external one keeps only its uri. `model` is the model being
// parsed: tinygltf hands over a buffer view's bytes without checking that the view lies inside
// its buffer, so that is checked here before a byte is read.
bool keepImageEncoded(tinygltf::Image* image, const int index, std::string* error, std::string*,
                      int, int, const unsigned char* bytes, int size, void* model) {
  if (image->uri.empty() && image->bufferView >= 0) {
    const auto& m = *static_cast<const tinygltf::Model*>(model);
    const tinygltf::BufferView& view = m.bufferViews[static_cast<size_t>(image->bufferView)];
    const size_t available = m.buffers[static_cast<size_t>(view.buffer)].data.size();
    if (view.byteOffset > available || view.byteLength > available - view.byteOffset ||
        view.byteLength > static_cast<size_t>(std::numeric_limits<int>::max())) {
      if (error) {
        *error += "images[" + std::to_string(index) + "]: bufferViews[" +
                  std::to_string(image->bufferView) + "] (bytes " +
                  std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                  ") extends past the end of buffers[" + std::to_string(view.buffer) +
                  "], which has " + std::to_string(available) + " bytes\n";
      }
      return false;
    }
  }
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

// The glTF extensions Tessera honours: the one list, consulted for `extensionsUsed` (others
// are warned about, once per file each) and `extensionsRequired` (others refuse the file).
// Whoever implements an extension adds its name here.
constexpr const char* kSupportedExtensions[] = {
    "KHR_materials_emissive_strength",
    "KHR_materials_transmission",
    "KHR_materials_ior",
    "KHR_materials_volume",
    "KHR_materials_specular",
    "KHR_materials_clearcoat",
    "KHR_texture_transform",  // every textureInfo (gltf_materials.cpp)
    "KHR_lights_punctual",    // read by loadGltfSceneParts (gltf_scene.cpp)
};

bool isSupportedExtension(const std::string& name) {
  return std::any_of(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                     [&](const char* supported) { return name == supported; });
}

// Refuses a file that requires an extension Tessera cannot honour; warns once per file for each
// extension it uses but Tessera ignores.
void checkExtensions(const tinygltf::Model& model, const std::string& path,
                     std::vector<std::string>* warnings) {
  for (const std::string& ext : model.extensionsRequired) {
    if (!isSupportedExtension(ext)) {
      throw InputError(path + ": extensionsRequired: requires extension " + ext +
                       ", which is not supported");
    }
  }
  std::vector<std::string> warned;
  for (const std::string& ext : model.extensionsUsed) {
    if (isSupportedExtension(ext) || std::find(warned.begin(), warned.end(), ext) != warned.end())
      continue;
    warned.push_back(ext);
    reportWarnings(path, "extension " + ext + " is not supported; the file is rendered without it",
                   warnings);
  }
}

// Parses the file with tinygltf (buffers loaded, images left undecoded).
tinygltf::Model parseGltf(const std::string& path, std::vector<std::string>* warnings) {
  geometry_detail::requireReadableFile(path, "glTF");
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  loader.SetImageLoader(&keepImageEncoded, &model);
  std::string err, warn;
  const bool ok = hasBinaryMagic(path) ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                       : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  reportWarnings(path, warn, warnings);
  if (!ok) throw InputError(path + ": cannot parse glTF: " + trimmed(err));
  reportWarnings(path, err, warnings);
  // A required extension Tessera does not support (compressed geometry, which would decode to
  // garbage without its decoder, among them) refuses the file; used ones are warned about.
  checkExtensions(model, path, warnings);
  return model;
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
  if (positionsAllZero(model, prim)) {
    throw InputError(context + ": POSITION (accessors[" +
                     std::to_string(prim.attributes.at("POSITION")) +
                     "]) has no buffer view and no sparse values: every vertex is at the origin");
  }
  // Vertices, then triangles, all tagged with the primitive's material.
  TriangleMesh mesh;
  readVertices(model, prim, context, mesh);
  mesh.triangles =
      assembleTriangles(readIndices(model, prim, mesh.positions.size(), context), mode);
  mesh.triangleMaterial.assign(mesh.triangles.size(), prim.material);
  // A normal-mapped primitive without TANGENT: per-vertex tangents, as the specification asks
  // (MikkTSpace-style, from the normals and TEXCOORD_0).
  if (mesh.tangents.empty() && prim.material >= 0 &&
      model.materials[static_cast<size_t>(prim.material)].normalTexture.index >= 0) {
    generateTangents(mesh);
  }
  return mesh;
}

// Walks the node hierarchy, recording every placed mesh (its primitives converted once, cached
// for instancing) with its scene-space transform; then flattens them into one mesh, or keeps
// the meshes several nodes place as prototypes with their instances.
class SceneCollector {
 public:
  // A mesh placed by a node: glTF mesh index and its node's accumulated transform.
  struct PlacedMesh {
    size_t mesh = 0;
    glm::mat4 toWorld{1.0f};
  };

  SceneCollector(const tinygltf::Model& model, const std::string& path,
                 std::vector<std::string>* warnings)
      : model_(model), path_(path), warnings_(warnings), meshCache_(model.meshes.size()) {}

  // Visits every node under `roots`, in order (gltf_model.h walkNodeTrees).
  void visitTrees(const std::vector<int>& roots) {
    geometry_detail::walkNodeTrees(model_, roots, path_, [&](size_t i, const glm::dmat4& parent) {
      const tinygltf::Node& node = model_.nodes[i];
      const std::string context =
          path_ + ": node " + std::to_string(i) + (node.name.empty() ? "" : " '" + node.name + "'");
      const glm::dmat4 world = parent * localTransform(node, context);
      if (node.mesh >= 0) addMeshInstance(node.mesh, world, context);
      return world;  // children inherit this node's transform
    });
  }

  // Every placement of the meshes `flatten` selects (all when empty), primitive by primitive,
  // in node order, transformed to scene space and appended into one mesh.
  TriangleMesh flatten(const std::vector<char>& flatten = {}) const {
    TriangleMesh result;
    for (const PlacedMesh& placed : placed_) {
      if (!flatten.empty() && !flatten[placed.mesh]) continue;
      for (TriangleMesh prim : *meshCache_[placed.mesh]) {
        transformMesh(prim, placed.toWorld);
        appendMesh(result, prim);
      }
    }
    return result;
  }

  // How many nodes place each mesh (with a usable transform).
  std::vector<size_t> placementCounts() const {
    std::vector<size_t> counts(model_.meshes.size(), 0);
    for (const PlacedMesh& placed : placed_) ++counts[placed.mesh];
    return counts;
  }

  // Mesh `index`'s primitives merged in its own space (it must have been placed).
  TriangleMesh objectSpaceMesh(size_t index) const {
    TriangleMesh result;
    for (const TriangleMesh& prim : *meshCache_[index]) appendMesh(result, prim);
    return result;
  }

  const std::vector<PlacedMesh>& placements() const { return placed_; }

 private:
  // Records mesh `index` placed by `world` (converting its primitives on first use).
  void addMeshInstance(int index, const glm::dmat4& world, const std::string& context) {
    if (static_cast<size_t>(index) >= model_.meshes.size()) {
      throw InputError(context + ": mesh " + std::to_string(index) + " does not exist");
    }
    const glm::mat4 toWorld(world);
    if (!isUsableTransform(toWorld)) {
      reportWarnings(context, "transform is singular; its mesh is skipped", warnings_);
      return;
    }
    primitivesOf(static_cast<size_t>(index));
    placed_.push_back(PlacedMesh{static_cast<size_t>(index), toWorld});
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
        // What it will take, counting what the converted primitives already hold.
        const tinygltf::Primitive& source = mesh.primitives[p];
        PrimitiveCost cost;
        if (source.attributes.count("POSITION") != 0 && !positionsAllZero(model_, source)) {
          cost = primitiveCost(model_, source);
          requireMemory(addBytes(held_, addBytes(cost.transient, cost.kept)),
                        context + " (with the primitives before it)");
        }
        auto prim = convertPrimitive(model_, source, context, warnings_);
        held_ = addBytes(held_, cost.kept);
        if (prim) prims.push_back(std::move(*prim));
      }
      meshCache_[index] = std::move(prims);
    }
    return *meshCache_[index];
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  std::vector<std::string>* warnings_;
  std::vector<std::optional<std::vector<TriangleMesh>>> meshCache_;
  std::vector<PlacedMesh> placed_;  // in node order
  uint64_t held_ = 0;               // estimated bytes of the primitives converted so far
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
  collector.visitTrees(rootNodes(model, path));
  TriangleMesh mesh = collector.flatten();
  if (mesh.triangles.empty()) {
    throw InputError(path + ": the scene contains no triangle primitives");
  }

  // Materials are file-wide: primitives already refer to them by their glTF index.
  mesh.importedMaterials = geometry_detail::convertMaterials(model, path, warnings);

  // Reject unusable data, drop degenerate triangles.
  sanitizeMesh(mesh, path);
  return mesh;
}

namespace geometry_detail {

tinygltf::Model parseGltfModel(const std::string& path, std::vector<std::string>* warnings) {
  return parseGltf(path, warnings);
}

std::vector<int> gltfRootNodes(const tinygltf::Model& model, const std::string& path) {
  return rootNodes(model, path);
}

}  // namespace geometry_detail

InstancedGltf loadGltfInstanced(const std::string& path, std::vector<std::string>* warnings) {
  const tinygltf::Model model = parseGltf(path, warnings);
  SceneCollector collector(model, path, warnings);
  collector.visitTrees(rootNodes(model, path));

  // Meshes placed by two nodes or more become prototypes (glTF mesh order), the rest is flat.
  const std::vector<size_t> counts = collector.placementCounts();
  std::vector<char> flat(counts.size(), 1);
  std::vector<int> prototypeOf(counts.size(), -1);
  InstancedGltf out;
  std::size_t triangles = 0;
  for (size_t m = 0; m < counts.size(); ++m) {
    if (counts[m] < 2) continue;
    TriangleMesh prototype = collector.objectSpaceMesh(m);
    if (prototype.triangles.empty()) continue;
    triangles += prototype.triangles.size();
    flat[m] = 0;
    prototypeOf[m] = static_cast<int>(out.prototypes.size());
    out.prototypes.push_back(std::move(prototype));
  }
  out.flat = collector.flatten(flat);
  triangles += out.flat.triangles.size();
  if (triangles == 0) throw InputError(path + ": the scene contains no triangle primitives");
  for (const SceneCollector::PlacedMesh& placed : collector.placements()) {
    const int p = prototypeOf[placed.mesh];
    if (p >= 0) out.instances.push_back(GltfInstance{static_cast<size_t>(p), placed.toWorld});
  }
  out.materials = geometry_detail::convertMaterials(model, path, warnings);

  // As loadGltf: unusable data is an error, degenerate triangles go; a part whose triangles
  // all have zero area is dropped (an error only when nothing is left).
  const auto hasArea = [](const TriangleMesh& m) {
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      if (!isDegenerateTriangle(m, t)) return true;
    }
    return false;
  };
  bool any = false;
  std::vector<int> kept(out.prototypes.size(), -1);
  std::vector<TriangleMesh> prototypes;
  for (size_t p = 0; p < out.prototypes.size(); ++p) {
    TriangleMesh& m = out.prototypes[p];
    m.importedMaterials = out.materials;  // for validation of the material indices
    if (!hasArea(m)) continue;
    sanitizeMesh(m, path);
    m.importedMaterials.clear();
    kept[p] = static_cast<int>(prototypes.size());
    prototypes.push_back(std::move(m));
    any = true;
  }
  out.prototypes = std::move(prototypes);
  std::erase_if(out.instances, [&](GltfInstance& i) {
    const int k = kept[i.prototype];
    if (k >= 0) i.prototype = static_cast<size_t>(k);
    return k < 0;
  });
  out.flat.importedMaterials = out.materials;
  if (!out.flat.triangles.empty() && (hasArea(out.flat) || !any)) {
    sanitizeMesh(out.flat, path);
  } else {
    out.flat = TriangleMesh{};
  }
  if (!any && out.flat.triangles.empty()) {
    throw InputError(path + ": every triangle has zero area");
  }
  out.flat.importedMaterials.clear();
  return out;
}

}  // namespace tessera
