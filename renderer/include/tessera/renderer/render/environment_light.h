// Infinite environment light: constant radiance, or an equirectangular image importance-
// sampled by luminance (times sin(theta), so that the density is uniform in solid angle per
// unit of luminance). Mapping: u = 0.5 + atan2(x, -z) / 2pi, v = acos(y) / pi (v = 0 is +Y).
#pragma once

#include <glm/glm.hpp>

#include <memory>

#include "tessera/renderer/render/distribution.h"
#include "tessera/texturing/texture.h"

namespace tessera {

class EnvironmentLight {
 public:
  EnvironmentLight(const glm::vec3& radiance, std::shared_ptr<const tex::Texture> map,
                   float rotationDegrees);

  glm::vec3 radiance(const glm::vec3& direction) const;
  // Samples a direction towards the environment; returns its radiance, sets the solid-angle pdf.
  glm::vec3 sample(const glm::vec2& u, glm::vec3* direction, float* pdf) const;
  float pdf(const glm::vec3& direction) const;
  // Average radiance luminance, for choosing between lights.
  float averageLuminance() const { return averageLuminance_; }

 private:
  glm::vec2 toUv(const glm::vec3& worldDir) const;
  glm::vec3 fromUv(const glm::vec2& uv) const;

  glm::vec3 scale_;
  std::shared_ptr<const tex::Texture> map_;
  float cosRot_, sinRot_;
  Distribution2D distribution_;
  float averageLuminance_ = 0.0f;
};

}  // namespace tessera
