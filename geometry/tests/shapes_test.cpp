#include "tessera/geometry/shapes.h"

#include "tessera/geometry/mesh_measure.h"
#include "tessera/geometry/mesh_validate.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include <map>
#include <tuple>

namespace tessera {
namespace {

using test::expectInputError;

glm::vec3 geometricNormal(const TriangleMesh& m, const glm::uvec3& t) {
  return glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
}

// Checks invariants every built-in shape has: valid, unit normals that agree with the
// winding, UVs in [0, 1], and (for shapes centred on the origin) outward-facing triangles.
void expectWellFormed(const TriangleMesh& m, bool closedConvex) {
  ASSERT_NO_THROW(validateMesh(m, "shape"));
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f) << "vertex " << i;
    EXPECT_GE(m.uvs[i].x, 0.0f);
    EXPECT_LE(m.uvs[i].x, 1.0f);
    EXPECT_GE(m.uvs[i].y, 0.0f);
    EXPECT_LE(m.uvs[i].y, 1.0f);
  }
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const glm::uvec3 tri = m.triangles[t];
    EXPECT_FALSE(isDegenerateTriangle(m, t)) << "triangle " << t;
    const glm::vec3 ng = glm::normalize(geometricNormal(m, tri));
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(glm::dot(ng, m.normals[tri[k]]), 0.0f) << "triangle " << t << " corner " << k;
    }
    if (closedConvex) {
      const glm::vec3 centroid =
          (m.positions[tri.x] + m.positions[tri.y] + m.positions[tri.z]) / 3.0f;
      EXPECT_GT(glm::dot(ng, centroid), 0.0f) << "triangle " << t << " faces inwards";
    }
  }
}

// A mesh is closed if, after welding vertices by position, every directed edge is matched by
// exactly one opposite edge (a consistently oriented 2-manifold without boundary).
void expectClosed(const TriangleMesh& m) {
  using Key = std::tuple<long, long, long>;
  auto key = [](const glm::vec3& p) {
    return Key{std::lround(p.x * 1e4f), std::lround(p.y * 1e4f), std::lround(p.z * 1e4f)};
  };
  std::map<Key, int> ids;
  std::vector<int> weld(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    weld[i] = ids.emplace(key(m.positions[i]), static_cast<int>(ids.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const glm::uvec3& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{weld[t[k]], weld[t[(k + 1) % 3]]}];
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " is repeated";
    const auto opposite = edges.find({edge.second, edge.first});
    EXPECT_TRUE(opposite != edges.end() && opposite->second == 1)
        << "edge " << edge.first << "-" << edge.second << " has no opposite";
  }
}

TEST(Shapes, Quad) {
  const TriangleMesh m = makeQuad();
  expectWellFormed(m, false);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_NEAR(surfaceArea(m), 1.0, 1e-6);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
  const MeshBounds b = meshBounds(m);
  EXPECT_EQ(b.lo, glm::vec3(-0.5f, 0.0f, -0.5f));
  EXPECT_EQ(b.hi, glm::vec3(0.5f, 0.0f, 0.5f));
  EXPECT_GT(glm::dot(geometricNormal(m, m.triangles[0]), glm::vec3(0, 1, 0)), 0.0f);
}

TEST(Shapes, BoxIsAClosedUnitCube) {
  const TriangleMesh m = makeBox();
  expectWellFormed(m, true);
  expectClosed(m);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(surfaceArea(m), 6.0, 1e-6);
  const MeshBounds b = meshBounds(m);
  EXPECT_EQ(b.lo, glm::vec3(-0.5f));
  EXPECT_EQ(b.hi, glm::vec3(0.5f));
  // Every face uses the full UV square.
  for (size_t face = 0; face < 6; ++face) {
    glm::vec2 lo(1.0f), hi(0.0f);
    for (size_t v = 4 * face; v < 4 * face + 4; ++v) {
      lo = glm::min(lo, m.uvs[v]);
      hi = glm::max(hi, m.uvs[v]);
    }
    EXPECT_EQ(lo, glm::vec2(0.0f));
    EXPECT_EQ(hi, glm::vec2(1.0f));
  }
}

TEST(Shapes, SphereAreaNormalsAndUvs) {
  const TriangleMesh m = makeSphere();
  expectWellFormed(m, true);
  expectClosed(m);
  // The inscribed polyhedron is slightly smaller than the sphere.
  const double area = surfaceArea(m);
  EXPECT_LT(area, 4.0 * glm::pi<double>());
  EXPECT_NEAR(area, 4.0 * glm::pi<double>(), 0.01 * 4.0 * glm::pi<double>());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3& p = m.positions[i];
    EXPECT_NEAR(glm::length(p), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(m.normals[i], p), 0.0f, 1e-5f);  // smooth = radial
    // v runs from the north pole (v = 0) to the south pole (v = 1).
    EXPECT_NEAR(p.y, std::cos(glm::pi<float>() * m.uvs[i].y), 1e-5f);
  }
  // u = 0.25 is a quarter turn counter-clockwise from +X seen from +Y, i.e. towards -Z.
  bool sawQuarter = false;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    if (std::abs(m.uvs[i].x - 0.25f) < 1e-6f && std::abs(m.uvs[i].y - 0.5f) < 1e-6f) {
      EXPECT_NEAR(m.positions[i].z, -1.0f, 1e-5f);
      sawQuarter = true;
    }
  }
  EXPECT_TRUE(sawQuarter);
}

TEST(Shapes, CoarseSphereAndBadParameters) {
  const TriangleMesh m = makeSphere(3, 2);
  expectWellFormed(m, true);
  expectClosed(m);
  EXPECT_EQ(m.triangles.size(), 6u);
  expectInputError([] { makeSphere(2, 8); }, {"makeSphere", "at least 3 segments"});
  expectInputError([] { makeSphere(8, 1); }, {"makeSphere", "at least 2 rings"});
  expectInputError([] { makeDisk(0); }, {"makeDisk"});
  expectInputError([] { makeCylinder(-4); }, {"makeCylinder"});
}

TEST(Shapes, Disk) {
  const TriangleMesh m = makeDisk(128);
  expectWellFormed(m, false);
  EXPECT_NEAR(surfaceArea(m), glm::pi<double>(), 0.01);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
}

TEST(Shapes, CylinderIsClosedWithCaps) {
  const TriangleMesh m = makeCylinder(96);
  expectWellFormed(m, true);
  expectClosed(m);
  // Side 2 * pi * r * h = 4 pi, caps 2 * pi.
  EXPECT_NEAR(surfaceArea(m), 6.0 * glm::pi<double>(), 0.01 * 6.0 * glm::pi<double>());
  const MeshBounds b = meshBounds(m);
  EXPECT_NEAR(b.lo.y, -1.0f, 1e-6f);
  EXPECT_NEAR(b.hi.y, 1.0f, 1e-6f);
  const TriangleMesh open = makeCylinder(16, false);
  expectWellFormed(open, true);
  EXPECT_EQ(open.triangles.size(), 32u);
}

}  // namespace
}  // namespace tessera
