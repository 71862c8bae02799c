// The renderer's side of each light kind (scene/light_types.h and Scene::emitters): the flat
// record LightSampler keeps per light, each kind's record + power estimate (makeLight), and
// each kind's sampling, inline, dispatched by lights::sampleLight's switch on the record's kind
// (no virtual calls, no allocation per sample).
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "tessera/core/frame.h"
#include "tessera/core/math.h"
#include "tessera/core/sampling.h"
#include "tessera/renderer/render/environment_light.h"
#include "tessera/renderer/scene/light_types.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

struct LightSample {
  glm::vec3 direction{0.0f};  // unit, from the shading point towards the light
  float distance = 0.0f;      // to the light point (infinity for distant lights)
  glm::vec3 radiance{0.0f};   // arriving radiance (or intensity / d² for point lights)
  float pdf = 0.0f;           // solid angle, selection probability included
  bool delta = false;         // point light / sharp directional: no MIS
};

// SpotDisk: a spot light with a radius (scene/light_types.h), a disc facing the shading point.
enum class LightRecordKind : uint8_t { Point, Spot, Directional, Environment, Triangle, SpotDisk };

// One light as the sampler stores it; which fields matter depends on the kind.
struct LightRecord {
  LightRecordKind kind = LightRecordKind::Point;
  glm::vec3 position{0.0f};   // point, spot, spot disc (its centre)
  glm::vec3 direction{0.0f};  // directional: towards the light; spot: where it points
  glm::vec3 power{0.0f};      // intensity, radiance (spot disc: on the axis) or emission
  glm::vec3 p0{0.0f}, e1{0.0f}, e2{0.0f}, normal{0.0f};  // triangle
  float area = 0.0f;                                     // triangle, spot disc
  float radius = 0.0f;                                   // spot disc
  float cosMax = 1.0f;                                   // directional cone
  float spotScale = 0.0f, spotOffset = 0.0f;  // spot falloff: clamp(cos θ · scale + offset)²
  bool cyclesFalloff = false;                 // spot: cos θ · smoothstep of that clamp instead
};

// A record and its power estimate (relative selection weight; the scene radius sizes
// distant lights).
struct LightEntry {
  LightRecord record;
  float weight = 0.0f;
};

LightEntry makeLight(const PointLight& d, float sceneRadius);
LightEntry makeLight(const SpotLight& d, float sceneRadius);
LightEntry makeLight(const DirectionalLight& d, float sceneRadius);
LightEntry makeLight(const AreaEmitter& e);
// The environment's weight needs its sampler (built by LightSampler from the scene's map).
LightEntry makeEnvironmentLight(float averageLuminance, float sceneRadius);

namespace lights {

// Towards a point at `position`: direction, distance and 1 / d²; false at the point itself.
inline bool towardsPoint(const glm::vec3& position, const glm::vec3& p, LightSample& out,
                         float& invDistance2) {
  const glm::vec3 d = position - p;
  const float dist2 = glm::dot(d, d);
  if (dist2 <= 0.0f) return false;
  const float invDistance = fastRsqrt(dist2);
  out.distance = dist2 * invDistance;
  out.direction = d * invDistance;
  invDistance2 = invDistance * invDistance;
  return true;
}

// Whether sampling the light reads its 2-D random point: not for a point, a spot or a sharp
// directional light, whose direction and radiance from a shading point are fixed.
inline bool drawsPoint(const LightRecord& l) {
  switch (l.kind) {
    case LightRecordKind::Point:
    case LightRecordKind::Spot:
      return false;
    case LightRecordKind::Directional:
      return l.cosMax < 1.0f;
    default:
      return true;
  }
}

inline bool samplePoint(const LightRecord& l, const glm::vec3& p, LightSample& out) {
  float invDistance2 = 0.0f;
  if (!towardsPoint(l.position, p, out, invDistance2)) return false;
  out.radiance = l.power * invDistance2;
  out.pdf = 1.0f;
  out.delta = true;
  return true;
}

// A spot's angular falloff (SpotLight::falloff) at cos θ from its axis, given
// a = clamp(cos θ · scale + offset, 0, 1): glTF's a² or Cycles' cos θ · a² (3 − 2a).
inline float spotFalloff(const LightRecord& l, float cosTheta, float a) {
  return l.cyclesFalloff ? cosTheta * (a * a * (3.0f - 2.0f * a)) : a * a;
}

// A point light times its spot falloff; false outside the outer cone.
inline bool sampleSpot(const LightRecord& l, const glm::vec3& p, LightSample& out) {
  float invDistance2 = 0.0f;
  if (!towardsPoint(l.position, p, out, invDistance2)) return false;
  const float cosTheta = -glm::dot(out.direction, l.direction);
  const float a = std::clamp(cosTheta * l.spotScale + l.spotOffset, 0.0f, 1.0f);
  if (a <= 0.0f) return false;
  out.radiance = l.power * (invDistance2 * spotFalloff(l, cosTheta, a));
  out.pdf = 1.0f;
  out.delta = true;
  return true;
}

// The spot falloff of a spot disc towards the unit direction `emitted` (from the disc point
// to the receiver), as sampleSpot evaluates it.
inline float spotDiscFalloff(const LightRecord& l, const glm::vec3& emitted) {
  const float cosTheta = glm::dot(emitted, l.direction);
  const float a = std::clamp(cosTheta * l.spotScale + l.spotOffset, 0.0f, 1.0f);
  return spotFalloff(l, cosTheta, a);
}

// A uniform point on the spot's disc, which faces p (Cycles 3.4 samples its spot and point
// lights with a size so). The falloff is evaluated along the direction from the chosen disc
// point to p, as Cycles does; the solid-angle pdf is d² / (cos_light · area) with
// cos_light = |p − centre| / d (the disc lies in the plane through the centre normal to it).
inline bool sampleSpotDisk(const LightRecord& l, const glm::vec3& p, const glm::vec2& u,
                           LightSample& out) {
  const glm::vec3 towardsP = p - l.position;
  const float centreDistance = glm::length(towardsP);
  if (!(centreDistance > 0.0f)) return false;
  const glm::vec3 n = towardsP * (1.0f / centreDistance);
  const Frame f = Frame::fromNormal(n);
  const glm::vec2 disc = sampleUniformDisk(u) * l.radius;
  const glm::vec3 q = l.position + f.toWorld({disc.x, disc.y, 0.0f});
  const glm::vec3 d = q - p;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return false;
  const float dist = std::sqrt(dist2);
  out.direction = d * (1.0f / dist);
  const float falloff = spotDiscFalloff(l, -out.direction);
  if (falloff <= 0.0f) return false;
  const float cosLight = centreDistance / dist;
  out.distance = dist;
  out.radiance = l.power * falloff;
  out.pdf = dist2 / (cosLight * l.area);
  out.delta = false;
  return true;
}

// A ray from `origin` along the unit `direction` against a spot disc (facing the origin):
// whether it hits it before tMax, and then the distance, the radiance the disc sends back along
// the ray and sampleSpotDisk's solid-angle pdf of that direction (selection not included).
inline bool hitSpotDisk(const LightRecord& l, const glm::vec3& origin, const glm::vec3& direction,
                        float tMax, float& t, glm::vec3& radiance, float& pdf) {
  const glm::vec3 towardsOrigin = origin - l.position;
  const float centreDistance = glm::length(towardsOrigin);
  if (!(centreDistance > 0.0f)) return false;
  const float cosLight = -glm::dot(direction, towardsOrigin) / centreDistance;
  if (!(cosLight > 0.0f)) return false;
  t = centreDistance / cosLight;
  if (!(t < tMax)) return false;
  const glm::vec3 offset = origin + t * direction - l.position;
  if (glm::dot(offset, offset) > l.radius * l.radius) return false;
  const float falloff = spotDiscFalloff(l, -direction);
  if (falloff <= 0.0f) return false;
  radiance = l.power * falloff;
  pdf = t * t / (cosLight * l.area);
  return true;
}

inline bool sampleDirectional(const LightRecord& l, const glm::vec2& u, LightSample& out) {
  out.distance = std::numeric_limits<float>::infinity();
  if (l.cosMax >= 1.0f) {
    out.direction = l.direction;
    out.radiance = l.power;
    out.pdf = 1.0f;
    out.delta = true;
    return true;
  }
  // Uniform direction in the cone around the light direction.
  const float cosTheta = 1.0f - u.x * (1.0f - l.cosMax);
  const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  const float phi = 2.0f * kPi * u.y;
  const Frame f = Frame::fromNormal(l.direction);
  out.direction = f.toWorld({sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta});
  out.radiance = l.power;
  out.pdf = 1.0f / (2.0f * kPi * (1.0f - l.cosMax));
  // Only next-event estimation reaches this light (BSDF rays never count it): no MIS.
  out.delta = true;
  return true;
}

// The barycentrics (of vertices 1 and 2) of a uniform point on a triangle from two uniform
// numbers (square-root parametrisation, Turk 1990).
inline glm::vec2 uniformTriangleBarycentrics(const glm::vec2& u) {
  const float su = std::sqrt(u.x);
  return {1.0f - su, u.y * su};
}

// A uniform point on the triangle; the radiance is the record's (LightSampler::sample
// multiplies in an emission texture).
inline bool sampleTriangle(const LightRecord& l, const glm::vec3& p, const glm::vec2& u,
                           LightSample& out) {
  const glm::vec2 b = uniformTriangleBarycentrics(u);
  const float b1 = b.x, b2 = b.y;
  const glm::vec3 q = l.p0 + b1 * l.e1 + b2 * l.e2;
  const glm::vec3 d = q - p;
  const float dist2 = glm::dot(d, d);
  if (dist2 <= 0.0f) return false;
  const float dist = std::sqrt(dist2);
  out.direction = d * (1.0f / dist);
  const float cosLight = -glm::dot(out.direction, l.normal);
  if (cosLight <= 0.0f) return false;  // back side of a one-sided emitter
  out.distance = dist;
  out.radiance = l.power;
  out.pdf = dist2 / (cosLight * l.area);
  out.delta = false;
  return true;
}

// Next-event sample of light `l` from p (u: two uniform numbers; `environment`: the scene's
// environment sampler, for an Environment record). Step 2 of LightSampler::sample, after the
// light's selection; false when the light sends nothing towards p. Always inline (once per path
// vertex; GCC's size heuristics would otherwise call it out of line).
[[gnu::always_inline]] inline bool sampleLight(const LightRecord& l,
                                               const EnvironmentLight* environment,
                                               const glm::vec3& p, const glm::vec2& u,
                                               LightSample& out) {
  switch (l.kind) {
    case LightRecordKind::Point:
      return samplePoint(l, p, out);
    case LightRecordKind::Spot:
      return sampleSpot(l, p, out);
    case LightRecordKind::Directional:
      return sampleDirectional(l, u, out);
    case LightRecordKind::Environment:
      out.radiance = environment->sample(u, &out.direction, &out.pdf);
      out.distance = std::numeric_limits<float>::infinity();
      out.delta = false;
      return out.pdf > 0.0f;
    case LightRecordKind::Triangle:
      return sampleTriangle(l, p, u, out);
    case LightRecordKind::SpotDisk:
      return sampleSpotDisk(l, p, u, out);
  }
  return false;
}

}  // namespace lights

}  // namespace tessera
