#include "tessera/geometry/obj_loader.h"

#include "obj_reader.h"
#include "tessera/core/error.h"
#include "tessera/geometry/load_util.h"
#include "tessera/geometry/mesh_validate.h"

#include <tiny_obj_loader.h>

#include <unordered_map>

namespace tessera {
namespace {

using geometry_detail::reportWarnings;

// Identity of a deduplicated vertex: the OBJ index triple (-1 = attribute absent).
struct CornerKey {
  int position, normal, texcoord;
  bool operator==(const CornerKey&) const = default;
};

struct CornerKeyHash {
  size_t operator()(const CornerKey& k) const noexcept {
    size_t h = std::hash<int>()(k.position);
    h = h * 1000003u ^ std::hash<int>()(k.normal);
    h = h * 1000003u ^ std::hash<int>()(k.texcoord);
    return h;
  }
};

// Converts the MTL materials; texture paths are resolved relative to the OBJ file.
std::vector<ImportedMaterial> convertMaterials(const std::string& path,
                                               const std::vector<tinyobj::material_t>& in) {
  std::vector<ImportedMaterial> out;
  out.reserve(in.size());
  for (const tinyobj::material_t& mat : in) {
    ImportedMaterial m;
    m.name = mat.name;
    m.diffuse = glm::vec3(mat.diffuse[0], mat.diffuse[1], mat.diffuse[2]);
    m.emission = glm::vec3(mat.emission[0], mat.emission[1], mat.emission[2]);
    if (!mat.diffuse_texname.empty()) {
      m.diffuseMap = geometry_detail::resolveAssetPath(path, mat.diffuse_texname);
    }
    out.push_back(std::move(m));
  }
  return out;
}

// Builds the indexed mesh from tinyobjloader's per-corner indices.
class ObjMeshBuilder {
 public:
  ObjMeshBuilder(const std::string& path, const tinyobj::attrib_t& attrib)
      : path_(path), attrib_(attrib) {
    hasColors_ = !attrib.colors.empty() && attrib.colors.size() == attrib.vertices.size();
  }

  // Adds every face of a shape; `materialCount` bounds the valid material ids.
  void addShape(const tinyobj::shape_t& shape, size_t materialCount) {
    const tinyobj::mesh_t& mesh = shape.mesh;
    size_t corner = 0;
    for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      const size_t count = mesh.num_face_vertices[f];
      int material = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
      if (material < 0 || static_cast<size_t>(material) >= materialCount) material = -1;
      // Faces arrive triangulated; fan anything larger defensively, skip points and lines.
      for (size_t k = 1; k + 1 < count; ++k) {
        const glm::uvec3 tri(vertexFor(mesh.indices[corner], shape.name, f),
                             vertexFor(mesh.indices[corner + k], shape.name, f),
                             vertexFor(mesh.indices[corner + k + 1], shape.name, f));
        mesh_.triangles.push_back(tri);
        mesh_.triangleMaterial.push_back(material);
      }
      corner += count;
    }
  }

  // Finalises optional attributes: normals only if every corner had one, uvs if any had one.
  TriangleMesh finish(std::vector<std::string>* warnings) {
    if (missingNormals_ && anyNormal_) {
      reportWarnings(path_, "some faces have no vertex normals; all normals are ignored", warnings);
    }
    if (missingNormals_) mesh_.normals.clear();
    if (!anyTexcoord_) mesh_.uvs.clear();
    if (!hasColors_) mesh_.colors.clear();
    return std::move(mesh_);
  }

 private:
  // Returns the deduplicated vertex for one face corner, creating it on first use.
  uint32_t vertexFor(const tinyobj::index_t& idx, const std::string& shape, size_t face) {
    const CornerKey key{idx.vertex_index, idx.normal_index, idx.texcoord_index};
    const auto found = lookup_.find(key);
    if (found != lookup_.end()) return found->second;
    checkIndex(idx.vertex_index, attrib_.vertices.size() / 3, "vertex", shape, face, false);
    checkIndex(idx.normal_index, attrib_.normals.size() / 3, "normal", shape, face, true);
    checkIndex(idx.texcoord_index, attrib_.texcoords.size() / 2, "texture coordinate", shape, face,
               true);
    // Copy the attributes this corner refers to; absent ones get placeholders.
    const auto v = static_cast<size_t>(idx.vertex_index);
    mesh_.positions.emplace_back(attrib_.vertices[3 * v], attrib_.vertices[3 * v + 1],
                                 attrib_.vertices[3 * v + 2]);
    if (hasColors_) {
      mesh_.colors.emplace_back(attrib_.colors[3 * v], attrib_.colors[3 * v + 1],
                                attrib_.colors[3 * v + 2]);
    }
    if (idx.normal_index >= 0) {
      const auto n = static_cast<size_t>(idx.normal_index);
      mesh_.normals.emplace_back(attrib_.normals[3 * n], attrib_.normals[3 * n + 1],
                                 attrib_.normals[3 * n + 2]);
      anyNormal_ = true;
    } else {
      missingNormals_ = true;
      mesh_.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
    if (idx.texcoord_index >= 0) {
      // OBJ's v = 0 is the bottom of the image; ours is the top.
      const auto t = static_cast<size_t>(idx.texcoord_index);
      mesh_.uvs.emplace_back(attrib_.texcoords[2 * t], 1.0f - attrib_.texcoords[2 * t + 1]);
      anyTexcoord_ = true;
    } else {
      mesh_.uvs.emplace_back(0.0f, 0.0f);
    }
    const auto id = static_cast<uint32_t>(mesh_.positions.size() - 1);
    lookup_.emplace(key, id);
    return id;
  }

  // Throws if a corner's index is outside its array (tinyobjloader only warns).
  void checkIndex(int index, size_t size, const char* what, const std::string& shape, size_t face,
                  bool optional) const {
    if (optional && index < 0) return;
    if (index < 0 || static_cast<size_t>(index) >= size) {
      throw InputError(path_ + ": triangle " + std::to_string(face) + " of object '" + shape +
                       "' references " + what + " " + std::to_string(index + 1) +
                       " but the file has " + std::to_string(size));
    }
  }

  const std::string& path_;
  const tinyobj::attrib_t& attrib_;
  TriangleMesh mesh_;
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> lookup_;
  bool hasColors_ = false;
  bool missingNormals_ = false;
  bool anyNormal_ = false;
  bool anyTexcoord_ = false;
};

}  // namespace

TriangleMesh loadObj(const std::string& path, std::vector<std::string>* warnings) {
  // Parse the OBJ and its MTL files.
  tinyobj::ObjReader reader;
  geometry_detail::parseObjFile(path, true, reader, warnings);

  // Build the deduplicated, indexed mesh shape by shape.
  ObjMeshBuilder builder(path, reader.GetAttrib());
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    builder.addShape(shape, reader.GetMaterials().size());
  }
  TriangleMesh mesh = builder.finish(warnings);
  mesh.importedMaterials = convertMaterials(path, reader.GetMaterials());

  // Reject unusable data, drop degenerate triangles.
  sanitizeMesh(mesh, path);
  return mesh;
}

}  // namespace tessera

namespace tessera::geometry_detail {

void parseObjFile(const std::string& path, bool triangulate, tinyobj::ObjReader& reader,
                  std::vector<std::string>* warnings) {
  requireReadableFile(path, "OBJ");
  checkObjNumbers(path);
  tinyobj::ObjReaderConfig config;
  config.triangulate = triangulate;
  // With the fallback off, tinyobjloader keeps colours only if every vertex has them.
  config.vertex_color = false;
  if (!reader.ParseFromFile(path, config)) {
    std::string message = reader.Error();
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) {
      message.pop_back();
    }
    throw InputError(path + ": cannot parse OBJ: " + message);
  }
  reportWarnings(path, reader.Warning(), warnings);
  reportWarnings(path, reader.Error(), warnings);  // non-fatal messages land here too
}

}  // namespace tessera::geometry_detail
