// The alpha filters of EmbreeScene on every Embree kernel width: 16-ray packets make the same
// decisions as single rays (the blend decision depends only on the ray and the triangle), a
// mask below its cutoff removes the surface for intersection and occlusion alike, a blended
// surface is seen by about alpha of the rays, and an opaque scene gets no filter at all.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "tessera/geometry/shapes.h"
#include "tessera/renderer/render/alpha.h"
#include "tessera/renderer/render/embree_scene.h"

#include "embree_kernel_widths.h"

namespace tessera {
namespace {

// A unit sphere of material 0, of the given alpha mode and constant alpha.
Scene sphereScene(AlphaMode mode, float alpha) {
  Scene scene;
  Shape sphere;
  sphere.mesh = makeSphere(24, 12);
  sphere.triangleMaterial.assign(sphere.mesh.triangles.size(), 0);
  scene.shapes = {sphere};
  scene.materials.resize(1);
  scene.materials[0].layers.emplace_back();
  scene.materials[0].alpha.mode = mode;
  scene.materials[0].alpha.alpha.value = alpha;
  return scene;
}

// Rays from random points on a sphere of radius 4 through random points within radius 0.5 of
// the centre: every ray crosses the unit sphere twice.
std::vector<Ray> raysThroughTheSphere(int n) {
  std::mt19937 rng(5u);
  std::normal_distribution<float> normal;
  const auto direction = [&] {
    return glm::normalize(glm::vec3(normal(rng), normal(rng), normal(rng)));
  };
  std::vector<Ray> rays(static_cast<size_t>(n));
  for (Ray& r : rays) {
    r.origin = 4.0f * direction();
    r.direction = glm::normalize(0.5f * direction() - r.origin);
  }
  return rays;
}

class EmbreeAlpha : public ::testing::TestWithParam<std::string> {};

TEST_P(EmbreeAlpha, PacketsDecideAsSingleRays) {
  const Scene scene = sphereScene(AlphaMode::Blend, 0.5f);
  const EmbreeScene embree(scene, 1, kMinQuadShapeTriangles, GetParam());
  const std::vector<Ray> rays = raysThroughTheSphere(16 * 40);
  int through = 0;
  for (size_t start = 0; start < rays.size(); start += 16) {
    RayHit hits[16];
    bool found[16], blocked[16];
    embree.intersectPacket(rays.data() + start, 16, false, hits, found);
    embree.occludedPacket(rays.data() + start, 16, false, blocked);
    for (int i = 0; i < 16; ++i) {
      const Ray& ray = rays[start + size_t(i)];
      RayHit single;
      ASSERT_EQ(embree.intersect(ray, single), found[i]);
      EXPECT_EQ(embree.occluded(ray.origin, ray.direction, ray.tMax), blocked[i]);
      EXPECT_EQ(blocked[i], found[i]);  // a ray is blocked iff some hit exists
      if (!found[i]) {
        ++through;
        continue;
      }
      EXPECT_EQ(hits[i].triangle, single.triangle);
      EXPECT_NEAR(hits[i].t, single.t, 1e-4f * single.t);
    }
  }
  // Each crossing is seen with probability 1/2: the ray passes both with probability 1/4.
  // Binomial standard deviation over 640 rays: sqrt(640 * 1/4 * 3/4) ~ 11; 4 of them.
  EXPECT_NEAR(through, 160, 44);
}

TEST_P(EmbreeAlpha, MaskBelowCutoffRemovesTheSurface) {
  const Scene scene = sphereScene(AlphaMode::Mask, 0.3f);  // cutoff 0.5
  const EmbreeScene embree(scene, 1, kMinQuadShapeTriangles, GetParam());
  const std::vector<Ray> rays = raysThroughTheSphere(32);
  RayHit hits[16];
  bool found[16], blocked[16];
  embree.intersectPacket(rays.data(), 16, true, hits, found);
  embree.occludedPacket(rays.data() + 16, 16, false, blocked);
  for (int i = 0; i < 16; ++i) {
    EXPECT_FALSE(found[i]);
    EXPECT_FALSE(blocked[i]);
    RayHit single;
    EXPECT_FALSE(embree.intersect(rays[size_t(i)], single));
  }
}

TEST_P(EmbreeAlpha, OpaqueSceneHasNoFilterAndMayUseQuads) {
  Scene scene = sphereScene(AlphaMode::Opaque, 0.0f);  // alpha 0, but opaque: ignored
  EXPECT_FALSE(shapeHasAlpha(scene, scene.shapes[0]));
  const EmbreeScene opaque(scene, 1, /*minQuadShapeTriangles=*/1, GetParam());
  EXPECT_GT(opaque.quadCount(0), 0u);
  RayHit hit;
  EXPECT_TRUE(opaque.intersect(raysThroughTheSphere(1)[0], hit));
  // The same shape masked stays a triangle geometry (its hits are triangles for the filter).
  scene.materials[0].alpha.mode = AlphaMode::Mask;
  scene.materials[0].alpha.alpha.value = 1.0f;
  const EmbreeScene masked(scene, 1, 1, GetParam());
  EXPECT_EQ(masked.quadCount(0), 0u);
  EXPECT_TRUE(masked.intersect(raysThroughTheSphere(1)[0], hit));
}

INSTANTIATE_TEST_SUITE_P(KernelWidths, EmbreeAlpha, test::embreeKernelWidths(),
                         test::embreeKernelWidthName);

}  // namespace
}  // namespace tessera
