#include "tessera/renderer/render/camera.h"

#include <algorithm>
#include <cmath>

#include "tessera/core/isa.h"
#include "tessera/core/sampling.h"

namespace tessera {

Camera::Camera(const CameraDesc& d)
    : position_(d.position),
      width_(static_cast<float>(d.width)),
      height_(static_cast<float>(d.height)),
      lensRadius_(d.aperture),
      clipNear_(d.clipNear),
      clipFar_(d.clipFar) {
  forward_ = glm::normalize(d.lookAt - d.position);
  right_ = glm::normalize(glm::cross(forward_, d.up));
  up_ = glm::cross(right_, forward_);
  tanHalfY_ = std::tan(glm::radians(d.fovYDegrees) * 0.5f);
  tanHalfX_ = tanHalfY_ * width_ / height_;
  pixelSpread_ = 2.0f * tanHalfY_ / height_;
  // The window's larger side spans 2 tan(half angle) at unit distance.
  shift_ = d.shift * (2.0f * std::max(tanHalfX_, tanHalfY_));
  focusDistance_ = d.focusDistance > 0.0f ? d.focusDistance : glm::length(d.lookAt - d.position);
}

TESSERA_ISA_CLONES Ray Camera::generateRay(const glm::vec2& raster, const glm::vec2& lens) const {
  // Raster -> screen: x in [-1, 1] left to right, y in [-1, 1] bottom to top.
  const float sx = 2.0f * raster.x / width_ - 1.0f;
  const float sy = 1.0f - 2.0f * raster.y / height_;
  const glm::vec3 dir = glm::normalize(forward_ + (sx * tanHalfX_ + shift_.x) * right_ +
                                       (sy * tanHalfY_ + shift_.y) * up_);
  Ray ray;
  if (lensRadius_ <= 0.0f) {
    ray.origin = position_;
    ray.direction = dir;
    clip(ray);
    return ray;
  }
  // Thin lens: aim at the point on the plane of focus, start from a point on the lens disk.
  const float t = focusDistance_ / glm::dot(dir, forward_);
  const glm::vec3 focus = position_ + t * dir;
  const glm::vec2 disk = sampleUniformDisk(lens);
  ray.origin = position_ + lensRadius_ * (disk.x * right_ + disk.y * up_);
  ray.direction = glm::normalize(focus - ray.origin);
  clip(ray);
  return ray;
}

void Camera::clip(Ray& ray) const {
  if (clipNear_ <= 0.0f && std::isinf(clipFar_)) return;
  // Distances along the view axis become distances along the ray by 1 / cos(angle to it).
  const float perAxis = 1.0f / std::max(glm::dot(ray.direction, forward_), 1e-6f);
  ray.origin += ray.direction * (clipNear_ * perAxis);
  ray.tMax = (clipFar_ - clipNear_) * perAxis;
}

Ray Camera::generateRayDifferential(const glm::vec2& raster, const glm::vec2& lens, float scale,
                                    RayDifferential& rd) const {
  if (lensRadius_ <= 0.0f) {
    // Pinhole: the three image-plane directions differ by one pixel step along each axis.
    const glm::vec3 stepX = (2.0f * tanHalfX_ / width_) * right_;
    const glm::vec3 stepY = (-2.0f * tanHalfY_ / height_) * up_;
    const float sx = 2.0f * raster.x / width_ - 1.0f, sy = 1.0f - 2.0f * raster.y / height_;
    const glm::vec3 d =
        forward_ + (sx * tanHalfX_ + shift_.x) * right_ + (sy * tanHalfY_ + shift_.y) * up_;
    Ray ray;
    ray.origin = position_;
    ray.direction = glm::normalize(d);
    rd.valid = true;
    rd.dDirectionDx = (glm::normalize(d + stepX) - ray.direction) * scale;
    rd.dDirectionDy = (glm::normalize(d + stepY) - ray.direction) * scale;
    const glm::vec3 eye = ray.origin;
    clip(ray);
    // A clipped ray starts a distance s along itself: its neighbours' origins differ by about
    // s times their direction differences (the change of s across a pixel is second order).
    const float s = glm::length(ray.origin - eye);
    rd.dOriginDx = rd.dDirectionDx * s;
    rd.dOriginDy = rd.dDirectionDy * s;
    return ray;
  }
  const Ray ray = generateRay(raster, lens);
  const Ray rx = generateRay(raster + glm::vec2(1.0f, 0.0f), lens);
  const Ray ry = generateRay(raster + glm::vec2(0.0f, 1.0f), lens);
  rd.valid = true;
  rd.dOriginDx = (rx.origin - ray.origin) * scale;
  rd.dOriginDy = (ry.origin - ray.origin) * scale;
  rd.dDirectionDx = (rx.direction - ray.direction) * scale;
  rd.dDirectionDy = (ry.direction - ray.direction) * scale;
  return ray;
}

bool Camera::approximateDpDxy(const glm::vec3& p, const glm::vec3& n, float scale, glm::vec3& dpdx,
                              glm::vec3& dpdy) const {
  const glm::vec3 toP = p - position_;
  const float dist = glm::length(toP);
  if (!(dist > 0.0f)) return false;
  const glm::vec3 w = toP / dist;
  // Image-plane axes turned to be perpendicular to the direction towards p.
  glm::vec3 ex = right_ - w * glm::dot(right_, w);
  if (glm::dot(ex, ex) < 1e-12f) ex = glm::cross(w, up_);
  ex = glm::normalize(ex);
  const glm::vec3 ey = glm::cross(ex, w);  // the image-plane up axis, perpendicular to w
  Ray centre;
  centre.origin = position_;
  centre.direction = w;
  RayDifferential rd;
  rd.valid = true;
  rd.dDirectionDx = ex * (pixelSpread_ * scale);
  rd.dDirectionDy = ey * (pixelSpread_ * scale);
  return transferToSurface(centre, rd, p, n, dpdx, dpdy);
}

}  // namespace tessera
