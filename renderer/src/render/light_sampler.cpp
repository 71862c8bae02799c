// Light selection by power and per-kind dispatch of next-event estimation (light_sampler.h).
#include "tessera/renderer/render/light_sampler.h"

#include <algorithm>

#include <cmath>

#include "tessera/core/isa.h"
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
  for (int i = 0; i < firstEmitter_; ++i)
    if (lights_[i].kind == LightRecordKind::SpotDisk) spotDisks_.push_back(i);
  // Selection weights use the emission factor's power even for textured emitters: the sample's
  // radiance is evaluated exactly (factor x texel), so any positive selection probability keeps
  // the estimator unbiased; only its variance depends on how well power matches.
  for (const AreaEmitter& e : scene.emitters) add(makeLight(e));
  addEmissionTextures(scene);
  // A light whose power estimate is zero but which exists still gets a small chance.
  float maxWeight = 0.0f;
  for (float w : weights) maxWeight = std::max(maxWeight, w);
  for (float& w : weights) w = std::max(w, 1e-6f * maxWeight);
  selection_ = Distribution1D(std::move(weights));
  if (selection_.total() <= 0.0f) {
    lights_.clear();
    spotDisks_.clear();
  }
}

bool LightSampler::sample(const glm::vec3& p, float uSelect, const glm::vec2& u,
                          LightSample& out) const {
  if (lights_.empty()) return false;
  // Step 1: choose a light by power.
  float pmf = 0.0f;
  const int index = selection_.sampleDiscrete(uSelect, &pmf);
  return sampleChosen(index, pmf, p, u, out);
}

bool LightSampler::drawsPoints() const {
  return std::any_of(lights_.begin(), lights_.end(), lights::drawsPoint);
}

bool LightSampler::sample(const glm::vec3& p, PathSampler& sampler, LightSample& out) const {
  float uSelect = 0.0f;
  if (lights_.size() > 1) {
    uSelect = sampler.uniform();
  } else {
    sampler.skip();
  }
  float pmf = 0.0f;
  const int index = lights_.empty() ? -1 : selection_.sampleDiscrete(uSelect, &pmf);
  glm::vec2 u(0.0f);
  if (index >= 0 && lights::drawsPoint(lights_[index])) {
    u = sampler.uniform2();
  } else {
    sampler.skip2();
  }
  return sampleChosen(index, pmf, p, u, out);
}

// Step 2: a point (direction) on the chosen light, its radiance and solid-angle pdf.
TESSERA_ISA_CLONES bool LightSampler::sampleChosen(int index, float pmf, const glm::vec3& p,
                                                   const glm::vec2& u, LightSample& out) const {
  if (index < 0 || pmf <= 0.0f) return false;
  const LightRecord& l = lights_[index];
  if (!lights::sampleLight(l, environment_.get(), p, u, out)) return false;
  if (!texturedEmitters_.empty() && index >= firstEmitter_) {
    const int textured = emitterTexture_[index - firstEmitter_];
    if (textured >= 0) {
      // The same point sampleTriangle chose.
      out.radiance *= emissionTexel(textured, lights::uniformTriangleBarycentrics(u));
    }
  }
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

bool LightSampler::hitSpotDisk(const glm::vec3& origin, const glm::vec3& direction, float tMax,
                               glm::vec3& radiance, float& pdf) const {
  bool found = false;
  for (const int index : spotDisks_) {
    float t = 0.0f, discPdf = 0.0f;
    glm::vec3 le(0.0f);
    if (!lights::hitSpotDisk(lights_[index], origin, direction, tMax, t, le, discPdf)) continue;
    tMax = t;  // the nearest disc
    radiance = le;
    pdf = selection_.pmf(index) * discPdf;
    found = true;
  }
  return found;
}

glm::vec3 LightSampler::areaRadiance(int emitter, const glm::vec3& n, const glm::vec3& wo,
                                     const glm::vec2& b) const {
  if (emitter < 0 || lights_.empty()) return glm::vec3(0.0f);
  const LightRecord& l = lights_[firstEmitter_ + emitter];
  if (!(glm::dot(n, wo) > 0.0f)) return glm::vec3(0.0f);
  if (!texturedEmitters_.empty() && emitterTexture_[emitter] >= 0)
    return l.power * emissionTexel(emitterTexture_[emitter], b);
  return l.power;
}

void LightSampler::addEmissionTextures(const Scene& scene) {
  textures_ = &scene.textures;
  for (std::size_t i = 0; i < scene.emitters.size(); ++i) {
    const AreaEmitter& e = scene.emitters[i];
    const Shape& shape = scene.shapes[e.shape];
    const TextureRef& r = scene.materials[shape.triangleMaterial[e.triangle]].emissionTexture;
    if (r.index < 0) continue;
    if (emitterTexture_.empty()) emitterTexture_.assign(scene.emitters.size(), -1);
    TexturedEmitter t;
    t.texture = r.index;
    t.transform = r.transform;
    const std::vector<glm::vec2>& uvs = r.uvSet == 1 ? shape.mesh.uvs1 : shape.mesh.uvs;
    if (!uvs.empty()) {  // without UVs every point reads texel (0, 0)
      const glm::uvec3 tri = shape.mesh.triangles[e.triangle];
      t.uv0 = uvs[tri.x];
      t.uv1 = uvs[tri.y];
      t.uv2 = uvs[tri.z];
    }
    emitterTexture_[i] = static_cast<int>(texturedEmitters_.size());
    texturedEmitters_.push_back(t);
  }
}

glm::vec3 LightSampler::emissionTexel(int textured, const glm::vec2& b) const {
  const TexturedEmitter& t = texturedEmitters_[textured];
  const glm::vec2 uv = (1.0f - b.x - b.y) * t.uv0 + b.x * t.uv1 + b.y * t.uv2;
  tex::Footprint fp;
  fp.u = uv.x;
  fp.v = uv.y;
  const SceneTexture& st = (*textures_)[t.texture];
  const tex::Rgba c = tex::sample(*st.image, t.transform.apply(fp), st.filter);
  return {c.r, c.g, c.b};
}

}  // namespace tessera
