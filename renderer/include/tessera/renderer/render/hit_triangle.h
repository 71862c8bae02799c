// The triangle a ray hit, read corner by corner in world space: straight from a world-space
// shape's mesh, or from an instanced shape's object-space mesh placed by the hit instance's
// transform — with transformMesh's arithmetic, so an instance reads exactly the numbers a
// transformed copy of its mesh would hold.
#pragma once

#include <glm/glm.hpp>

#include <utility>
#include <vector>

#include "tessera/geometry/mesh.h"
#include "tessera/geometry/mesh_transform.h"

namespace tessera {

// corners: the triangle's vertex indices, corners 1 and 2 swapped under a mirroring placement
// (as transformMesh swaps them, keeping the counter-clockwise front); placement: null when the
// mesh is in world space. Attributes the mesh lacks must not be read (has*() says which).
struct HitTriangle {
  const TriangleMesh* mesh = nullptr;
  glm::uvec3 corners{0u};
  const MeshPlacement* placement = nullptr;

  HitTriangle(const TriangleMesh& m, const glm::uvec3& triangle, const MeshPlacement* place)
      : mesh(&m), corners(triangle), placement(place) {
    if (place && place->mirrored) std::swap(corners.y, corners.z);
  }

  bool hasNormals() const { return !mesh->normals.empty(); }
  bool hasUvs() const { return !mesh->uvs.empty(); }
  bool hasUvs(int set) const { return !uvSet(set).empty(); }
  bool hasTangents() const { return !mesh->tangents.empty(); }

  glm::vec3 position(int c) const {
    const glm::vec3& p = mesh->positions[corners[c]];
    return placement ? placement->point(p) : p;
  }
  glm::vec3 normal(int c) const {
    const glm::vec3& n = mesh->normals[corners[c]];
    return placement ? placement->normal(n) : n;
  }
  glm::vec4 tangent(int c) const {
    const glm::vec4& t = mesh->tangents[corners[c]];
    return placement ? placement->tangent(t) : t;
  }
  const glm::vec2& uv(int c) const { return mesh->uvs[corners[c]]; }
  // Corner c's coordinates in UV set `set` (0: TEXCOORD_0, 1: TEXCOORD_1).
  const glm::vec2& uv(int set, int c) const { return uvSet(set)[corners[c]]; }
  const std::vector<glm::vec2>& uvSet(int set) const { return set == 1 ? mesh->uvs1 : mesh->uvs; }
  const glm::vec3& color(int c) const { return mesh->colors[corners[c]]; }

  // Barycentric interpolation at b (weights of corners 1 and 2), as interpolateAt does it.
  glm::vec3 interpolatedNormal(const glm::vec2& b) const {
    const float b0 = 1.0f - b.x - b.y;
    return b0 * normal(0) + b.x * normal(1) + b.y * normal(2);
  }
  glm::vec4 interpolatedTangent(const glm::vec2& b) const {
    const float b0 = 1.0f - b.x - b.y;
    return b0 * tangent(0) + b.x * tangent(1) + b.y * tangent(2);
  }
};

}  // namespace tessera
