// Control meshes: built-ins, validation errors and the polygon-preserving OBJ reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tessera/core/error.h"
#include "tessera/geometry/control_mesh.h"

namespace tessera {
namespace {

std::string errorOf(const ControlMesh& m) {
  try {
    validateControlMesh(m, "shapes[0]");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ControlMesh twoQuads() {
  ControlMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}, {1, 0, 1}, {2, 0, 1}};
  m.faceVertexCounts = {4, 4};
  m.faceVertexIndices = {0, 3, 4, 1, 1, 4, 5, 2};
  return m;
}

TEST(ControlMesh, BuiltinsAreValidAndClosed) {
  for (int n : {1, 2, 5}) {
    const ControlMesh s = makeControlCubeSphere(n);
    EXPECT_EQ(errorOf(s), "");
    EXPECT_EQ(s.positions.size(), size_t(6 * n * n + 2));  // closed: V = F + 2
    EXPECT_EQ(s.faceCount(), size_t(6 * n * n));
    for (const glm::vec3& p : s.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
  }
  EXPECT_EQ(errorOf(makeControlCube()), "");
  const ControlMesh plane = makeControlPlane(3);
  EXPECT_EQ(errorOf(plane), "");
  EXPECT_EQ(plane.positions.size(), 16u);
  // Counter-clockwise from +Y.
  const auto& p = plane.positions;
  const auto& f = plane.faceVertexIndices;
  EXPECT_GT(glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]).y, 0.0f);
}

TEST(ControlMesh, ValidationNamesTheProblem) {
  EXPECT_EQ(errorOf(twoQuads()), "");
  ControlMesh m = twoQuads();
  m.faceVertexIndices[1] = 0;
  EXPECT_NE(errorOf(m).find("uses vertex 0 twice"), std::string::npos);
  m = twoQuads();
  m.faceVertexCounts = {2, 4, 2};
  EXPECT_NE(errorOf(m).find("degenerate face 0 with 2 vertices"), std::string::npos);
  m = twoQuads();
  m.faceVertexIndices[7] = 9;
  EXPECT_NE(errorOf(m).find("refers to vertex 9"), std::string::npos);
  m = twoQuads();  // second quad reversed: edge (1, 4) used twice in the same direction
  m.faceVertexIndices = {0, 3, 4, 1, 2, 5, 4, 1};
  EXPECT_NE(errorOf(m).find("inconsistent winding"), std::string::npos);
  m = twoQuads();  // a third face on edge (1, 4)
  m.positions.push_back({1, 1, 0.5f});
  m.faceVertexCounts.push_back(3);
  m.faceVertexIndices.insert(m.faceVertexIndices.end(), {1, 4, 6});
  EXPECT_NE(errorOf(m).find("non-manifold edge"), std::string::npos);
  m = twoQuads();
  m.positions[2].x = std::nanf("");
  EXPECT_NE(errorOf(m).find("non-finite"), std::string::npos);
  m = twoQuads();
  m.uvs = {{0, 0}};
  m.uvIndices = {0, 0, 0};
  EXPECT_NE(errorOf(m).find("UV indices"), std::string::npos);
  m = twoQuads();
  m.holes = {5};
  EXPECT_NE(errorOf(m).find("hole"), std::string::npos);
}

TEST(ControlMesh, ObjKeepsPolygonsUvsAndTags) {
  const auto path = std::filesystem::temp_directory_path() / "tessera_control_mesh_test.obj";
  {
    std::ofstream obj(path);
    obj << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
           "f 1/1 2/2 3/3 4/4\nf 2/1 5/2 6/3 3/4\n"
           "t crease 2/1 1 2 3.5\nt corner 1/1 0 10\nt hole 1/0 1\n";
  }
  const ControlMesh m = loadControlMeshObj(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(m.faceVertexCounts, (std::vector<uint32_t>{4, 4}));
  EXPECT_EQ(m.faceVertexIndices, (std::vector<uint32_t>{0, 1, 2, 3, 1, 4, 5, 2}));
  ASSERT_EQ(m.uvIndices.size(), 8u);
  EXPECT_EQ(m.uvs[m.uvIndices[2]], glm::vec2(1.0f, 0.0f));  // v flipped: top row is v = 0
  ASSERT_EQ(m.creases.size(), 1u);
  EXPECT_EQ(m.creases[0].v0, 1u);
  EXPECT_FLOAT_EQ(m.creases[0].sharpness, 3.5f);
  ASSERT_EQ(m.corners.size(), 1u);
  EXPECT_EQ(m.holes, (std::vector<uint32_t>{1}));
}

TEST(ControlMesh, ObjErrors) {
  EXPECT_THROW(loadControlMeshObj("/nonexistent/mesh.obj"), InputError);
  const auto path = std::filesystem::temp_directory_path() / "tessera_control_mesh_bad.obj";
  {
    std::ofstream obj(path);
    obj << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
           "f 1 2 3\nf 1 2 4\nf 1 2 5\n";  // edge 1-2 in three faces
  }
  try {
    loadControlMeshObj(path.string());
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("edge"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tessera
