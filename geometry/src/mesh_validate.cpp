#include "tessera/geometry/mesh_validate.h"

#include "tessera/core/error.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace tessera {
namespace {

bool isFinite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool isFinite(const glm::vec4& v) {
  return isFinite(glm::vec3(v)) && std::isfinite(v.w);
}

// Throws if an optional per-vertex attribute is present but not one entry per position.
template <typename T>
void checkAttributeSize(const std::vector<T>& attribute, size_t vertexCount, const char* name,
                        const std::string& context) {
  if (!attribute.empty() && attribute.size() != vertexCount) {
    throw InputError(context + ": the mesh has " + std::to_string(vertexCount) + " positions but " +
                     std::to_string(attribute.size()) + " " + name);
  }
}

// Throws for the first non-finite value of a per-vertex attribute.
template <typename T>
void checkFinite(const std::vector<T>& attribute, const char* name, const std::string& context) {
  for (size_t i = 0; i < attribute.size(); ++i) {
    if (!isFinite(attribute[i])) {
      throw InputError(context + ": vertex " + std::to_string(i) + " has a non-finite " + name);
    }
  }
}

// Array sizes: non-empty, and every optional array matches what it annotates.
void checkSizes(const TriangleMesh& m, const std::string& context) {
  if (m.positions.empty()) throw InputError(context + ": the mesh has no vertices");
  if (m.triangles.empty()) throw InputError(context + ": the mesh has no triangles");
  const size_t n = m.positions.size();
  checkAttributeSize(m.normals, n, "normals", context);
  checkAttributeSize(m.uvs, n, "uvs", context);
  checkAttributeSize(m.uvs1, n, "uvs1", context);
  checkAttributeSize(m.colors, n, "colors", context);
  checkAttributeSize(m.tangents, n, "tangents", context);
  if (!m.triangleMaterial.empty() && m.triangleMaterial.size() != m.triangles.size()) {
    throw InputError(context + ": the mesh has " + std::to_string(m.triangles.size()) +
                     " triangles but " + std::to_string(m.triangleMaterial.size()) +
                     " per-triangle material entries");
  }
}

// Vertex data: finite everywhere, normals of non-zero length.
void checkVertexValues(const TriangleMesh& m, const std::string& context) {
  checkFinite(m.positions, "position", context);
  checkFinite(m.normals, "normal", context);
  checkFinite(m.uvs, "uv", context);
  checkFinite(m.uvs1, "uv1", context);
  checkFinite(m.colors, "color", context);
  checkFinite(m.tangents, "tangent", context);
  for (size_t i = 0; i < m.normals.size(); ++i) {
    if (glm::dot(m.normals[i], m.normals[i]) == 0.0f) {
      throw InputError(context + ": vertex " + std::to_string(i) + " has a zero-length normal");
    }
  }
}

// Topology: indices in range, material references valid.
void checkIndices(const TriangleMesh& m, const std::string& context) {
  const size_t n = m.positions.size();
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (m.triangles[t][k] >= n) {
        throw InputError(context + ": triangle " + std::to_string(t) + " references vertex " +
                         std::to_string(m.triangles[t][k]) + " but the mesh has " +
                         std::to_string(n) + " vertices");
      }
    }
  }
  const auto materialCount = static_cast<int64_t>(m.importedMaterials.size());
  for (size_t t = 0; t < m.triangleMaterial.size(); ++t) {
    const int32_t id = m.triangleMaterial[t];
    if (id < -1 || id >= materialCount) {
      throw InputError(context + ": triangle " + std::to_string(t) + " uses material " +
                       std::to_string(id) + " but the mesh has " + std::to_string(materialCount) +
                       " imported materials");
    }
  }
}

}  // namespace

bool isDegenerateTriangle(const TriangleMesh& m, size_t triangle) {
  const glm::uvec3& tri = m.triangles[triangle];
  if (tri.x == tri.y || tri.y == tri.z || tri.x == tri.z) return true;
  // Work in double so that the cross product of float inputs is (nearly) exact.
  const glm::dvec3 p0(m.positions[tri.x]);
  const glm::dvec3 e1 = glm::dvec3(m.positions[tri.y]) - p0;
  const glm::dvec3 e2 = glm::dvec3(m.positions[tri.z]) - p0;
  const glm::dvec3 e3 = e2 - e1;
  const double twiceArea = glm::length(glm::cross(e1, e2));
  const double longestSq = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
  // Zero area relative to the triangle's size (scale invariant): float positions cannot
  // represent a genuine sliver thinner than this.
  return !(twiceArea > 1e-12 * longestSq);
}

size_t removeDegenerateTriangles(TriangleMesh& m) {
  const bool hasMaterials = m.triangleMaterial.size() == m.triangles.size();
  size_t kept = 0;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (isDegenerateTriangle(m, t)) continue;
    // Compact in place: move the surviving triangle to the next free slot.
    m.triangles[kept] = m.triangles[t];
    if (hasMaterials) m.triangleMaterial[kept] = m.triangleMaterial[t];
    ++kept;
  }
  const size_t removed = m.triangles.size() - kept;
  m.triangles.resize(kept);
  if (hasMaterials) m.triangleMaterial.resize(kept);
  return removed;
}

void validateMesh(const TriangleMesh& m, const std::string& context) {
  checkSizes(m, context);
  checkVertexValues(m, context);
  checkIndices(m, context);
  // At least one triangle must have area, or there is nothing to render.
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (!isDegenerateTriangle(m, t)) return;
  }
  throw InputError(context + ": every triangle has zero area");
}

void sanitizeMesh(TriangleMesh& m, const std::string& context) {
  validateMesh(m, context);
  removeDegenerateTriangles(m);
}

}  // namespace tessera
