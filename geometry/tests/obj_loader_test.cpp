#include "tessera/geometry/obj_loader.h"

#include "tessera/geometry/mesh_loader.h"
#include "tessera/geometry/mesh_measure.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace tessera {
namespace {

using test::expectInputError;
using test::ScratchDir;

// A quad (material "wood") and a triangle (material "lamp") with colours, UVs and normals.
constexpr const char* kColouredObj = R"(# test
mtllib scene.mtl
v 0 0 0 1 0 0
v 1 0 0 0 1 0
v 1 1 0 0 0 1
v 0 1 0 1 1 1
v 2 0 0 0.5 0.5 0.5
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.25 0.75
vn 0 0 1
o panel
usemtl wood
f 1/1/1 2/2/1 3/3/1 4/4/1
o lamp
usemtl lamp
f 2/2/1 5/5/1 3/3/1
)";

constexpr const char* kMtl = R"(newmtl wood
Kd 0.6 0.4 0.2
map_Kd textures/wood grain.png
newmtl lamp
Kd 0 0 0
Ke 10 9 8
)";

TEST(LoadObj, MaterialsColoursAndFlippedUvs) {
  ScratchDir dir;
  dir.write("scene.mtl", kMtl);
  std::vector<std::string> warnings;
  const TriangleMesh m = loadObj(dir.write("scene.obj", kColouredObj), &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();

  // 2 + 1 triangles over 5 distinct (position, normal, uv) corners.
  ASSERT_EQ(m.triangles.size(), 3u);
  ASSERT_EQ(m.positions.size(), 5u);
  ASSERT_EQ(m.normals.size(), 5u);
  ASSERT_EQ(m.uvs.size(), 5u);
  ASSERT_EQ(m.colors.size(), 5u);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 p = m.positions[i];
    EXPECT_EQ(m.normals[i], glm::vec3(0, 0, 1));
    if (p == glm::vec3(0, 0, 0)) {
      EXPECT_EQ(m.colors[i], glm::vec3(1, 0, 0));
      EXPECT_EQ(m.uvs[i], glm::vec2(0, 1));  // OBJ v = 0 (bottom) becomes v = 1
    }
    if (p == glm::vec3(0, 1, 0)) {
      EXPECT_EQ(m.uvs[i], glm::vec2(0, 0));
    }
    if (p == glm::vec3(2, 0, 0)) {
      EXPECT_EQ(m.colors[i], glm::vec3(0.5f));
      EXPECT_EQ(m.uvs[i], glm::vec2(0.25f, 0.25f));
    }
  }
  // Materials in MTL order; per-face assignment.
  ASSERT_EQ(m.importedMaterials.size(), 2u);
  const ImportedMaterial& wood = m.importedMaterials[0];
  EXPECT_EQ(wood.name, "wood");
  EXPECT_EQ(wood.diffuse, glm::vec3(0.6f, 0.4f, 0.2f));
  EXPECT_EQ(wood.emission, glm::vec3(0.0f));
  EXPECT_EQ(wood.diffuseMap, dir.file("textures/wood grain.png"));
  const ImportedMaterial& lamp = m.importedMaterials[1];
  EXPECT_EQ(lamp.emission, glm::vec3(10, 9, 8));
  EXPECT_TRUE(lamp.diffuseMap.empty());
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{0, 0, 1}));
  // The quad is triangulated with its winding (normal +Z) preserved.
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 ng =
        glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    EXPECT_GT(ng.z, 0.0f);
  }
}

TEST(LoadObj, DeduplicatesByIndexTriple) {
  ScratchDir dir;
  // Two triangles share an edge with identical triples; corner 1 also appears with another UV.
  const std::string path = dir.write("dedup.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 1\n"
                                     "f 1/1 2/1 3/1\nf 2/1 4/1 3/1\nf 1/2 2/2 4/2\n");
  const TriangleMesh m = loadObj(path);
  EXPECT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.positions.size(), 7u);  // 4 with uv 1, 3 with uv 2
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.colors.empty());  // no vertex colours in the file
  EXPECT_EQ(m.uvs.size(), 7u);
  EXPECT_EQ(m.triangles[0].y, m.triangles[1].x);
  EXPECT_EQ(m.triangles[0].z, m.triangles[1].z);
  EXPECT_NE(m.triangles[2].x, m.triangles[0].x);
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{-1, -1, -1}));
}

TEST(LoadObj, PartialColoursAndNormalsAreDropped) {
  ScratchDir dir;
  std::vector<std::string> warnings;
  const std::string path = dir.write("partial.obj",
                                     "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                     "f 1//1 2//1 3//1\nf 2 4 3\n");
  const TriangleMesh m = loadObj(path, &warnings);
  EXPECT_TRUE(m.colors.empty());
  EXPECT_TRUE(m.normals.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("normals"), std::string::npos) << warnings[0];
  EXPECT_EQ(warnings[0].rfind(path, 0), 0u) << warnings[0];
}

// A missing material library is an error naming the file, line and path looked for, unless the
// scene overrides the file's materials: then it is a warning and the default material stays.
TEST(LoadObj, MissingMtlIsAnErrorUnlessMaterialsAreOverridden) {
  ScratchDir dir;
  const std::string path =
      dir.write("nomtl.obj",
                "# no library\nmtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n");
  expectInputError([&] { loadObj(path); }, {path + ":2:", "material library 'absent.mtl' not found",
                                            dir.file("absent.mtl")});
  std::vector<std::string> warnings;
  const TriangleMesh m = loadObj(path, &warnings, ObjMaterialUse::Overridden);
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_TRUE(m.importedMaterials.empty());
  EXPECT_EQ(m.triangleMaterial, (std::vector<int32_t>{-1}));
  EXPECT_FALSE(warnings.empty());
  // The names of one line are alternatives (as tinyobjloader reads them): one found is enough.
  dir.write("found.mtl", "newmtl x\nKd 1 0 0\n");
  const std::string either =
      dir.write("either.obj", "mtllib absent.mtl found.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadObj(either, &warnings).importedMaterials.size(), 1u);
}

TEST(LoadObj, Errors) {
  ScratchDir dir;
  const std::string missing = dir.file("nope.obj");
  expectInputError([&] { loadObj(missing); }, {missing, "not found"});
  expectInputError([&] { loadObj(dir.file("")); }, {"not a regular file"});
  // Index 0 is invalid in OBJ: tinyobjloader's parse error is passed on.
  const std::string zero = dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expectInputError([&] { loadObj(zero); }, {zero, "cannot parse OBJ"});
  // Out-of-range index: tinyobjloader only warns, we refuse.
  const std::string range = dir.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  expectInputError([&] { loadObj(range, nullptr); }, {range, "references vertex 9", "has 3"});
  // Nothing but collinear triangles.
  const std::string flat = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  expectInputError([&] { loadObj(flat); }, {flat, "every triangle has zero area"});
  // No faces at all.
  const std::string empty = dir.write("empty.obj", "v 0 0 0\n");
  expectInputError([&] { loadObj(empty); }, {empty, "no vertices"});
}

TEST(LoadObj, NumbersAreCheckedLineByLine) {
  ScratchDir dir;
  // Every form a finite OBJ number takes: signs, exponents, no leading digit, comments, tabs,
  // an optional w, CRLF line ends.
  const std::string good =
      dir.write("good.obj",
                "# comment v nan\nv +1.5e-3 -2 .5 1 # w\r\nv\t1 0 0\nv 0 1E2 0\nvt 0.5 -0.25\n"
                "vn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n");
  EXPECT_EQ(loadObj(good).triangles.size(), 1u);
  for (const char* bad : {"v 0 0 nan\n", "v 0 inf 0\n", "v 0 -infinity 0\n", "v 1.0.0 0 0\n",
                          "v 0 0 0x\n", "vt 0.5 NaN\n", "vn 1e40 0 0\n"}) {
    const std::string path =
        dir.write("bad.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n") + bad + "f 1 2 3\n");
    expectInputError([&] { loadObj(path); }, {path + ":4:", "non-finite or malformed"});
  }
}

TEST(LoadMesh, DispatchesOnExtension) {
  ScratchDir dir;
  const std::string path = dir.write("UPPER.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadMesh(path).triangles.size(), 1u);
  const std::string ply = dir.write("mesh.ply", "ply\n");
  expectInputError([&] { loadMesh(ply); }, {ply, "unsupported mesh format '.ply'"});
}

TEST(LoadObj, DebianCornellBox) {
  const std::string path = "/usr/share/doc/embree3/models/cornell_box.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not installed";
  std::vector<std::string> warnings;
  const TriangleMesh m = loadObj(path, &warnings);
  // 17 quads (the light's and front wall's faces are commented out in the file).
  EXPECT_EQ(m.triangles.size(), 34u);
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_TRUE(m.colors.empty());
  ASSERT_EQ(m.importedMaterials.size(), 5u);
  const char* names[] = {"white", "red", "green", "blue", "light"};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(m.importedMaterials[i].name, names[i]);
    EXPECT_EQ(m.importedMaterials[i].emission, glm::vec3(0.0f));  // "light" has Ka 20, no Ke
  }
  EXPECT_EQ(m.importedMaterials[1].diffuse, glm::vec3(1, 0, 0));
  const MeshBounds b = meshBounds(m);
  EXPECT_EQ(b.lo, glm::vec3(0.0f));
  EXPECT_NEAR(b.hi.x, 556.0f, 1e-3f);
  EXPECT_NEAR(b.hi.y, 548.8f, 1e-3f);
  EXPECT_NEAR(b.hi.z, 559.2f, 1e-3f);
  // Red and green walls are two triangles each.
  EXPECT_EQ(std::count(m.triangleMaterial.begin(), m.triangleMaterial.end(), 1), 2);
  EXPECT_EQ(std::count(m.triangleMaterial.begin(), m.triangleMaterial.end(), 2), 2);
  EXPECT_EQ(std::count(m.triangleMaterial.begin(), m.triangleMaterial.end(), 0), 30);
}

}  // namespace
}  // namespace tessera
