// EmbreeScene's 16-ray packets, partly filled (count 1..16), must give what single rays give, on
// every Embree kernel width: the AVX-512 kernels take the packet as it is, narrower ones (AVX2,
// SSE) split it or stream it, and then check the rays of every lane, off lanes included (these
// aborted in Debian's Embree, whose assertions are on, until the off lanes were filled).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "tessera/geometry/shapes.h"
#include "tessera/renderer/render/embree_scene.h"

#include "embree_kernel_widths.h"

namespace tessera {
namespace {

Scene boxAndSphere() {
  Scene scene;
  Shape box;
  box.mesh = makeBox();
  box.triangleMaterial.assign(box.mesh.triangles.size(), 0);
  Shape sphere;
  sphere.mesh = makeSphere(24, 12);
  for (glm::vec3& p : sphere.mesh.positions) p = 0.4f * p + glm::vec3(1.2f, 0.0f, 0.0f);
  sphere.triangleMaterial.assign(sphere.mesh.triangles.size(), 0);
  scene.shapes = {box, sphere};
  scene.materials.resize(1);
  return scene;
}

// Rays from a shell around the shapes towards random points near them: about half hit.
std::vector<Ray> randomRays(int n) {
  std::mt19937 rng(11u);
  std::uniform_real_distribution<float> uni(-1.0f, 1.0f);
  std::vector<Ray> rays(static_cast<size_t>(n));
  for (Ray& r : rays) {
    glm::vec3 o;
    do o = glm::vec3(uni(rng), uni(rng), uni(rng));
    while (glm::dot(o, o) < 0.1f);
    r.origin = 4.0f * glm::normalize(o);
    const glm::vec3 target(1.5f * uni(rng), 1.2f * uni(rng), 1.2f * uni(rng));
    r.direction = glm::normalize(target - r.origin);
    r.tMax = std::numeric_limits<float>::infinity();
  }
  return rays;
}

class EmbreePackets : public ::testing::TestWithParam<std::string> {};

TEST_P(EmbreePackets, PartialPacketsMatchSingleRays) {
  const Scene scene = boxAndSphere();
  const EmbreeScene embree(scene, 1, kMinQuadShapeTriangles, GetParam());
  const std::vector<Ray> rays = randomRays(16 * 17 / 2 * 3);
  size_t next = 0, hitsSeen = 0;
  for (int round = 0; round < 3; ++round) {
    for (int count = 1; count <= EmbreeScene::kPacketSize; next += size_t(count++)) {
      const Ray* packet = rays.data() + next;
      RayHit hits[EmbreeScene::kPacketSize];
      bool found[EmbreeScene::kPacketSize];
      embree.intersectPacket(packet, count, /*coherent=*/round == 0, hits, found);
      // Shadow rays stopping short of the single-ray hit (unblocked) or beyond it (blocked).
      Ray shadows[EmbreeScene::kPacketSize];
      bool expectBlocked[EmbreeScene::kPacketSize];
      for (int i = 0; i < count; ++i) {
        RayHit single;
        const bool hit = embree.intersect(packet[i], single);
        ASSERT_EQ(found[i], hit) << "count " << count << " lane " << i;
        shadows[i] = packet[i];
        expectBlocked[i] = hit && i % 2 == 0;
        if (hit) {
          ++hitsSeen;
          EXPECT_NEAR(hits[i].t, single.t, 1e-4f * single.t);
          EXPECT_EQ(hits[i].shape, single.shape);
          shadows[i].tMax = expectBlocked[i] ? 2.0f * single.t : 0.5f * single.t;
        }
      }
      bool blocked[EmbreeScene::kPacketSize];
      embree.occludedPacket(shadows, count, /*coherent=*/false, blocked);
      for (int i = 0; i < count; ++i) {
        EXPECT_EQ(blocked[i], expectBlocked[i]) << "count " << count << " lane " << i;
      }
    }
  }
  EXPECT_GT(hitsSeen, rays.size() / 4);
}

INSTANTIATE_TEST_SUITE_P(KernelWidths, EmbreePackets, test::embreeKernelWidths(),
                         test::embreeKernelWidthName);

}  // namespace
}  // namespace tessera
