#include "tessera/geometry/mesh_merge.h"

#include "tessera/geometry/mesh_normals.h"

namespace tessera {
namespace {

// Appends `tail` to `head`, padding whichever side lacks the attribute with `fill`.
// headCount/tailCount are the vertex counts of the two sides.
template <typename T>
void appendAttribute(std::vector<T>& head, size_t headCount, const std::vector<T>& tail,
                     size_t tailCount, const T& fill) {
  if (head.empty() && tail.empty()) return;
  if (head.empty()) head.assign(headCount, fill);
  if (tail.empty()) {
    head.insert(head.end(), tailCount, fill);
  } else {
    head.insert(head.end(), tail.begin(), tail.end());
  }
}

}  // namespace

void appendMesh(TriangleMesh& dst, const TriangleMesh& src) {
  const size_t dstVertices = dst.positions.size();
  const size_t srcVertices = src.positions.size();
  const size_t dstTriangles = dst.triangles.size();

  // Normals: if only one side has them, compute smooth normals for the other side.
  const TriangleMesh* source = &src;
  TriangleMesh withNormals;
  if (!dst.normals.empty() && src.normals.empty() && srcVertices > 0) {
    withNormals = src;
    computeSmoothNormals(withNormals);
    source = &withNormals;
  } else if (dst.normals.empty() && !src.normals.empty() && dstVertices > 0) {
    computeSmoothNormals(dst);
  }

  // Vertex attributes.
  appendAttribute(dst.normals, dstVertices, source->normals, srcVertices, glm::vec3(0, 0, 1));
  appendAttribute(dst.uvs, dstVertices, source->uvs, srcVertices, glm::vec2(0.0f));
  appendAttribute(dst.uvs1, dstVertices, source->uvs1, srcVertices, glm::vec2(0.0f));
  appendAttribute(dst.colors, dstVertices, source->colors, srcVertices, glm::vec3(1.0f));
  appendAttribute(dst.tangents, dstVertices, source->tangents, srcVertices, glm::vec4(0.0f));
  dst.positions.insert(dst.positions.end(), source->positions.begin(), source->positions.end());

  // Triangles, with indices shifted past dst's vertices.
  const auto offset = static_cast<uint32_t>(dstVertices);
  for (const glm::uvec3& tri : source->triangles) dst.triangles.push_back(tri + offset);

  // Per-triangle materials, with ids shifted past dst's imported materials.
  const bool dstHas = !dst.triangleMaterial.empty();
  const bool srcHas = !source->triangleMaterial.empty();
  if (dstHas || srcHas) {
    if (!dstHas) dst.triangleMaterial.assign(dstTriangles, -1);
    const auto materialOffset = static_cast<int32_t>(dst.importedMaterials.size());
    for (size_t t = 0; t < source->triangles.size(); ++t) {
      const int32_t id = srcHas ? source->triangleMaterial[t] : -1;
      dst.triangleMaterial.push_back(id < 0 ? -1 : id + materialOffset);
    }
  }
  dst.importedMaterials.insert(dst.importedMaterials.end(), source->importedMaterials.begin(),
                               source->importedMaterials.end());
}

}  // namespace tessera
