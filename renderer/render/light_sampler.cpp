#include "render/light_sampler.h"

#include <cmath>

#include "tessera/materials/microfacet.h"

#include "tessera/core/math.h"
#include "tessera/materials/bsdf.h"

namespace tessera {

LightSampler::LightSampler(Scene& scene) {
  const glm::vec3 extent = scene.boundsMax - scene.boundsMin;
  const float radius = std::max(0.5f * glm::length(extent), 1e-3f);
  std::vector<float> weights;
  for (const auto& d : scene.lights) {
    Light l{};
    if (d.type == "point") {
      l.kind = Kind::Point;
      l.position = d.position;
      l.power = d.intensity;
      weights.push_back(4.0f * kPi * luminance(d.intensity));
    } else if (d.type == "directional") {
      l.kind = Kind::Directional;
      l.direction = -d.direction;  // towards the light
      const float r = glm::radians(d.angularRadiusDegrees);
      l.cosMax = std::cos(r);
      // A uniform disc source of angular radius r delivers E = L π sin²r at normal incidence.
      l.power = r > 0.0f ? d.irradiance / (kPi * std::sin(r) * std::sin(r)) : d.irradiance;
      weights.push_back(kPi * radius * radius * luminance(d.irradiance));
    } else {
      l.kind = Kind::Environment;
      environment_ =
          std::make_unique<EnvironmentLight>(d.radiance, scene.environmentMap, d.rotationDegrees);
      environmentIndex_ = static_cast<int>(lights_.size());
      weights.push_back(kPi * kPi * radius * radius * environment_->averageLuminance());
    }
    lights_.push_back(l);
  }
  // Area lights: every triangle of an emissive material.
  for (auto& shape : scene.shapes) {
    shape.triangleEmitter.assign(shape.mesh.triangles.size(), -1);
    for (std::size_t t = 0; t < shape.mesh.triangles.size(); ++t) {
      const Material& m = scene.materials[shape.triangleMaterial[t]];
      if (!m.isEmissive()) continue;
      const glm::uvec3 tri = shape.mesh.triangles[t];
      Light l{};
      l.kind = Kind::Triangle;
      l.p0 = shape.mesh.positions[tri.x];
      l.e1 = shape.mesh.positions[tri.y] - l.p0;
      l.e2 = shape.mesh.positions[tri.z] - l.p0;
      const glm::vec3 c = glm::cross(l.e1, l.e2);
      l.area = 0.5f * glm::length(c);
      if (l.area <= 0.0f) continue;
      l.normal = glm::normalize(c);
      l.power = m.emission;
      shape.triangleEmitter[t] = static_cast<int>(emitterToLight_.size());
      emitterToLight_.push_back(static_cast<int>(lights_.size()));
      lights_.push_back(l);
      weights.push_back(kPi * l.area * luminance(m.emission));
    }
  }
  // A light whose power estimate is zero but which exists still gets a small chance.
  float maxWeight = 0.0f;
  for (float w : weights) maxWeight = std::max(maxWeight, w);
  for (float& w : weights) w = std::max(w, 1e-6f * maxWeight);
  selection_ = Distribution1D(std::move(weights));
  if (selection_.total() <= 0.0f) lights_.clear();
}

bool LightSampler::sampleTriangle(const Light& l, const glm::vec3& p, const glm::vec2& u,
                                  LightSample& out) const {
  // Uniform point on the triangle (square-root parametrisation, Turk 1990).
  const float su = std::sqrt(u.x);
  const float b1 = 1.0f - su, b2 = u.y * su;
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

bool LightSampler::sampleDirectional(const Light& l, const glm::vec2& u, LightSample& out) const {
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
  const mat::Frame f = mat::Frame::fromNormal(l.direction);
  out.direction = f.toWorld({sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta});
  out.radiance = l.power;
  out.pdf = 1.0f / (2.0f * kPi * (1.0f - l.cosMax));
  // Only next-event estimation reaches this light (BSDF rays never count it): no MIS.
  out.delta = true;
  return true;
}

bool LightSampler::sample(const glm::vec3& p, float uSelect, const glm::vec2& u,
                          LightSample& out) const {
  if (lights_.empty()) return false;
  // Step 1: choose a light by power.
  float pmf = 0.0f;
  const int index = selection_.sampleDiscrete(uSelect, &pmf);
  if (index < 0 || pmf <= 0.0f) return false;
  const Light& l = lights_[index];
  bool ok = false;
  switch (l.kind) {
    case Kind::Point: {
      const glm::vec3 d = l.position - p;
      const float dist2 = glm::dot(d, d);
      if (dist2 <= 0.0f) return false;
      const float invDistance = fastRsqrt(dist2);
      out.distance = dist2 * invDistance;
      out.direction = d * invDistance;
      out.radiance = l.power * (invDistance * invDistance);
      out.pdf = 1.0f;
      out.delta = true;
      ok = true;
      break;
    }
    case Kind::Directional:
      ok = sampleDirectional(l, u, out);
      break;
    case Kind::Environment:
      out.radiance = environment_->sample(u, &out.direction, &out.pdf);
      out.distance = std::numeric_limits<float>::infinity();
      out.delta = false;
      ok = out.pdf > 0.0f;
      break;
    case Kind::Triangle:
      ok = sampleTriangle(l, p, u, out);
      break;
  }
  if (!ok) return false;
  out.pdf *= pmf;
  return out.pdf > 0.0f;
}

float LightSampler::pdfArea(int emitter, const glm::vec3& p, const glm::vec3& q,
                            const glm::vec3& n) const {
  if (emitter < 0 || lights_.empty()) return 0.0f;
  const int index = emitterToLight_[emitter];
  const Light& l = lights_[index];
  const glm::vec3 d = q - p;
  const float dist2 = glm::dot(d, d);
  const float cosLight = std::abs(glm::dot(glm::normalize(d), n));
  if (cosLight <= 0.0f) return 0.0f;
  return selection_.pmf(index) * dist2 / (cosLight * l.area);
}

float LightSampler::pdfEnvironment(const glm::vec3& direction) const {
  if (environmentIndex_ < 0 || lights_.empty()) return 0.0f;
  return selection_.pmf(environmentIndex_) * environment_->pdf(direction);
}

glm::vec3 LightSampler::areaRadiance(int emitter, const glm::vec3& n, const glm::vec3& wo) const {
  if (emitter < 0 || lights_.empty()) return glm::vec3(0.0f);
  const Light& l = lights_[emitterToLight_[emitter]];
  return glm::dot(n, wo) > 0.0f ? l.power : glm::vec3(0.0f);
}

}  // namespace tessera
