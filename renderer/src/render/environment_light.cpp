#include "tessera/renderer/render/environment_light.h"

#include <algorithm>
#include <cmath>

#include "tessera/core/math.h"

namespace tessera {

EnvironmentLight::EnvironmentLight(const glm::vec3& radiance,
                                   std::shared_ptr<const tex::Texture> map, float rotationDegrees)
    : scale_(radiance), map_(std::move(map)) {
  cosRot_ = std::cos(glm::radians(rotationDegrees));
  sinRot_ = std::sin(glm::radians(rotationDegrees));
  if (!map_) {
    averageLuminance_ = luminance(scale_);
    return;
  }
  // Importance: luminance of each texel times sin(theta) of its row centre.
  const int w = map_->width(), h = map_->height();
  std::vector<float> weights(static_cast<std::size_t>(w) * h);
  double sum = 0.0, solidAngle = 0.0;
  for (int y = 0; y < h; ++y) {
    const float sinTheta = std::sin(kPi * (y + 0.5f) / h);
    for (int x = 0; x < w; ++x) {
      const tex::Rgba t = map_->texel(0, x, y);
      const float l = luminance(scale_ * glm::vec3(t.r, t.g, t.b));
      weights[static_cast<std::size_t>(y) * w + x] = l * sinTheta + 1e-7f * sinTheta;
      sum += l * sinTheta;
      solidAngle += sinTheta;
    }
  }
  averageLuminance_ = solidAngle > 0.0 ? static_cast<float>(sum / solidAngle) : 0.0f;
  distribution_ = Distribution2D(weights, w, h);
}

glm::vec2 EnvironmentLight::toUv(const glm::vec3& d) const {
  // Rotate the world direction into the map frame (inverse rotation about +Y).
  const float x = cosRot_ * d.x - sinRot_ * d.z;
  const float z = sinRot_ * d.x + cosRot_ * d.z;
  const float u = 0.5f + std::atan2(x, -z) / (2.0f * kPi);
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
  return {u - std::floor(u), v};
}

glm::vec3 EnvironmentLight::fromUv(const glm::vec2& uv) const {
  const float phi = (uv.x - 0.5f) * 2.0f * kPi;
  const float theta = uv.y * kPi;
  const float s = std::sin(theta);
  const float x = s * std::sin(phi), z = -s * std::cos(phi), y = std::cos(theta);
  return {cosRot_ * x + sinRot_ * z, y, -sinRot_ * x + cosRot_ * z};
}

glm::vec3 EnvironmentLight::radiance(const glm::vec3& direction) const {
  if (!map_) return scale_;
  const glm::vec2 uv = toUv(direction);
  const int x = std::min(static_cast<int>(uv.x * map_->width()), map_->width() - 1);
  const int y = std::min(static_cast<int>(uv.y * map_->height()), map_->height() - 1);
  const tex::Rgba t = map_->texel(0, x, y);
  return scale_ * glm::vec3(t.r, t.g, t.b);
}

glm::vec3 EnvironmentLight::sample(const glm::vec2& u, glm::vec3* direction, float* pdfOut) const {
  if (!map_) {
    // Uniform sphere.
    const float z = 1.0f - 2.0f * u.x;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * kPi * u.y;
    *direction = {r * std::cos(phi), z, r * std::sin(phi)};
    *pdfOut = 1.0f / (4.0f * kPi);
    return scale_;
  }
  float pdfUv = 0.0f;
  const glm::vec2 uv = distribution_.sample(u, &pdfUv);
  *direction = fromUv(uv);
  const float sinTheta = std::sin(uv.y * kPi);
  // Change of variables from the unit square to solid angle: dω = 2π² sinθ du dv.
  *pdfOut = sinTheta > 0.0f ? pdfUv / (2.0f * kPi * kPi * sinTheta) : 0.0f;
  return radiance(*direction);
}

float EnvironmentLight::pdf(const glm::vec3& direction) const {
  if (!map_) return 1.0f / (4.0f * kPi);
  const glm::vec2 uv = toUv(direction);
  const float sinTheta = std::sin(uv.y * kPi);
  return sinTheta > 0.0f ? distribution_.pdf(uv) / (2.0f * kPi * kPi * sinTheta) : 0.0f;
}

}  // namespace tessera
