// Watertight test: rays aimed from outside and from inside at a closed displaced
// shape — at its patch seams (control-edge boundaries, including UV seams and edges between
// faces of different adaptive rates) and at random directions — must all hit it.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <random>

#include "tessera/geometry/displacement.h"
#include "tessera/geometry/subdivision.h"
#include "tessera/renderer/render/embree_scene.h"
#include "tessera/renderer/render/ray.h"

namespace tessera {
namespace {

std::shared_ptr<const tex::Texture> heightTexture(const std::vector<float>& h, int size) {
  return tex::Texture::fromPixels(size, size, 1, h.data(), tex::TextureDesc{});
}

// Closed displaced cube-sphere, control face index stored as the triangle "material".
TriangleMesh displacedSphere(const SubdivisionDesc& desc, const CameraProjection* camera,
                             TessellationStats& stats) {
  ControlMesh sphere = makeControlCubeSphere(4);
  for (size_t f = 0; f < sphere.faceCount(); ++f) sphere.faceMaterial.push_back(int32_t(f));
  const int size = 128;
  const DisplacementLayer layers[2] = {
      {heightTexture(makeBrickHeightMap(size, 8), size), 0, 0.06f, 0.5f, {}},
      {heightTexture(makeStoneHeightMap(size, 6, 7u), size), 0, 0.04f, 0.5f, {}}};
  return tessellate(sphere, glm::mat4(1.0f), desc, layers, camera, "watertight", &stats);
}

struct Leaks {
  size_t rays = 0, misses = 0;
};

struct Target {
  glm::vec3 point, normal;
};

// Points on triangle edges that separate two control faces (the patch seams), just off the
// vertices (rays aimed exactly at a vertex defeat even Embree's robust test, which is
// watertight along edges), with the interpolated vertex normal.
std::vector<Target> seamTargets(const TriangleMesh& mesh, size_t maxEdges) {
  std::vector<Target> targets;
  std::vector<std::pair<uint32_t, uint32_t>> seams;
  // Edges on a patch boundary have their two triangles in different control faces; at UV seams
  // the two sides even use different vertex indices, so match edges by position.
  struct Side {
    int32_t face;
  };
  std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, Side> sides;
  const auto key = [&](uint32_t i) {
    const glm::vec3& p = mesh.positions[i];
    return std::array<float, 3>{p.x, p.y, p.z};
  };
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      auto ka = key(a), kb = key(b);
      if (kb < ka) std::swap(ka, kb), std::swap(a, b);
      auto [it, inserted] = sides.try_emplace({ka, kb}, Side{mesh.triangleMaterial[t]});
      if (!inserted && it->second.face != mesh.triangleMaterial[t]) seams.emplace_back(a, b);
    }
  }
  const size_t stride = std::max<size_t>(1, seams.size() / maxEdges);
  for (size_t i = 0; i < seams.size(); i += stride) {
    const auto [ia, ib] = seams[i];
    const glm::vec3 a = mesh.positions[ia], b = mesh.positions[ib];
    for (float s : {0.01f, 0.25f, 0.5f}) {
      targets.push_back(
          {a + s * (b - a), glm::normalize(glm::mix(mesh.normals[ia], mesh.normals[ib], s))});
    }
  }
  return targets;
}

// Topological and orientation checks: edges matched by position, all triangles facing out.
void expectClosedAndOutward(const TriangleMesh& mesh) {
  std::map<std::pair<std::array<float, 3>, std::array<float, 3>>, int> directed;
  const auto key = [&](uint32_t i) {
    const glm::vec3& p = mesh.positions[i];
    return std::array<float, 3>{p.x, p.y, p.z};
  };
  size_t inward = 0;
  for (const glm::uvec3& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{key(t[k]), key(t[(k + 1) % 3])}];
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    if (glm::dot(glm::cross(b - a, c - a), a + b + c) <= 0.0f) {
      ++inward;
    }
  }
  size_t open = 0;
  for (const auto& [edge, count] : directed) {
    if (count != 1 || !directed.count({edge.second, edge.first})) ++open;
  }
  EXPECT_EQ(open, 0u);
  EXPECT_EQ(inward, 0u);
}

Leaks shootRays(const TriangleMesh& mesh, size_t maxSeamEdges) {
  expectClosedAndOutward(mesh);
  // The renderer's own Embree scene: robust traversal (RTC_SCENE_FLAG_ROBUST), so rays aimed
  // exactly at shared edges are not lost and any miss is a crack in the tessellation.
  Scene scene;
  scene.shapes.emplace_back();
  scene.shapes[0].mesh = mesh;
  const EmbreeScene embree(scene, 1);
  Leaks leaks;
  const auto shoot = [&](const glm::vec3& origin, const glm::vec3& target) {
    Ray ray;
    ray.origin = origin;
    ray.direction = glm::normalize(target - origin);
    ++leaks.rays;
    RayHit hit;
    if (!embree.intersect(ray, hit)) ++leaks.misses;
  };
  std::mt19937 rng(1234u);
  std::uniform_real_distribution<float> uni(-1.0f, 1.0f);
  const auto randomUnit = [&] {
    glm::vec3 d;
    do d = glm::vec3(uni(rng), uni(rng), uni(rng));
    while (glm::dot(d, d) > 1.0f || glm::dot(d, d) < 1e-4f);
    return glm::normalize(d);
  };
  // Seam targets: from outside (3 units away, within ~20 degrees of the surface normal, so the
  // ray crosses the surface instead of grazing a silhouette) and from inside (near the centre).
  for (const Target& target : seamTargets(mesh, maxSeamEdges)) {
    shoot(target.point + 3.0f * glm::normalize(target.normal + 0.35f * randomUnit()), target.point);
    shoot(0.3f * uni(rng) * randomUnit(), target.point);
  }
  // Random directions from random interior points.
  for (int i = 0; i < 4000; ++i) shoot(0.5f * uni(rng) * randomUnit(), randomUnit());
  return leaks;
}

TEST(Watertight, UniformDisplacedSphereHasNoLeaks) {
  SubdivisionDesc desc;
  desc.level = 4;
  TessellationStats stats;
  const TriangleMesh mesh = displacedSphere(desc, nullptr, stats);
  EXPECT_GT(stats.seamVertices, 0u);  // UV seams are part of the test
  const Leaks leaks = shootRays(mesh, 3000);
  EXPECT_GT(leaks.rays, 10000u);
  EXPECT_EQ(leaks.misses, 0u) << "of " << leaks.rays << " rays";
}

TEST(Watertight, AdaptiveRatesWithCameraCloseToOneSideHaveNoLeaks) {
  SubdivisionDesc desc;
  desc.adaptive = true;
  desc.maxEdgePixels = 6.0f;
  desc.maxLevel = 6;
  const CameraProjection camera{{0.0f, 0.3f, 1.3f}, 50.0f, 300};
  TessellationStats stats;
  const TriangleMesh mesh = displacedSphere(desc, &camera, stats);
  EXPECT_GE(stats.maxEdgeRate, 4 * stats.minEdgeRate)
      << stats.minEdgeRate;  // near side dense, far side coarse
  const Leaks leaks = shootRays(mesh, 3000);
  EXPECT_GT(leaks.rays, 10000u);
  EXPECT_EQ(leaks.misses, 0u) << "of " << leaks.rays << " rays";
}

}  // namespace
}  // namespace tessera
