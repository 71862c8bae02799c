// Light selection by power and per-kind dispatch of next-event estimation (light_sampler.h).
#include "tessera/renderer/render/light_sampler.h"

#include <cmath>

#include "tessera/renderer/scene/kind_table.h"

namespace tessera {

LightSampler::LightSampler(const Scene& scene) {
  const glm::vec3 extent = scene.boundsMax - scene.boundsMin;
  const float radius = std::max(0.5f * glm::length(extent), 1e-3f);
  std::vector<float> weights;
  const auto add = [&](const LightEntry& e) {
    lights_.push_back(e.record);
    weights.push_back(e.weight);
  };
  for (const auto& d : scene.lights) {
    std::visit(Overloaded{[&](const EnvironmentLightDesc& k) {
                            environment_ = std::make_unique<EnvironmentLight>(
                                k.radiance, scene.environmentMap, k.rotationDegrees);
                            environmentIndex_ = static_cast<int>(lights_.size());
                            add(makeEnvironmentLight(environment_->averageLuminance(), radius));
                          },
                          [&](const auto& k) { add(makeLight(k, radius)); }},
               d.kind);
  }
  firstEmitter_ = static_cast<int>(lights_.size());
  for (const AreaEmitter& e : scene.emitters) add(makeLight(e));
  // A light whose power estimate is zero but which exists still gets a small chance.
  float maxWeight = 0.0f;
  for (float w : weights) maxWeight = std::max(maxWeight, w);
  for (float& w : weights) w = std::max(w, 1e-6f * maxWeight);
  selection_ = Distribution1D(std::move(weights));
  if (selection_.total() <= 0.0f) lights_.clear();
}

bool LightSampler::sample(const glm::vec3& p, float uSelect, const glm::vec2& u,
                          LightSample& out) const {
  if (lights_.empty()) return false;
  // Step 1: choose a light by power.
  float pmf = 0.0f;
  const int index = selection_.sampleDiscrete(uSelect, &pmf);
  if (index < 0 || pmf <= 0.0f) return false;
  const LightRecord& l = lights_[index];
  if (!lights::sampleLight(l, environment_.get(), p, u, out)) return false;
  out.pdf *= pmf;
  return out.pdf > 0.0f;
}

float LightSampler::pdfArea(int emitter, const glm::vec3& p, const glm::vec3& q,
                            const glm::vec3& n) const {
  if (emitter < 0 || lights_.empty()) return 0.0f;
  const int index = firstEmitter_ + emitter;
  const LightRecord& l = lights_[index];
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
  const LightRecord& l = lights_[firstEmitter_ + emitter];
  return glm::dot(n, wo) > 0.0f ? l.power : glm::vec3(0.0f);
}

}  // namespace tessera
