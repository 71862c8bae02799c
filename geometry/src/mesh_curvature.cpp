#include "tessera/geometry/mesh_curvature.h"

#include <cmath>
#include <map>
#include <tuple>

namespace tessera {

namespace {

// Maps each vertex to the first vertex at exactly the same position.
std::vector<uint32_t> weldByPosition(const TriangleMesh& m, uint32_t& uniqueCount) {
  std::map<std::tuple<float, float, float>, uint32_t> firstAt;
  std::vector<uint32_t> weld(m.positions.size());
  uniqueCount = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    const auto [it, inserted] = firstAt.emplace(std::make_tuple(p.x, p.y, p.z), uniqueCount);
    if (inserted) ++uniqueCount;
    weld[i] = it->second;
  }
  return weld;
}

float cotangent(const glm::vec3& a, const glm::vec3& b) {
  const float s = glm::length(glm::cross(a, b));
  return s > 1e-20f ? glm::dot(a, b) / s : 0.0f;
}

}  // namespace

std::vector<float> meanCurvature(const TriangleMesh& m) {
  uint32_t n = 0;
  const std::vector<uint32_t> weld = weldByPosition(m, n);
  std::vector<glm::vec3> position(n), laplace(n, glm::vec3(0.0f)), normal(n, glm::vec3(0.0f));
  std::vector<float> area(n, 0.0f);
  for (std::size_t i = 0; i < m.positions.size(); ++i) position[weld[i]] = m.positions[i];
  // Step 1: accumulate cotangent weights, areas and area-weighted normals per welded vertex.
  for (const auto& t : m.triangles) {
    const uint32_t v[3] = {weld[t.x], weld[t.y], weld[t.z]};
    const glm::vec3 c =
        glm::cross(position[v[1]] - position[v[0]], position[v[2]] - position[v[0]]);
    const float a = 0.5f * glm::length(c);
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = v[k], j = v[(k + 1) % 3], o = v[(k + 2) % 3];
      // The angle opposite edge (i, j) sits at vertex o.
      const float w = cotangent(position[i] - position[o], position[j] - position[o]);
      laplace[i] += w * (position[i] - position[j]);
      laplace[j] += w * (position[j] - position[i]);
      area[i] += a / 3.0f;
      normal[i] += c;
    }
  }
  // Step 2: H = (K . n) / 2 with K = laplace / (2 A).
  std::vector<float> welded(n, 0.0f);
  for (uint32_t i = 0; i < n; ++i) {
    const float len = glm::length(normal[i]);
    if (area[i] <= 0.0f || len <= 0.0f) continue;
    const float h = glm::dot(laplace[i] / (2.0f * area[i]), normal[i] / len) * 0.5f;
    welded[i] = std::isfinite(h) ? h : 0.0f;
  }
  std::vector<float> out(m.positions.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = welded[weld[i]];
  return out;
}

}  // namespace tessera
