// Each light kind's sampler record and power estimate (lights.h).
#include "tessera/renderer/render/lights.h"

#include <cmath>

#include "tessera/core/math.h"

namespace tessera {

LightEntry makeLight(const PointLight& d, float) {
  LightEntry e;
  e.record.kind = LightRecordKind::Point;
  e.record.position = d.position;
  e.record.power = d.intensity;
  e.weight = 4.0f * kPi * luminance(d.intensity);
  return e;
}

LightEntry makeLight(const SpotLight& d, float) {
  LightEntry e;
  e.record.kind = LightRecordKind::Spot;
  e.record.position = d.position;
  e.record.direction = d.direction;
  e.record.power = d.intensity;
  e.record.spotScale = d.angleScale();
  e.record.spotOffset = d.angleOffset();
  e.record.cyclesFalloff = d.falloff == SpotFalloff::Cycles;
  // Flux: I · 2π ∫ falloff d(cos θ) = I · 2π ((1 − cos inner) + (cos inner − cos outer) / 3)
  // for glTF's falloff (also the selection weight for Cycles', which it is near: only the
  // estimator's variance depends on it).
  const float cosInner = std::cos(glm::radians(d.innerConeDegrees));
  const float cosOuter = std::cos(glm::radians(d.outerConeDegrees));
  e.weight =
      2.0f * kPi * ((1.0f - cosInner) + (cosInner - cosOuter) / 3.0f) * luminance(d.intensity);
  // The disc of area π r² spreads the intensity: radiance intensity / (π r²), the same flux.
  // A disc too small for its area in float stays a point.
  const float area = kPi * d.radius * d.radius;
  if (area >= 1e-24f) {
    e.record.kind = LightRecordKind::SpotDisk;
    e.record.radius = d.radius;
    e.record.area = area;
    e.record.power = d.intensity / area;
  }
  return e;
}

LightEntry makeLight(const DirectionalLight& d, float sceneRadius) {
  LightEntry e;
  e.record.kind = LightRecordKind::Directional;
  e.record.direction = -d.direction;  // towards the light
  const float r = glm::radians(d.angularRadiusDegrees);
  e.record.cosMax = std::cos(r);
  // A uniform disc source of angular radius r delivers E = L π sin²r at normal incidence.
  e.record.power = r > 0.0f ? d.irradiance / (kPi * std::sin(r) * std::sin(r)) : d.irradiance;
  e.weight = kPi * sceneRadius * sceneRadius * luminance(d.irradiance);
  return e;
}

LightEntry makeEnvironmentLight(float averageLuminance, float sceneRadius) {
  LightEntry e;
  e.record.kind = LightRecordKind::Environment;
  e.weight = kPi * kPi * sceneRadius * sceneRadius * averageLuminance;
  return e;
}

LightEntry makeLight(const AreaEmitter& a) {
  LightEntry e;
  e.record.kind = LightRecordKind::Triangle;
  e.record.p0 = a.p0;
  e.record.e1 = a.e1;
  e.record.e2 = a.e2;
  e.record.area = a.area;
  e.record.normal = a.normal;
  e.record.power = a.emission;
  e.weight = kPi * a.area * luminance(a.emission);
  return e;
}

}  // namespace tessera
