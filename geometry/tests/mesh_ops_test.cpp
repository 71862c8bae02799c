#include "tessera/geometry/mesh_measure.h"
#include "tessera/geometry/mesh_merge.h"
#include "tessera/geometry/mesh_normals.h"
#include "tessera/geometry/mesh_transform.h"
#include "tessera/geometry/mesh_validate.h"
#include "tessera/geometry/shapes.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <limits>

namespace tessera {
namespace {

using test::expectInputError;

glm::vec3 geometricNormal(const TriangleMesh& m, const glm::uvec3& t) {
  return glm::normalize(
      glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]));
}

// For flat-faced meshes: every vertex normal is perpendicular to its triangles' edges, and on
// the same side as the geometric normal; and triangles face away from `centre`.
void expectNormalsConsistent(const TriangleMesh& m, const glm::vec3& centre) {
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 ng = geometricNormal(m, t);
    const glm::vec3 centroid = (m.positions[t.x] + m.positions[t.y] + m.positions[t.z]) / 3.0f;
    EXPECT_GT(glm::dot(ng, centroid - centre), 0.0f);
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& n = m.normals[t[k]];
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
      const glm::vec3 edge = glm::normalize(m.positions[t[(k + 1) % 3]] - m.positions[t[k]]);
      EXPECT_NEAR(glm::dot(n, edge), 0.0f, 1e-5f);
      EXPECT_GT(glm::dot(n, ng), 0.999f);
    }
  }
}

TEST(TransformMesh, NonUniformScaleKeepsNormalsPerpendicular) {
  TriangleMesh box = makeBox();
  const glm::vec3 offset(5.0f, -2.0f, 1.0f);
  glm::mat4 m = glm::translate(glm::mat4(1.0f), offset);
  m = glm::rotate(m, 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  m = glm::scale(m, glm::vec3(4.0f, 0.5f, 2.0f));
  // Shear as well, the case where transforming normals by M itself goes visibly wrong.
  m[1][0] = 0.8f;
  transformMesh(box, m);
  expectNormalsConsistent(box, offset);
  EXPECT_NEAR(glm::distance(box.positions[0], glm::vec3(m * glm::vec4(makeBox().positions[0], 1))),
              0.0f, 1e-5f);
}

TEST(TransformMesh, MirroringFlipsWinding) {
  TriangleMesh box = makeBox();
  const TriangleMesh original = box;
  transformMesh(box, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 2.0f, 1.0f)));
  expectNormalsConsistent(box, glm::vec3(0.0f));
  EXPECT_EQ(box.triangles[0],
            glm::uvec3(original.triangles[0].x, original.triangles[0].z, original.triangles[0].y));
}

// An instance reads its mesh through a MeshPlacement: the same numbers as a transformed copy,
// bit for bit, including the tangents' sign under a mirroring, sheared matrix.
TEST(MeshPlacement, PlacesVerticesExactlyAsTransformMesh) {
  TriangleMesh box = makeBox();
  for (std::size_t i = 0; i < box.positions.size(); ++i) {
    box.tangents.emplace_back(glm::normalize(glm::vec3(1.0f, 0.3f * float(i), 0.1f)),
                              i % 2 ? 1.0f : -1.0f);
  }
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
  m = glm::scale(m, glm::vec3(-0.5f, 1.7f, 0.9f));
  m[1][0] += 0.4f;
  m[3] = glm::vec4(0.3f, -2.0f, 5.0f, 1.0f);
  TriangleMesh copy = box;
  transformMesh(copy, m);
  const MeshPlacement place(m);
  EXPECT_TRUE(place.mirrored);
  for (std::size_t i = 0; i < box.positions.size(); ++i) {
    EXPECT_EQ(place.point(box.positions[i]), copy.positions[i]) << "vertex " << i;
    EXPECT_EQ(place.normal(box.normals[i]), copy.normals[i]) << "vertex " << i;
    EXPECT_EQ(place.tangent(box.tangents[i]), copy.tangents[i]) << "vertex " << i;
  }
  EXPECT_FALSE(MeshPlacement(glm::mat4(1.0f)).mirrored);
}

TEST(TransformMesh, RejectsSingularMatrices) {
  TriangleMesh quad = makeQuad();
  expectInputError(
      [&] { transformMesh(quad, glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f))); },
      {"singular"});
  glm::mat4 nan(1.0f);
  nan[3][0] = std::numeric_limits<float>::quiet_NaN();
  expectInputError([&] { transformMesh(quad, nan); }, {"not finite"});
  EXPECT_FALSE(isUsableTransform(nan));
  EXPECT_TRUE(isUsableTransform(glm::mat4(1.0f)));
}

TEST(SmoothNormals, SphereNormalsAreRadial) {
  TriangleMesh sphere = makeSphere(32, 16);
  sphere.normals.clear();
  computeSmoothNormals(sphere);
  ASSERT_EQ(sphere.normals.size(), sphere.positions.size());
  for (size_t i = 0; i < sphere.positions.size(); ++i) {
    // The seam duplicates vertices, so seam normals only see one side; still close to radial.
    EXPECT_GT(glm::dot(sphere.normals[i], sphere.positions[i]), 0.95f) << "vertex " << i;
  }
}

TEST(SmoothNormals, FlatQuadAndIsolatedVertex) {
  TriangleMesh quad = makeQuad();
  quad.normals.clear();
  quad.positions.emplace_back(9.0f, 9.0f, 9.0f);  // referenced by no triangle
  computeSmoothNormals(quad);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(glm::distance(quad.normals[i], {0, 1, 0}), 0, 1e-6);
  EXPECT_EQ(quad.normals[4], glm::vec3(0, 0, 1));
}

TEST(AppendMesh, OffsetsIndicesAndMaterialsAndPadsAttributes) {
  TriangleMesh a = makeQuad();
  a.importedMaterials.push_back({"a"});
  a.triangleMaterial = {0, -1};
  TriangleMesh b = makeBox();
  b.uvs.clear();
  b.colors.assign(b.positions.size(), glm::vec3(0.5f));
  b.importedMaterials.push_back({"b0"});
  b.importedMaterials.push_back({"b1"});
  b.triangleMaterial.assign(b.triangles.size(), 1);
  appendMesh(a, b);
  ASSERT_EQ(a.positions.size(), 28u);
  ASSERT_EQ(a.triangles.size(), 14u);
  EXPECT_EQ(a.triangles[2], makeBox().triangles[0] + 4u);
  EXPECT_EQ(a.uvs.size(), 28u);
  EXPECT_EQ(a.uvs[27], glm::vec2(0.0f));
  ASSERT_EQ(a.colors.size(), 28u);
  EXPECT_EQ(a.colors[0], glm::vec3(1.0f));
  EXPECT_EQ(a.colors[27], glm::vec3(0.5f));
  ASSERT_EQ(a.importedMaterials.size(), 3u);
  EXPECT_EQ(a.importedMaterials[2].name, "b1");
  EXPECT_EQ(a.triangleMaterial[0], 0);
  EXPECT_EQ(a.triangleMaterial[1], -1);
  EXPECT_EQ(a.triangleMaterial[2], 2);

  // A side without normals gets computed ones.
  TriangleMesh c = makeQuad();
  TriangleMesh d = makeQuad();
  d.normals.clear();
  appendMesh(c, d);
  ASSERT_EQ(c.normals.size(), 8u);
  EXPECT_NEAR(glm::distance(c.normals[7], {0, 1, 0}), 0, 1e-6);
}

TEST(MeshMeasure, BoundsIgnoreUnreferencedVertices) {
  TriangleMesh quad = makeQuad();
  quad.positions.emplace_back(100.0f, 100.0f, 100.0f);
  EXPECT_EQ(meshBounds(quad).hi, glm::vec3(0.5f, 0.0f, 0.5f));
  EXPECT_TRUE(MeshBounds{}.empty());
}

// The second UV set follows the vertices through merging (padded with (0, 0) where a side has
// none), transforms, validation and the removal of degenerate triangles.
TEST(AppendMesh, SecondUvSetIsKeptLikeTheFirst) {
  TriangleMesh a = makeQuad();
  TriangleMesh b = makeQuad();
  b.uvs1.assign(b.positions.size(), glm::vec2(0.25f, 0.75f));
  appendMesh(a, b);
  ASSERT_EQ(a.uvs1.size(), 8u);
  EXPECT_EQ(a.uvs1[0], glm::vec2(0.0f));
  EXPECT_EQ(a.uvs1[7], glm::vec2(0.25f, 0.75f));
  transformMesh(a, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
  EXPECT_EQ(a.uvs1[7], glm::vec2(0.25f, 0.75f));  // UVs are not spatial
  a.triangles.push_back({0, 0, 1});               // degenerate
  validateMesh(a, "merged");
  removeDegenerateTriangles(a);
  EXPECT_EQ(a.triangles.size(), 4u);
  EXPECT_EQ(a.uvs1.size(), a.positions.size());
  a.uvs1.pop_back();
  test::expectInputError([&] { validateMesh(a, "short"); }, {"short", "7 uvs1"});
  a.uvs1.push_back(glm::vec2(std::numeric_limits<float>::quiet_NaN()));
  test::expectInputError([&] { validateMesh(a, "nan"); }, {"vertex 7", "non-finite uv1"});
}

}  // namespace
}  // namespace tessera
