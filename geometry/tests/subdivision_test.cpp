// Uniform refinement against OpenSubdiv's own counts and limit positions, Bfr boundary order,
// constant displacement, adaptive rates, budget, holes and input errors.
#include <gtest/gtest.h>
#include <opensubdiv/bfr/tessellation.h>
#include <opensubdiv/far/primvarRefiner.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>

#include "subdivision_detail.h"
#include "tessera/core/error.h"
#include "tessera/geometry/subdivision.h"

namespace tessera {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Bfr = OpenSubdiv::Bfr;

// A primvar for Far::PrimvarRefiner.
struct Point3 {
  glm::vec3 p{0.0f};
  void Clear() { p = glm::vec3(0.0f); }
  void AddWithWeight(const Point3& src, float w) { p += w * src.p; }
};

// Limit positions of OpenSubdiv's uniform refinement of `mesh` to `level` (Far reference).
std::vector<glm::vec3> farLimitPositions(const ControlMesh& mesh, int level, int& faces) {
  auto refiner =
      subdivision_detail::createRefiner(mesh, SubdivisionDesc::Scheme::CatmullClark, "t");
  Far::TopologyRefiner::UniformOptions options(level);
  options.fullTopologyInLastLevel = true;  // Limit() needs the last level's full topology
  refiner->RefineUniform(options);
  std::vector<Point3> all(size_t(refiner->GetNumVerticesTotal()));
  for (size_t i = 0; i < mesh.positions.size(); ++i) all[i].p = mesh.positions[i];
  Far::PrimvarRefiner primvar(*refiner);
  Point3* src = all.data();
  for (int l = 1; l <= level; ++l) {
    Point3* dst = src + refiner->GetLevel(l - 1).GetNumVertices();
    primvar.Interpolate(l, src, dst);
    src = dst;
  }
  std::vector<Point3> limit(size_t(refiner->GetLevel(level).GetNumVertices()));
  Point3* dstLimit = limit.data();
  primvar.Limit(src, dstLimit);
  faces = refiner->GetLevel(level).GetNumFaces();
  std::vector<glm::vec3> out;
  for (const Point3& q : limit) out.push_back(q.p);
  return out;
}

ControlMesh cubeWithoutUvs() {
  ControlMesh m = makeControlCube();
  m.uvs.clear();
  m.uvIndices.clear();
  return m;
}

class UniformCube : public ::testing::TestWithParam<int> {};

TEST_P(UniformCube, MatchesOpenSubdivCountsAndLimitPositions) {
  const int level = GetParam();
  const ControlMesh cube = cubeWithoutUvs();
  SubdivisionDesc desc;
  desc.level = level;
  const TriangleMesh mesh = tessellate(cube, glm::mat4(1.0f), desc, {}, nullptr);
  int farFaces = 0;
  const std::vector<glm::vec3> reference = farLimitPositions(cube, level, farFaces);
  // Closed quad mesh: 6 * 4^N faces and V = F + 2 vertices; two triangles per quad.
  EXPECT_EQ(farFaces, 6 << (2 * level));
  EXPECT_EQ(reference.size(), size_t(farFaces + 2));
  ASSERT_EQ(mesh.positions.size(), reference.size());
  EXPECT_EQ(mesh.triangles.size(), size_t(2 * farFaces));
  // Every tessellated vertex is one of OpenSubdiv's limit points, each used exactly once.
  std::vector<int> used(reference.size(), 0);
  float worst = 0.0f;
  for (const glm::vec3& p : mesh.positions) {
    size_t best = 0;
    for (size_t i = 1; i < reference.size(); ++i) {
      if (glm::distance(p, reference[i]) < glm::distance(p, reference[best])) best = i;
    }
    worst = std::max(worst, glm::distance(p, reference[best]));
    ++used[best];
  }
  EXPECT_LT(worst, 1e-5f) << "level " << level;
  for (int u : used) EXPECT_EQ(u, 1);
}

INSTANTIATE_TEST_SUITE_P(Levels, UniformCube, ::testing::Values(1, 2, 3, 4));

TEST(Subdivision, BfrBoundaryCoordinatesRunCornerThenEdge) {
  // The tessellator relies on this order: corner i, then the interior points of edge i.
  const int rates[4] = {3, 1, 4, 2};
  const Bfr::Parameterization quad(OpenSubdiv::Sdc::SCHEME_CATMARK, 4);
  Bfr::Tessellation pattern(quad, 4, rates, Bfr::Tessellation::Options().SetFacetSize(3));
  std::vector<float> boundary(size_t(pattern.GetNumBoundaryCoords()) * 2);
  pattern.GetBoundaryCoords(boundary.data());
  ASSERT_EQ(pattern.GetNumBoundaryCoords(), 10);
  int offset = 0;
  for (int i = 0; i < 4; ++i) {
    float corner[2];
    pattern.GetVertexCoord(i, corner);
    EXPECT_EQ(boundary[2 * offset], corner[0]);
    EXPECT_EQ(boundary[2 * offset + 1], corner[1]);
    std::vector<float> edge(size_t(rates[i] - 1) * 2 + 2);
    pattern.GetEdgeCoords(i, edge.data());
    for (int k = 0; k < rates[i] - 1; ++k) {
      EXPECT_EQ(boundary[2 * (offset + 1 + k)], edge[2 * k]);
      EXPECT_EQ(boundary[2 * (offset + 1 + k) + 1], edge[2 * k + 1]);
    }
    offset += rates[i];
  }
}

// Constant-valued single-channel texture.
std::shared_ptr<const tex::Texture> constantTexture(float value) {
  const std::vector<float> pixels(16, value);
  return tex::Texture::fromPixels(4, 4, 1, pixels.data(), tex::TextureDesc{});
}

TEST(Displacement, ConstantHeightMovesEveryVertexAlongItsNormal) {
  const ControlMesh sphere = makeControlCubeSphere(3);
  SubdivisionDesc desc;
  desc.level = 3;
  const TriangleMesh base = tessellate(sphere, glm::mat4(1.0f), desc, {}, nullptr);
  // Two layers: (0.75 - 0.5) * 0.2 + (0.25 - 0.5) * -0.1 = 0.075.
  const DisplacementLayer layers[2] = {{constantTexture(0.75f), 0, 0.2f, 0.5f, {}},
                                       {constantTexture(0.25f), 0, -0.1f, 0.5f, {}}};
  const TriangleMesh displaced = tessellate(sphere, glm::mat4(1.0f), desc, layers, nullptr);
  ASSERT_EQ(base.positions.size(), displaced.positions.size());
  ASSERT_EQ(base.triangles, displaced.triangles);
  for (size_t i = 0; i < base.positions.size(); ++i) {
    const glm::vec3 moved = displaced.positions[i] - base.positions[i];
    EXPECT_NEAR(glm::length(moved), 0.075f, 1e-5f) << i;
    EXPECT_GT(glm::dot(moved, base.normals[i]), 0.075f * 0.99999f) << i;
  }
}

TEST(Displacement, ObjectToWorldAppliesAfterDisplacement) {
  const ControlMesh plane = makeControlPlane(2);
  SubdivisionDesc desc;
  desc.level = 2;
  const DisplacementLayer layer{constantTexture(1.0f), 0, 0.1f, 0.5f, {}};
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0)) *
                      glm::scale(glm::mat4(1.0f), glm::vec3(4.0f));
  const TriangleMesh mesh = tessellate(plane, m, desc, {&layer, 1}, nullptr);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_NEAR(mesh.positions[i].y, 2.0f + 4.0f * 0.05f, 1e-5f);
    EXPECT_NEAR(mesh.normals[i].y, 1.0f, 1e-5f);
  }
}

// Every undirected edge of `mesh` used by exactly two triangles, in opposite directions.
void expectClosedManifold(const TriangleMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const glm::uvec3& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  size_t open = 0;
  for (const auto& [edge, count] : directed) {
    if (count != 1 || !directed.count({edge.second, edge.first})) ++open;
  }
  EXPECT_EQ(open, 0u);
}

TEST(Subdivision, AdaptiveRatesVaryAndStayClosed) {
  ControlMesh sphere = makeControlCubeSphere(4);
  sphere.uvs.clear();
  sphere.uvIndices.clear();
  SubdivisionDesc desc;
  desc.adaptive = true;
  desc.maxEdgePixels = 4.0f;
  desc.maxLevel = 6;
  const CameraProjection camera{{0.0f, 0.0f, 1.6f}, 60.0f, 200};
  TessellationStats stats;
  const TriangleMesh mesh = tessellate(sphere, glm::mat4(1.0f), desc, {}, &camera, "t", &stats);
  EXPECT_LT(stats.minEdgeRate * 4, stats.maxEdgeRate);
  EXPECT_GE(stats.maxEdgeRate, 32);
  expectClosedManifold(mesh);
}

TEST(Subdivision, BudgetScalesRatesDown) {
  SubdivisionDesc desc;
  desc.level = 6;
  desc.triangleBudget = 5000;
  TessellationStats stats;
  const TriangleMesh mesh =
      tessellate(makeControlCube(), glm::mat4(1.0f), desc, {}, nullptr, "t", &stats);
  EXPECT_TRUE(stats.budgetLimited);
  EXPECT_LE(mesh.triangles.size(), 5000u);
  EXPECT_GT(mesh.triangles.size(), 1000u);
}

TEST(Subdivision, HolesAndCreases) {
  ControlMesh cube = makeControlCube();
  SubdivisionDesc desc;
  desc.level = 2;
  const size_t full = tessellate(cube, glm::mat4(1.0f), desc, {}, nullptr).triangles.size();
  cube.holes = {0};
  EXPECT_EQ(tessellate(cube, glm::mat4(1.0f), desc, {}, nullptr).triangles.size(), full * 5 / 6);
  // All 12 edges infinitely sharp: the limit surface is the cube itself.
  cube.holes.clear();
  const auto& fv = cube.faceVertexIndices;
  for (size_t f = 0; f < 6; ++f) {
    for (size_t i = 0; i < 4; ++i)
      cube.creases.push_back({fv[4 * f + i], fv[4 * f + (i + 1) % 4], 10.0f});
  }
  const TriangleMesh sharp = tessellate(cube, glm::mat4(1.0f), desc, {}, nullptr);
  for (const glm::vec3& p : sharp.positions) {
    const float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    EXPECT_NEAR(m, 0.5f, 1e-5f);
  }
}

TEST(Subdivision, LoopAndBilinear) {
  // A tetrahedron under Loop: level 2 gives 4 * 16 triangles, closed.
  ControlMesh tet;
  tet.positions = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
  tet.faceVertexCounts = {3, 3, 3, 3};
  tet.faceVertexIndices = {0, 1, 3, 0, 2, 1, 0, 3, 2, 1, 2, 3};
  SubdivisionDesc desc;
  desc.scheme = SubdivisionDesc::Scheme::Loop;
  desc.level = 2;
  const TriangleMesh loop = tessellate(tet, glm::mat4(1.0f), desc, {}, nullptr);
  EXPECT_EQ(loop.triangles.size(), 64u);
  expectClosedManifold(loop);
  desc.scheme = SubdivisionDesc::Scheme::Bilinear;
  const TriangleMesh flat = tessellate(makeControlCube(), glm::mat4(1.0f), desc, {}, nullptr);
  for (const glm::vec3& p : flat.positions) {
    EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 0.5f, 1e-6f);
  }
}

// Runs `f` and expects an InputError whose message contains `needle`.
template <class F>
void expectInputError(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error, expected: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Subdivision, InputErrors) {
  const ControlMesh cube = makeControlCube();
  const SubdivisionDesc desc;
  const DisplacementLayer layer{constantTexture(0.5f), 0, 1.0f, 0.5f, {}};
  const std::vector<DisplacementLayer> six(6, layer);
  const glm::mat4 id(1.0f);
  expectInputError([&] { tessellate(cube, id, desc, six, nullptr, "shapes[1]"); },
                   "shapes[1].displacement: at most 5 layers, got 6");
  expectInputError(
      [&] {
        tessellate(cubeWithoutUvs(), id, desc, {&layer, 1}, nullptr);
      },
      "no texture coordinates");
  DisplacementLayer badChannel = layer;
  badChannel.channel = 4;
  expectInputError([&] { tessellate(cube, id, desc, {&badChannel, 1}, nullptr); }, ".channel");
  SubdivisionDesc loop;
  loop.scheme = SubdivisionDesc::Scheme::Loop;
  expectInputError([&] { tessellate(cube, id, loop, {}, nullptr); }, "loop needs triangles");
  SubdivisionDesc adaptive;
  adaptive.adaptive = true;
  expectInputError([&] { tessellate(cube, id, adaptive, {}, nullptr); }, "needs a camera");
  SubdivisionDesc deep;
  deep.level = 13;
  expectInputError([&] { tessellate(cube, id, deep, {}, nullptr); }, "level: must be 0..12");
  SubdivisionDesc::Scheme scheme;
  EXPECT_FALSE(parseSubdivisionScheme("doo-sabin", scheme));
  EXPECT_TRUE(parseSubdivisionScheme("loop", scheme));
  EXPECT_EQ(std::string(subdivisionSchemeName(scheme)), "loop");
}

}  // namespace
}  // namespace tessera
