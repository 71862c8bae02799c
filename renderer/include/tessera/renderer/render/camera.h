// Perspective camera with an optional thin lens. Pixel (0, 0) is the top-left corner of the
// image; a pixel sample position is given in continuous raster coordinates.
#pragma once

#include <glm/glm.hpp>

#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/render/ray.h"
#include "tessera/renderer/scene/scene_desc.h"

namespace tessera {

class Camera {
 public:
  explicit Camera(const CameraDesc& desc);

  // raster: continuous pixel coordinates; lens: uniform [0,1)^2 (unused for a pinhole).
  Ray generateRay(const glm::vec2& raster, const glm::vec2& lens) const;
  // The same ray with its differentials for one-pixel steps in x and y (same lens point),
  // scaled by `scale` (see differentialScale()).
  Ray generateRayDifferential(const glm::vec2& raster, const glm::vec2& lens, float scale,
                              RayDifferential& rd) const;
  // pbrt-v4's approximation of dp/dx, dp/dy at a point p with normal n anywhere in the scene:
  // the footprint of a camera ray with the per-pixel angular spread reaching p, projected on
  // the tangent plane. Returns false when the plane is edge-on to the camera.
  bool approximateDpDxy(const glm::vec3& p, const glm::vec3& n, float scale, glm::vec3& dpdx,
                        glm::vec3& dpdy) const;
  // Whether generateRay reads its lens point (a thin lens, not a pinhole).
  bool usesLens() const { return lensRadius_ > 0.0f; }
  // Distance along the camera's forward axis (for the depth AOV).
  float viewDepth(const glm::vec3& p) const { return glm::dot(p - position_, forward_); }
  const glm::vec3& forward() const { return forward_; }

 private:
  glm::vec3 position_, forward_, right_, up_;
  float tanHalfY_, tanHalfX_;
  glm::vec2 shift_;    // image-plane offset of the window at unit distance (lens shift)
  float pixelSpread_;  // image-plane extent of one pixel at unit distance
  float width_, height_;
  float lensRadius_, focusDistance_;
  float clipNear_, clipFar_;  // distances along the view axis (CameraDesc::clipNear / clipFar)
  // Moves a camera ray's origin to the near clipping plane and ends it at the far one.
  void clip(Ray& ray) const;
};

}  // namespace tessera
