#include "tessera/geometry/mesh_validate.h"

#include "tessera/geometry/shapes.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tessera {
namespace {

using test::expectInputError;

// A strip of `n` unit quads: 2n + 2 vertices, 2n triangles, all attributes present.
TriangleMesh strip(int n) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < 2; ++j) {
      m.positions.emplace_back(static_cast<float>(i), static_cast<float>(j), 0.0f);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
      m.uvs.emplace_back(0.0f, 0.0f);
      m.colors.emplace_back(1.0f);
    }
  }
  for (uint32_t i = 0; i < static_cast<uint32_t>(n); ++i) {
    m.triangles.emplace_back(2 * i, 2 * i + 2, 2 * i + 3);
    m.triangles.emplace_back(2 * i, 2 * i + 3, 2 * i + 1);
  }
  return m;
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(ValidateMesh, AcceptsGoodMeshes) {
  EXPECT_NO_THROW(validateMesh(strip(19), "strip"));
  EXPECT_NO_THROW(validateMesh(makeSphere(), "sphere"));
}

TEST(ValidateMesh, RejectsNonFiniteAttributes) {
  TriangleMesh m = strip(19);
  m.positions[12].y = kNaN;
  expectInputError([&] { validateMesh(m, "scene.json: mesh 'a'"); },
                   {"scene.json: mesh 'a': vertex 12 has a non-finite position"});
  m = strip(19);
  m.normals[3].x = kInf;
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: vertex 3 has a non-finite normal"});
  m = strip(19);
  m.uvs[7].y = -kInf;
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: vertex 7 has a non-finite uv"});
  m = strip(19);
  m.colors[39].z = kNaN;
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: vertex 39 has a non-finite color"});
}

TEST(ValidateMesh, RejectsZeroLengthNormal) {
  TriangleMesh m = strip(2);
  m.normals[1] = glm::vec3(0.0f);
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: vertex 1 has a zero-length normal"});
}

TEST(ValidateMesh, RejectsOutOfRangeIndices) {
  TriangleMesh m = strip(19);  // 40 vertices
  m.triangles[5].z = 99;
  expectInputError([&] { validateMesh(m, "ctx"); },
                   {"ctx: triangle 5 references vertex 99 but the mesh has 40 vertices"});
}

TEST(ValidateMesh, RejectsWrongAttributeSizes) {
  TriangleMesh m = strip(19);
  m.normals.pop_back();
  expectInputError([&] { validateMesh(m, "ctx"); },
                   {"ctx: the mesh has 40 positions but 39 normals"});
  m = strip(19);
  m.uvs.resize(41);
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: the mesh has 40 positions but 41 uvs"});
  m = strip(19);
  m.colors.resize(1);
  expectInputError([&] { validateMesh(m, "ctx"); }, {"40 positions but 1 colors"});
  m = strip(19);
  m.triangleMaterial.assign(3, -1);
  expectInputError([&] { validateMesh(m, "ctx"); },
                   {"ctx: the mesh has 38 triangles but 3 per-triangle material entries"});
}

TEST(ValidateMesh, RejectsBadMaterialIndex) {
  TriangleMesh m = strip(2);
  m.importedMaterials.resize(2);
  m.triangleMaterial = {-1, 0, 1, 2};
  expectInputError([&] { validateMesh(m, "ctx"); },
                   {"ctx: triangle 3 uses material 2 but the mesh has 2 imported materials"});
}

TEST(ValidateMesh, RejectsEmptyMeshes) {
  expectInputError([] { validateMesh(TriangleMesh{}, "ctx"); }, {"ctx: the mesh has no vertices"});
  TriangleMesh m = strip(1);
  m.triangles.clear();
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: the mesh has no triangles"});
}

TEST(ValidateMesh, RejectsMeshesWhoseTrianglesAllHaveZeroArea) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}};
  m.triangles = {{0, 1, 2}, {1, 2, 3}, {0, 0, 3}};  // collinear, collinear, repeated index
  expectInputError([&] { validateMesh(m, "ctx"); }, {"ctx: every triangle has zero area"});
}

TEST(ValidateMesh, DropsIndividualDegenerateTrianglesSilently) {
  TriangleMesh m = strip(3);
  m.importedMaterials.resize(2);
  m.triangleMaterial = {0, 1, 0, 1, 0, 1};
  m.triangles.insert(m.triangles.begin() + 1, glm::uvec3(0, 2, 4));  // collinear bottom edge
  m.triangleMaterial.insert(m.triangleMaterial.begin() + 1, 0);
  m.triangles.emplace_back(5, 5, 1);  // repeated vertex
  m.triangleMaterial.push_back(1);
  EXPECT_NO_THROW(validateMesh(m, "ctx"));
  EXPECT_TRUE(isDegenerateTriangle(m, 1));
  EXPECT_FALSE(isDegenerateTriangle(m, 0));

  EXPECT_EQ(removeDegenerateTriangles(m), 2u);
  const TriangleMesh expected = strip(3);
  ASSERT_EQ(m.triangles.size(), expected.triangles.size());
  for (size_t t = 0; t < m.triangles.size(); ++t) EXPECT_EQ(m.triangles[t], expected.triangles[t]);
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{0, 1, 0, 1, 0, 1}));
}

TEST(ValidateMesh, ThinButRealTrianglesAreKept) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1000, 0, 0}, {500, 0.01f, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_FALSE(isDegenerateTriangle(m, 0));
  EXPECT_NO_THROW(sanitizeMesh(m, "ctx"));
  EXPECT_EQ(m.triangles.size(), 1u);
}

}  // namespace
}  // namespace tessera
