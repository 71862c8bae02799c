#include "tessera/geometry/obj_loader.h"

#include "obj_reader.h"
#include "polygon_triangulation.h"
#include "tessera/core/error.h"
#include "tessera/geometry/load_util.h"
#include "tessera/geometry/mesh_validate.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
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
  ObjMeshBuilder(const std::string& path, const geometry_detail::ObjData& data)
      : path_(path), data_(data), attrib_(data.attrib) {
    hasColors_ = !attrib_.colors.empty() && attrib_.colors.size() == attrib_.vertices.size();
  }

  // Adds every face of every shape.
  void addShapes() {
    for (size_t s = 0; s < data_.shapes.size(); ++s)
      addShape(data_.shapes[s], data_.faceCorners[s]);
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
  // Adds every face of a shape (`corners`: each face's corner count).
  void addShape(const tinyobj::shape_t& shape, const std::vector<uint32_t>& corners) {
    const tinyobj::mesh_t& mesh = shape.mesh;
    const size_t materialCount = data_.materials.size();
    size_t corner = 0;
    for (size_t f = 0; f < corners.size(); ++f, ++faceOrdinal_) {
      const size_t count = corners[f];
      int material = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
      if (material < 0 || static_cast<size_t>(material) >= materialCount) material = -1;
      addFace(&mesh.indices[corner], count, material, shape.name, f);
      corner += count;
    }
  }

  // Triangulates one polygon (polygon_triangulation.h), skipping points and lines.
  void addFace(const tinyobj::index_t* corners, size_t count, int material,
               const std::string& shape, size_t face) {
    if (count < 3) return;
    points_.clear();
    for (size_t k = 0; k < count; ++k) {
      const int index = corners[k].vertex_index;
      checkIndex(index, attrib_.vertices.size() / 3, "vertex", shape, face, false);
      const auto v = static_cast<size_t>(index);
      points_.emplace_back(attrib_.vertices[3 * v], attrib_.vertices[3 * v + 1],
                           attrib_.vertices[3 * v + 2]);
    }
    split_.clear();
    if (!geometry_detail::triangulatePolygon(points_, split_)) failTooLarge(count, shape, face);
    for (const glm::uvec3& t : split_) {
      const glm::uvec3 tri(vertexFor(corners[t.x], shape, face),
                           vertexFor(corners[t.y], shape, face),
                           vertexFor(corners[t.z], shape, face));
      mesh_.triangles.push_back(tri);
      mesh_.triangleMaterial.push_back(material);
    }
  }

  // A face too large to ear-clip, named by its line.
  [[noreturn]] void failTooLarge(size_t count, const std::string& shape, size_t face) const {
    const size_t line = data_.largeFaceLine(faceOrdinal_);
    const std::string where = line != 0 ? path_ + ":" + std::to_string(line)
                                        : path_ + ": face " + std::to_string(face) +
                                              " of object '" + excerptForMessage(shape) + "'";
    throw InputError(where + ": a face with " + std::to_string(count) +
                     " vertices that is not convex; such faces may have at most " +
                     std::to_string(geometry_detail::kMaxEarClippedVertices) +
                     " vertices (convex ones any number): split it into smaller polygons");
  }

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
      throw InputError(path_ + ": face " + std::to_string(face) + " of object '" +
                       excerptForMessage(shape) + "' references " + what + " " +
                       std::to_string(index + 1) + " but the file has " + std::to_string(size));
    }
  }

  const std::string& path_;
  TriangleMesh mesh_;
  const geometry_detail::ObjData& data_;
  const tinyobj::attrib_t& attrib_;
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> lookup_;
  std::vector<glm::vec3> points_;  // the current face's corner positions
  std::vector<glm::uvec3> split_;  // its triangles, as corner numbers
  size_t faceOrdinal_ = 0;         // the current face, counted over all shapes
  bool hasColors_ = false;
  bool missingNormals_ = false;
  bool anyNormal_ = false;
  bool anyTexcoord_ = false;
};

}  // namespace

TriangleMesh loadObj(const std::string& path, std::vector<std::string>* warnings,
                     ObjMaterialUse materialUse) {
  // Parse the OBJ and its MTL files.
  geometry_detail::ObjData data;
  geometry_detail::parseObjFile(path, materialUse == ObjMaterialUse::FromFile, data, warnings);

  // Build the deduplicated, indexed mesh shape by shape.
  ObjMeshBuilder builder(path, data);
  builder.addShapes();
  TriangleMesh mesh = builder.finish(warnings);
  mesh.importedMaterials = convertMaterials(path, data.materials);

  // Reject unusable data, drop degenerate triangles.
  sanitizeMesh(mesh, path);
  return mesh;
}

}  // namespace tessera

namespace tessera::geometry_detail {
namespace {

// tinyobjloader's reader of `mtllib` files, noting which file names it could read.
class RecordingMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit RecordingMaterialReader(const std::string& directory) : files_(directory) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warning,
                  std::string* error) override {
    const bool ok = files_(name, materials, names, warning, error);
    if (ok) loaded_.insert(name);
    return ok;
  }
  bool loaded(const std::string& name) const { return loaded_.count(name) != 0; }

 private:
  tinyobj::MaterialFileReader files_;
  std::set<std::string> loaded_;
};

// Throws for the first `mtllib` line none of whose files could be read (tinyobjloader takes
// the names of one line as alternatives and only warns).
void requireMaterialLibraries(const std::string& path, const std::string& directory,
                              const ObjLineFacts& facts, const RecordingMaterialReader& reader) {
  for (const auto& [line, names] : facts.materialLibraries) {
    if (std::any_of(names.begin(), names.end(), [&](const auto& n) { return reader.loaded(n); }))
      continue;
    std::string looked;
    for (const std::string& name : names) {
      looked += (looked.empty() ? "" : ", ") + excerptForMessage(directory + name);
    }
    throw InputError(path + ":" + std::to_string(line) + ": material library '" +
                     excerptForMessage(names.front()) + "' not found (looked for " + looked +
                     "); give the shape a scene \"material\" to render without it");
  }
}

// The true corner count of every face: tinyobjloader's byte-sized counts, with the large faces'
// counts from the line scan. Throws if they do not add up to the corners tinyobjloader read.
void countFaceCorners(const std::string& path, ObjData& data) {
  size_t ordinal = 0;
  auto large = data.largeFaces.begin();
  for (const tinyobj::shape_t& shape : data.shapes) {
    std::vector<uint32_t> counts;
    counts.reserve(shape.mesh.num_face_vertices.size());
    size_t corners = 0;
    for (const auto stored : shape.mesh.num_face_vertices) {
      size_t count = stored;
      if (large != data.largeFaces.end() && large->ordinal == ordinal) {
        count = large->corners % 256 == stored ? large->corners : 0;
        ++large;
      }
      if (count > UINT32_MAX) count = 0;
      counts.push_back(static_cast<uint32_t>(count));
      corners += count;
      ++ordinal;
    }
    if (corners != shape.mesh.indices.size()) {
      throw InputError(path + ": cannot read the faces of object '" +
                       excerptForMessage(shape.name) + "' (their lines are malformed)");
    }
    data.faceCorners.push_back(std::move(counts));
  }
}

}  // namespace

size_t ObjData::largeFaceLine(size_t ordinal) const {
  const auto it = std::lower_bound(largeFaces.begin(), largeFaces.end(), ordinal,
                                   [](const LargeFace& f, size_t o) { return f.ordinal < o; });
  return it != largeFaces.end() && it->ordinal == ordinal ? it->line : 0;
}

void parseObjFile(const std::string& path, bool materialsRequired, ObjData& data,
                  std::vector<std::string>* warnings) {
  requireReadableFile(path, "OBJ");
  const ObjLineFacts facts = scanObjLines(path);
  data.largeFaces = facts.largeFaces;
  // Material libraries are looked for beside the OBJ file, as tinyobjloader's own reader does.
  const size_t slash = path.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  RecordingMaterialReader materialReader(directory);
  std::ifstream in(path);
  std::string warning, error;
  // With the fallback off, tinyobjloader keeps colours only if every vertex has them.
  const bool ok = tinyobj::LoadObj(&data.attrib, &data.shapes, &data.materials, &warning, &error,
                                   &in, &materialReader, /*triangulate=*/false,
                                   /*default_vcols_fallback=*/false);
  if (!ok) {
    while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
    throw InputError(path + ": cannot parse OBJ: " + error);
  }
  countFaceCorners(path, data);
  if (materialsRequired) requireMaterialLibraries(path, directory, facts, materialReader);
  reportWarnings(path, warning, warnings);
  reportWarnings(path, error, warnings);  // non-fatal messages land here too
}

}  // namespace tessera::geometry_detail
