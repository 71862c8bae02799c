// Generated per-vertex tangents: mirrored-UV seams are split rather than averaged, every
// triangle's corners share its handedness, and tangents on a UV sphere follow the analytic
// direction of increasing u smoothly across triangles and the UV seam.
#include "tessera/geometry/mesh_tangents.h"
#include "tessera/geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tessera {
namespace {

// A quad over x in [-1, 1], y in [-1, 1] facing +z whose right half mirrors the left's UVs:
// u runs 0 -> 1 from x = -1 to the seam x = 0 and back 1 -> 0 to x = 1; v = 0 at the top. The
// seam vertices (x = 0) are shared by both halves, as in a mirrored asset.
TriangleMesh mirroredQuad() {
  TriangleMesh m;
  m.positions = {{-1, 1, 0}, {0, 1, 0}, {1, 1, 0}, {-1, -1, 0}, {0, -1, 0}, {1, -1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 1}, {0, 1}};
  m.normals.assign(6, glm::vec3(0, 0, 1));
  m.triangles = {{0, 3, 4}, {0, 4, 1}, {1, 4, 5}, {1, 5, 2}};
  return m;
}

TEST(MeshTangents, MirroredSeamIsSplitNotAveraged) {
  TriangleMesh m = mirroredQuad();
  generateTangents(m);
  ASSERT_EQ(m.positions.size(), 8u);  // the two seam vertices, copied for one half
  ASSERT_EQ(m.tangents.size(), 8u);
  EXPECT_EQ(m.normals.size(), 8u);
  EXPECT_EQ(m.uvs.size(), 8u);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const bool left = t < 2;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = m.triangles[t][k];
      const glm::vec4& tangent = m.tangents[v];
      // Increasing u: +x on the left, -x on the right.
      EXPECT_NEAR(tangent.x, left ? 1.0f : -1.0f, 1e-6f) << "triangle " << t;
      EXPECT_NEAR(tangent.y, 0.0f, 1e-6f);
      // Both halves' bitangents point to image up (+y): the mirrored half has the other sign.
      const glm::vec3 bitangent = tangent.w * glm::cross(m.normals[v], glm::vec3(tangent));
      EXPECT_NEAR(bitangent.y, 1.0f, 1e-6f) << "triangle " << t;
      EXPECT_EQ(tangent.w, m.tangents[m.triangles[t].x].w);  // one sign per triangle
    }
  }
  // The split copies keep the seam's position.
  EXPECT_EQ(m.positions[6].x, 0.0f);
  EXPECT_EQ(m.positions[7].x, 0.0f);
}

TEST(MeshTangents, NeedsNormalsAndUvs) {
  TriangleMesh m = mirroredQuad();
  m.uvs.clear();
  generateTangents(m);
  EXPECT_TRUE(m.tangents.empty());
}

// u = longitude / 2pi increases towards -Z from +X: the analytic tangent at longitude phi is
// (-sin phi, 0, -cos phi). Each triangle's dp/du is a chord of a latitude ring, within half a
// segment's angle (pi / segments) of the analytic tangent at its corners, and so is any
// weighted average of them. The UV seam's two copies of a vertex get the same tangent.
TEST(MeshTangents, SphereTangentsAreSmoothAndAnalytic) {
  constexpr int kSegments = 32;
  TriangleMesh m = makeSphere(kSegments, 16);
  const std::size_t vertices = m.positions.size();
  generateTangents(m);
  ASSERT_EQ(m.positions.size(), vertices);  // no mirrored UVs: nothing split
  float sign = 0.0f;
  int checked = 0, seam = 0;
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::vec3 p = m.positions[v];
    const glm::vec4 t = m.tangents[v];
    if (std::abs(p.y) > 0.999f) continue;  // the poles: u is undefined there
    if (sign == 0.0f) sign = t.w;
    EXPECT_EQ(t.w, sign) << "vertex " << v;
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), m.normals[v]), 0.0f, 1e-5f);
    const float phi = std::atan2(-p.z, p.x);
    const glm::vec3 analytic(-std::sin(phi), 0.0f, -std::cos(phi));
    EXPECT_GT(glm::dot(glm::vec3(t), analytic), std::cos(3.14159265f / kSegments + 1e-3f))
        << "vertex " << v;
    ++checked;
    for (std::size_t w = v + 1; w < vertices; ++w) {
      if (glm::length(m.positions[w] - p) > 1e-6f) continue;
      EXPECT_GT(glm::dot(glm::vec3(m.tangents[w]), glm::vec3(t)), 1.0f - 1e-5f)
          << "seam vertices " << v << ", " << w;
      EXPECT_EQ(m.tangents[w].w, t.w);
      ++seam;
    }
  }
  EXPECT_GT(seam, 10);
  EXPECT_GT(checked, 400);
  EXPECT_NE(sign, 0.0f);
  // The bitangent points to image up, towards the north pole (v = 0).
  const glm::vec3 b =
      sign * glm::cross(m.normals[vertices / 2], glm::vec3(m.tangents[vertices / 2]));
  EXPECT_GT(b.y, 0.5f);
}

}  // namespace
}  // namespace tessera
