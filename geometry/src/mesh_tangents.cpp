// Per-vertex MikkTSpace-style tangents, with vertices split at mirrored-UV seams and welded
// across wrap-around UV seams (mesh_tangents.h).
#include "tessera/geometry/mesh_tangents.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tessera {
namespace {

// A triangle's dp/du and its UV handedness (+1, -1; 0 for degenerate UVs or positions).
struct TriangleTangent {
  glm::dvec3 dpdu{0.0};
  int sign = 0;
};

TriangleTangent triangleTangent(const TriangleMesh& m, const glm::uvec3& tri) {
  const glm::dvec3 p0(m.positions[tri.x]);
  const glm::dvec3 e1 = glm::dvec3(m.positions[tri.y]) - p0;
  const glm::dvec3 e2 = glm::dvec3(m.positions[tri.z]) - p0;
  const glm::dvec2 t1 = glm::dvec2(m.uvs[tri.y]) - glm::dvec2(m.uvs[tri.x]);
  const glm::dvec2 t2 = glm::dvec2(m.uvs[tri.z]) - glm::dvec2(m.uvs[tri.x]);
  const double det = t1.x * t2.y - t2.x * t1.y;
  TriangleTangent out;
  const glm::dvec3 faceNormal = glm::cross(e1, e2);
  if (!(std::abs(det) > 1e-20) || !(glm::dot(faceNormal, faceNormal) > 0.0)) return out;
  // [e1 e2] = [dp/du dp/dv] [t1 t2], inverted.
  out.dpdu = (t2.y * e1 - t1.y * e2) / det;
  const glm::dvec3 dpdv = (t1.x * e2 - t2.x * e1) / det;
  if (!(glm::dot(out.dpdu, out.dpdu) > 0.0)) return out;
  // Handedness: does cross(N, dp/du) point to image up (-dp/dv)? N is the side the vertex
  // normals are on (the sign is relative to them), normally the winding's.
  const glm::dvec3 vertexNormals =
      glm::dvec3(m.normals[tri.x]) + glm::dvec3(m.normals[tri.y]) + glm::dvec3(m.normals[tri.z]);
  const glm::dvec3 n = glm::dot(vertexNormals, faceNormal) < 0.0 ? -faceNormal : faceNormal;
  out.sign = glm::dot(glm::cross(n, out.dpdu), -dpdv) < 0.0 ? -1 : 1;
  return out;
}

double cornerAngle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The unit component of t orthogonal to n, or zero.
glm::dvec3 orthogonalUnit(const glm::dvec3& t, const glm::vec3& normal) {
  const double nl = glm::length(glm::dvec3(normal));
  const glm::dvec3 n = nl > 0.0 ? glm::dvec3(normal) / nl : glm::dvec3(0.0);
  const glm::dvec3 o = t - n * glm::dot(n, t);
  const double len = glm::length(o);
  return len > 1e-12 ? o / len : glm::dvec3(0.0);
}

// Appends a copy of vertex v (every attribute present); returns its index.
uint32_t duplicateVertex(TriangleMesh& m, uint32_t v) {
  const auto copy = [v](auto& attribute) {
    if (!attribute.empty()) attribute.push_back(attribute[v]);
  };
  copy(m.positions);
  copy(m.normals);
  copy(m.uvs);
  copy(m.colors);
  return static_cast<uint32_t>(m.positions.size() - 1);
}

// Splits the vertices that triangles of both handednesses share: the minority's corners move
// to a copy of the vertex.
void splitMirroredSeams(TriangleMesh& m, const std::vector<TriangleTangent>& tangents) {
  const std::size_t n = m.positions.size();
  std::vector<int> positive(n, 0), negative(n, 0);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (tangents[t].sign > 0) ++positive[m.triangles[t][k]];
      if (tangents[t].sign < 0) ++negative[m.triangles[t][k]];
    }
  }
  std::vector<int64_t> copyOf(n, -1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const int sign = tangents[t].sign;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = m.triangles[t][k];
      if (sign == 0 || v >= n || positive[v] == 0 || negative[v] == 0) continue;
      const bool minority = sign > 0 ? positive[v] < negative[v] : negative[v] <= positive[v];
      if (!minority) continue;
      if (copyOf[v] < 0) copyOf[v] = duplicateVertex(m, v);
      m.triangles[t][k] = static_cast<uint32_t>(copyOf[v]);
    }
  }
}

// Welds the sums of vertices that are the same point of the surface — same position, normal
// and sign, e.g. the two sides of a UV sphere's wrap-around seam — so the tangent field stays
// smooth across UV seams: each vertex adds the sums of its twins whose tangents agree with its
// own within 45 degrees (a seam between differently rotated UV islands stays a seam).
void weldTwins(const TriangleMesh& m, const std::vector<int>& sign, std::vector<glm::dvec3>& sum) {
  std::vector<uint32_t> order(m.positions.size());
  for (uint32_t v = 0; v < order.size(); ++v) order[v] = v;
  // Same point: position within 1e-6 of the mesh's extent and normal within 1e-4, on a grid.
  glm::vec3 lo(0.0f), hi(0.0f);
  for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double cell = std::max(1e-6 * double(glm::length(hi - lo)), 1e-30);
  const auto key = [&](uint32_t v) {
    const glm::dvec3 p = glm::floor(glm::dvec3(m.positions[v]) / cell + 0.5);
    const glm::dvec3 n = glm::floor(glm::dvec3(m.normals[v]) * 1e4 + 0.5);
    return std::array<double, 7>{p.x, p.y, p.z, n.x, n.y, n.z, double(sign[v])};
  };
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  const std::vector<glm::dvec3> own = sum;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t end = i + 1;
    while (end < order.size() && key(order[end]) == key(order[i])) ++end;
    for (std::size_t a = i; a < end && end - i > 1; ++a) {
      const glm::dvec3 ta = orthogonalUnit(own[order[a]], m.normals[order[a]]);
      for (std::size_t b = i; b < end; ++b) {
        const glm::dvec3 tb = orthogonalUnit(own[order[b]], m.normals[order[b]]);
        if (b != a && sign[order[a]] != 0 && glm::dot(ta, tb) > std::sqrt(0.5)) {
          sum[order[a]] += own[order[b]];
        }
      }
    }
    i = end;
  }
}

}  // namespace

void generateTangents(TriangleMesh& m) {
  if (m.normals.size() != m.positions.size() || m.uvs.size() != m.positions.size()) return;
  std::vector<TriangleTangent> perTriangle;
  perTriangle.reserve(m.triangles.size());
  for (const glm::uvec3& tri : m.triangles) perTriangle.push_back(triangleTangent(m, tri));
  splitMirroredSeams(m, perTriangle);
  // Accumulate each triangle's tangent, orthogonal to the vertex normal, by corner angle.
  std::vector<glm::dvec3> sum(m.positions.size(), glm::dvec3(0.0));
  std::vector<int> sign(m.positions.size(), 0);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (perTriangle[t].sign == 0) continue;
    const glm::uvec3& tri = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = tri[k];
      const glm::dvec3 corner(m.positions[v]);
      const double angle = cornerAngle(glm::dvec3(m.positions[tri[(k + 1) % 3]]) - corner,
                                       glm::dvec3(m.positions[tri[(k + 2) % 3]]) - corner);
      sum[v] += angle * orthogonalUnit(perTriangle[t].dpdu, m.normals[v]);
      sign[v] = perTriangle[t].sign;
    }
  }
  weldTwins(m, sign, sum);
  m.tangents.assign(m.positions.size(), glm::vec4(0.0f));
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::dvec3 t = orthogonalUnit(sum[v], m.normals[v]);
    if (sign[v] != 0 && glm::dot(t, t) > 0.0) {
      m.tangents[v] = glm::vec4(glm::vec3(t), static_cast<float>(sign[v]));
    }
  }
}

}  // namespace tessera
