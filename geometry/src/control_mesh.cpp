#include "tessera/geometry/control_mesh.h"

#include <cmath>
#include <string>
#include <unordered_map>

#include "tessera/core/error.h"

namespace tessera {
namespace {

bool finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

uint64_t edgeKey(uint32_t a, uint32_t b) {
  const uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
  return (uint64_t(lo) << 32) | hi;
}

// Step 1 of validation: array sizes, face sizes, index ranges, repeated vertices in a face.
void validateFaces(const ControlMesh& m, const std::string& what) {
  if (m.positions.empty() || m.faceVertexCounts.empty()) {
    throw InputError(what + ": control mesh has no vertices or no faces");
  }
  for (size_t i = 0; i < m.positions.size(); ++i) {
    if (!finite(m.positions[i])) {
      throw InputError(what + ": vertex " + std::to_string(i) + " has a non-finite position");
    }
  }
  size_t offset = 0;
  for (size_t f = 0; f < m.faceVertexCounts.size(); ++f) {
    const uint32_t n = m.faceVertexCounts[f];
    if (n < 3) {
      throw InputError(what + ": degenerate face " + std::to_string(f) + " with " +
                       std::to_string(n) + " vertices (at least 3 needed)");
    }
    if (offset + n > m.faceVertexIndices.size()) {
      throw InputError(what + ": face vertex counts exceed the face vertex index list");
    }
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t v = m.faceVertexIndices[offset + i];
      if (v >= m.positions.size()) {
        throw InputError(what + ": face " + std::to_string(f) + " refers to vertex " +
                         std::to_string(v) + " of " + std::to_string(m.positions.size()));
      }
      for (uint32_t k = 0; k < i; ++k) {
        if (m.faceVertexIndices[offset + k] == v) {
          throw InputError(what + ": degenerate face " + std::to_string(f) + " uses vertex " +
                           std::to_string(v) + " twice");
        }
      }
    }
    offset += n;
  }
  if (offset != m.faceVertexIndices.size()) {
    throw InputError(what + ": face vertex index list is longer than the face vertex counts");
  }
}

// Step 2: optional attributes have the documented sizes and finite values.
void validateAttributes(const ControlMesh& m, const std::string& what) {
  if (!m.uvIndices.empty() || !m.uvs.empty()) {
    if (m.uvIndices.size() != m.faceVertexIndices.size()) {
      throw InputError(what + ": UV indices must have one entry per face-vertex");
    }
    for (uint32_t i : m.uvIndices) {
      if (i >= m.uvs.size()) throw InputError(what + ": UV index out of range");
    }
    for (const glm::vec2& uv : m.uvs) {
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
        throw InputError(what + ": non-finite texture coordinate");
      }
    }
  }
  if (!m.colors.empty() && m.colors.size() != m.positions.size()) {
    throw InputError(what + ": vertex colours must have one entry per vertex");
  }
  if (!m.faceMaterial.empty() && m.faceMaterial.size() != m.faceVertexCounts.size()) {
    throw InputError(what + ": face materials must have one entry per face");
  }
  for (const EdgeCrease& c : m.creases) {
    if (c.v0 >= m.positions.size() || c.v1 >= m.positions.size() || c.v0 == c.v1 ||
        !(c.sharpness >= 0.0f) || !std::isfinite(c.sharpness)) {
      throw InputError(what + ": bad crease (" + std::to_string(c.v0) + ", " +
                       std::to_string(c.v1) + ")");
    }
  }
  for (const CornerSharpness& c : m.corners) {
    if (c.vertex >= m.positions.size() || !(c.sharpness >= 0.0f) || !std::isfinite(c.sharpness)) {
      throw InputError(what + ": bad corner sharpness on vertex " + std::to_string(c.vertex));
    }
  }
  for (uint32_t h : m.holes) {
    if (h >= m.faceVertexCounts.size()) throw InputError(what + ": hole face index out of range");
  }
}

// Step 3: every edge is used by at most two faces, in opposite directions.
void validateEdges(const ControlMesh& m, const std::string& what) {
  struct Use {
    uint32_t face;
    uint32_t from;
    int count;
  };
  std::unordered_map<uint64_t, Use> edges;
  edges.reserve(m.faceVertexIndices.size());
  size_t offset = 0;
  for (uint32_t f = 0; f < m.faceVertexCounts.size(); ++f) {
    const uint32_t n = m.faceVertexCounts[f];
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = m.faceVertexIndices[offset + i];
      const uint32_t b = m.faceVertexIndices[offset + (i + 1) % n];
      auto [it, inserted] = edges.try_emplace(edgeKey(a, b), Use{f, a, 1});
      if (inserted) continue;
      std::string edge =
          std::to_string(a);  // built by appending: GCC 12 warns (falsely) on "(" + s
      edge.insert(edge.begin(), '(');
      edge.append(", ").append(std::to_string(b)).append(")");
      if (++it->second.count > 2) {
        throw InputError(what + ": non-manifold edge " + edge +
                         " is shared by more than two faces");
      }
      if (it->second.from == a) {
        throw InputError(what + ": faces " + std::to_string(it->second.face) + " and " +
                         std::to_string(f) + " have inconsistent winding across edge " + edge);
      }
    }
    offset += n;
  }
}

// Cube-sphere builder: cube face `f` as an n x n lattice; vertices are welded through their
// integer lattice coordinates. `project` maps a point of the [-1, 1] cube to its final place.
template <class Project>
ControlMesh makeCubeLattice(int n, Project project) {
  static const glm::ivec3 kNormal[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  static const glm::ivec3 kS[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0},
                                   {1, 0, 0},  {1, 0, 0}, {-1, 0, 0}};
  ControlMesh m;
  std::unordered_map<int64_t, uint32_t> lattice;
  const int64_t side = 2 * int64_t(n) + 1;
  const float gutter = 0.02f;
  for (int f = 0; f < 6; ++f) {
    const glm::ivec3 t = glm::ivec3(glm::cross(glm::vec3(kNormal[f]), glm::vec3(kS[f])));
    // t = N x S makes S x T = N, i.e. counter-clockwise quads seen from outside.
    std::vector<uint32_t> vid((n + 1) * (n + 1));
    const uint32_t uvBase = static_cast<uint32_t>(m.uvs.size());
    for (int b = 0; b <= n; ++b) {
      for (int a = 0; a <= n; ++a) {
        const glm::ivec3 l = n * kNormal[f] + (2 * a - n) * kS[f] + (2 * b - n) * t;
        const int64_t key = ((l.x + n) * side + (l.y + n)) * side + (l.z + n);
        auto [it, inserted] = lattice.try_emplace(key, uint32_t(m.positions.size()));
        if (inserted) m.positions.push_back(project(glm::vec3(l) / float(n)));
        vid[b * (n + 1) + a] = it->second;
        const float col = float(f % 3), row = float(f / 3);
        m.uvs.push_back({(col + gutter + (1 - 2 * gutter) * float(a) / float(n)) / 3.0f,
                         (row + gutter + (1 - 2 * gutter) * (1.0f - float(b) / float(n))) / 2.0f});
      }
    }
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        const int c[4] = {b * (n + 1) + a, b * (n + 1) + a + 1, (b + 1) * (n + 1) + a + 1,
                          (b + 1) * (n + 1) + a};
        m.faceVertexCounts.push_back(4);
        for (int k : c) {
          m.faceVertexIndices.push_back(vid[k]);
          m.uvIndices.push_back(uvBase + uint32_t(k));
        }
      }
    }
  }
  return m;
}

}  // namespace

void validateControlMesh(const ControlMesh& mesh, const std::string& what) {
  validateFaces(mesh, what);
  validateAttributes(mesh, what);
  validateEdges(mesh, what);
}

void transformControlMesh(ControlMesh& mesh, const glm::mat4& objectToWorld) {
  for (glm::vec3& p : mesh.positions) p = glm::vec3(objectToWorld * glm::vec4(p, 1.0f));
}

ControlMesh makeControlCube() {
  return makeCubeLattice(1, [](const glm::vec3& p) { return 0.5f * p; });
}

ControlMesh makeControlCubeSphere(int n) {
  if (n < 1) throw InputError("cube-sphere: resolution must be at least 1");
  return makeCubeLattice(n, [](const glm::vec3& p) { return glm::normalize(p); });
}

ControlMesh makeControlPlane(int n) {
  if (n < 1) throw InputError("plane: resolution must be at least 1");
  ControlMesh m;
  for (int i = 0; i <= n; ++i) {    // x
    for (int j = 0; j <= n; ++j) {  // z
      const float x = float(i) / float(n), z = float(j) / float(n);
      m.positions.push_back({x - 0.5f, 0.0f, z - 0.5f});
      m.uvs.push_back({x, z});
    }
  }
  const auto id = [n](int i, int j) { return uint32_t(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0) is counter-clockwise seen from +Y.
      const uint32_t c[4] = {id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)};
      m.faceVertexCounts.push_back(4);
      m.faceVertexIndices.insert(m.faceVertexIndices.end(), c, c + 4);
    }
  }
  m.uvIndices = m.faceVertexIndices;
  return m;
}

}  // namespace tessera
