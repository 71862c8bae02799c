// Triangle meshes as the renderer consumes them, and the loaders/builders that make them.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tessera {

// A material found inside a mesh file (OBJ .mtl or glTF), used when the scene names none.
struct ImportedMaterial {
  std::string name;
  glm::vec3 diffuse{0.8f};
  std::string diffuseMap;  // absolute or scene-relative-resolved path; empty = none
  glm::vec3 emission{0.0f};
};

// Indexed triangles. Optional attributes are either empty or have one entry per position.
// UVs follow the texturing convention: v = 0 is the first (top) row of the image.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec3> colors;
  // glTF TANGENT: xyz the unit tangent (direction of increasing u), w = +-1 the bitangent sign,
  // B = w cross(N, T) pointing to image up (decreasing v), N the vertex normal. A vertex with
  // w = 0 has none (merged meshes pad with it); normal mapping then derives the tangent from
  // the triangle's UVs.
  std::vector<glm::vec4> tangents;
  std::vector<glm::uvec3> triangles;
  std::vector<int32_t> triangleMaterial;  // per triangle: index into importedMaterials or -1
  std::vector<ImportedMaterial> importedMaterials;
};

}  // namespace tessera
