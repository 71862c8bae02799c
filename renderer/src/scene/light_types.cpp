// Parsing and validation of each light kind (light_types.h).
#include "tessera/renderer/scene/light_types.h"
#include "tessera/renderer/scene/scene_limits.h"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {

void requireNonNegative(JsonObject& o, const glm::vec3& power) {
  if (power.x < 0 || power.y < 0 || power.z < 0) o.fail("", "light power must be >= 0");
}

glm::vec3 requireDirection(JsonObject& o) {
  const glm::vec3 d = o.requireVec3("direction");
  requireWithin(o, "direction", d, kMaxSceneCoordinate);  // its length must not overflow
  if (glm::length(d) < 1e-8f) o.fail("direction", "must be non-zero");
  return glm::normalize(d);
}

}  // namespace

PointLight PointLight::parse(JsonObject& o, const ParseContext&) {
  PointLight l;
  l.position = o.requireVec3("position");
  requireWithin(o, "position", l.position, kMaxSceneCoordinate);
  l.intensity = o.requireVec3("intensity");
  requireNonNegative(o, l.intensity);
  return l;
}

SpotLight SpotLight::parse(JsonObject& o, const ParseContext&) {
  SpotLight l;
  l.position = o.requireVec3("position");
  requireWithin(o, "position", l.position, kMaxSceneCoordinate);
  l.direction = requireDirection(o);
  l.intensity = o.requireVec3("intensity");
  l.outerConeDegrees = o.getFloat("outer_cone_angle_deg", l.outerConeDegrees);
  l.innerConeDegrees = o.getFloat("inner_cone_angle_deg", l.innerConeDegrees);
  if (!(l.outerConeDegrees > 0.0f && l.outerConeDegrees <= 90.0f))
    o.fail("outer_cone_angle_deg", "must be in (0, 90]");
  if (!(l.innerConeDegrees >= 0.0f && l.innerConeDegrees < l.outerConeDegrees))
    o.fail("inner_cone_angle_deg", "must be >= 0 and less than outer_cone_angle_deg");
  l.falloff = o.getChoice("falloff", "gltf", {"gltf", "cycles"}) == "cycles" ? SpotFalloff::Cycles
                                                                             : SpotFalloff::Gltf;
  l.radius = o.getFloat("radius", l.radius);
  if (!(l.radius >= 0.0f && l.radius <= kMaxSceneCoordinate))
    o.fail("radius", "must be >= 0 and at most 1e7");
  requireNonNegative(o, l.intensity);
  return l;
}

float SpotLight::angleScale() const {
  const float cosInner = std::cos(glm::radians(innerConeDegrees));
  const float cosOuter = std::cos(glm::radians(outerConeDegrees));
  return 1.0f / std::max(0.001f, cosInner - cosOuter);
}

float SpotLight::angleOffset() const {
  return -std::cos(glm::radians(outerConeDegrees)) * angleScale();
}

DirectionalLight DirectionalLight::parse(JsonObject& o, const ParseContext&) {
  DirectionalLight l;
  l.direction = requireDirection(o);
  l.irradiance = o.requireVec3("irradiance");
  l.angularRadiusDegrees = o.getFloat("angular_radius_deg", 0.0);
  if (l.angularRadiusDegrees < 0 || l.angularRadiusDegrees > 90) {
    o.fail("angular_radius_deg", "must be in [0, 90]");
  }
  requireNonNegative(o, l.irradiance);
  return l;
}

EnvironmentLightDesc EnvironmentLightDesc::parse(JsonObject& o, const ParseContext& context) {
  EnvironmentLightDesc l;
  if (o.has("file")) {
    l.file = context.resolve(requireFileName(o, "file"));
    l.radiance = o.getVec3("radiance", glm::vec3(1.0f));
  } else {
    l.radiance = o.requireVec3("radiance");
  }
  l.rotationDegrees = o.getFloat("rotation_deg", 0.0);
  requireNonNegative(o, l.radiance);
  return l;
}

}  // namespace tessera
