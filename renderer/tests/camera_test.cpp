// Camera (label: unit): the centre ray looks at look_at; corners span the field of view.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/renderer/render/camera.h"

namespace tessera {
namespace {

TEST(Camera, CentreRayLooksAtTarget) {
  CameraDesc d;
  d.position = {1, 2, 3};
  d.lookAt = {1, 2, -7};
  d.width = 200;
  d.height = 100;
  const Camera cam(d);
  const Ray r = cam.generateRay({100.0f, 50.0f}, {0.5f, 0.5f});
  EXPECT_NEAR(r.direction.z, -1.0f, 1e-6f);
  EXPECT_EQ(r.origin, d.position);
}

TEST(Camera, TopEdgeIsHalfTheVerticalFieldOfView) {
  CameraDesc d;
  d.position = {0, 0, 0};
  d.lookAt = {0, 0, -1};
  d.fovYDegrees = 60.0f;
  d.width = d.height = 100;
  const Camera cam(d);
  const Ray r = cam.generateRay({50.0f, 0.0f}, {0.5f, 0.5f});
  EXPECT_NEAR(std::atan2(r.direction.y, -r.direction.z), glm::radians(30.0f), 1e-5f);
}

TEST(Camera, ThinLensRaysConvergeOnThePlaneOfFocus) {
  CameraDesc d;
  d.position = {0, 0, 0};
  d.lookAt = {0, 0, -4};
  d.aperture = 0.2f;
  const Camera cam(d);
  const Ray a = cam.generateRay({100.0f, 80.0f}, {0.1f, 0.9f});
  const Ray b = cam.generateRay({100.0f, 80.0f}, {0.8f, 0.3f});
  const glm::vec3 pa = a.origin + a.direction * ((-4.0f - a.origin.z) / a.direction.z);
  const glm::vec3 pb = b.origin + b.direction * ((-4.0f - b.origin.z) / b.direction.z);
  EXPECT_NEAR(glm::length(pa - pb), 0.0f, 1e-4f);
  EXPECT_NE(a.origin, b.origin);
}

// Lens shift moves the window parallel to the image plane: with shift (0.25, 0) on a 2:1 image
// the centre pixel sees what the unshifted camera sees a quarter of the width to the right (the
// larger side), and the ray differentials stay one pixel's step.
TEST(Camera, ShiftMovesTheWindowWithoutTurningTheCamera) {
  CameraDesc d;
  d.position = {0, 0, 0};
  d.lookAt = {0, 0, -1};
  d.fovYDegrees = 40.0f;
  d.width = 200;
  d.height = 100;
  const Camera plain(d);
  d.shift = {0.25f, -0.1f};
  const Camera shifted(d);
  const Ray a = shifted.generateRay({100.0f, 50.0f}, {0.5f, 0.5f});
  // x: a quarter of the width (50 pixels) right; y: a tenth of the width (20 pixels) down.
  const Ray b = plain.generateRay({150.0f, 70.0f}, {0.5f, 0.5f});
  EXPECT_NEAR(glm::length(a.direction - b.direction), 0.0f, 1e-6f);
  RayDifferential rdA, rdB;
  shifted.generateRayDifferential({100.0f, 50.0f}, {0.5f, 0.5f}, 1.0f, rdA);
  plain.generateRayDifferential({150.0f, 70.0f}, {0.5f, 0.5f}, 1.0f, rdB);
  EXPECT_NEAR(glm::length(rdA.dDirectionDx - rdB.dDirectionDx), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(rdA.dDirectionDy - rdB.dDirectionDy), 0.0f, 1e-6f);
}

// Clipping planes lie across the view axis: an off-axis ray starts and ends farther along itself.
TEST(Camera, ClipPlanesAreDistancesAlongTheViewAxis) {
  CameraDesc d;
  d.position = {0, 0, 0};
  d.lookAt = {0, 0, -1};
  d.fovYDegrees = 90.0f;
  d.width = d.height = 100;
  d.clipNear = 2.0f;
  d.clipFar = 10.0f;
  const Camera cam(d);
  const Ray r = cam.generateRay({100.0f, 50.0f}, {0.5f, 0.5f});  // 45 degrees to the right
  EXPECT_NEAR(r.origin.z, -2.0f, 1e-5f);
  EXPECT_NEAR(r.origin.x, 2.0f, 1e-5f);
  EXPECT_NEAR(r.tMax, 8.0f * std::sqrt(2.0f), 1e-4f);
  RayDifferential rd;
  const Ray c = cam.generateRayDifferential({50.0f, 50.0f}, {0.5f, 0.5f}, 1.0f, rd);
  EXPECT_NEAR(c.origin.z, -2.0f, 1e-6f);
  EXPECT_NEAR(glm::length(rd.dOriginDx - 2.0f * rd.dDirectionDx), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace tessera
