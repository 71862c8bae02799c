// Polygon-preserving OBJ reader for control meshes (tinyobjloader with triangulation off).
// Supported subdivision tags (the OpenSubdiv OBJ convention):
//   t crease 2/1 v0 v1 sharpness     (zero-based vertex indices)
//   t corner 1/1 v sharpness
//   t hole 1/0 f
#include <tiny_obj_loader.h>

#include <cstdio>
#include <string>

#include "obj_reader.h"
#include "tessera/core/error.h"
#include "tessera/geometry/control_mesh.h"
#include "tessera/geometry/load_util.h"

namespace tessera {
namespace {

// Step 3: subdivision tags of one OBJ shape.
void readTags(const std::string& path, const std::vector<tinyobj::tag_t>& tags, ControlMesh& m) {
  for (const tinyobj::tag_t& tag : tags) {
    const auto& iv = tag.intValues;
    const auto& fv = tag.floatValues;
    if (tag.name == "crease" && iv.size() == 2 && fv.size() == 1) {
      m.creases.push_back({uint32_t(iv[0]), uint32_t(iv[1]), fv[0]});
    } else if (tag.name == "corner" && iv.size() == 1 && fv.size() == 1) {
      m.corners.push_back({uint32_t(iv[0]), fv[0]});
    } else if (tag.name == "hole" && iv.size() == 1) {
      m.holes.push_back(uint32_t(iv[0]));
    } else {
      throw InputError(path + ": unsupported or malformed OBJ tag \"" + tag.name + "\"");
    }
  }
}

}  // namespace

ControlMesh loadControlMeshObj(const std::string& path) {
  // Step 1: polygons kept; materials are not used by control meshes.
  geometry_detail::ObjData data;
  geometry_detail::parseObjFile(path, false, data, nullptr);
  const tinyobj::attrib_t& attrib = data.attrib;
  ControlMesh m;
  // Step 2: vertices, optional colours (tinyobjloader keeps them only if all vertices have one).
  const size_t nv = attrib.vertices.size() / 3;
  m.positions.resize(nv);
  for (size_t i = 0; i < nv; ++i) {
    m.positions[i] = {attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                      attrib.vertices[3 * i + 2]};
  }
  if (attrib.colors.size() == 3 * nv && !attrib.colors.empty()) {
    m.colors.resize(nv);
    for (size_t i = 0; i < nv; ++i) {
      m.colors[i] = {attrib.colors[3 * i], attrib.colors[3 * i + 1], attrib.colors[3 * i + 2]};
    }
  }
  for (size_t i = 0; i + 1 < attrib.texcoords.size(); i += 2) {
    m.uvs.push_back({attrib.texcoords[i], 1.0f - attrib.texcoords[i + 1]});  // v = 0 at the top
  }
  // Step 3: faces of every OBJ shape, with face-varying UV indices when all corners have one.
  size_t withUv = 0, corners = 0;
  for (size_t s = 0; s < data.shapes.size(); ++s) {
    const tinyobj::shape_t& shape = data.shapes[s];
    size_t offset = 0;
    for (const uint32_t count : data.faceCorners[s]) {
      m.faceVertexCounts.push_back(count);
      for (size_t k = 0; k < size_t(count); ++k) {
        const tinyobj::index_t& idx = shape.mesh.indices[offset + k];
        m.faceVertexIndices.push_back(uint32_t(idx.vertex_index));
        m.uvIndices.push_back(idx.texcoord_index >= 0 ? uint32_t(idx.texcoord_index) : 0u);
        withUv += idx.texcoord_index >= 0;
        ++corners;
      }
      offset += size_t(count);
    }
    readTags(path, shape.mesh.tags, m);
  }
  if (withUv != corners) {
    if (withUv != 0) {
      std::fprintf(stderr,
                   "%s: warning: only some face corners have texture coordinates; "
                   "UVs ignored\n",
                   path.c_str());
    }
    m.uvIndices.clear();
    m.uvs.clear();
  }
  validateControlMesh(m, path);
  return m;
}

}  // namespace tessera
