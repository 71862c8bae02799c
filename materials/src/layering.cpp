// Layer blending and mask operations (see layering.h), pure functions on plain data.
#include "tessera/materials/layering.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tessera::mat {

namespace {

constexpr float kMinSlopeZ = 1e-3f;  // 89.9 degrees from the reference normal

void checkLayerCount(std::size_t n) {
  if (n == 0 || n > static_cast<std::size_t>(kMaxLayers)) {
    throw std::invalid_argument("layered material: " + std::to_string(n) + " layers given, 1.." +
                                std::to_string(kMaxLayers) + " allowed");
  }
}

// Surface-gradient blend (Mikkelsen 2020): slopes of each layer's normal over the reference
// frame, weighted, turned back into a normal.
glm::vec3 blendNormals(std::span<const MaterialLayer> layers,
                       const std::array<float, kMaxLayers>& w, const glm::vec3& referenceNormal) {
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (w[k] == 1.0f) return layers[k].normal;  // a single visible layer: its normal, exactly
  }
  const Frame frame = Frame::fromNormal(referenceNormal);
  glm::vec2 slope(0.0f);
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (w[k] == 0.0f) continue;
    const glm::vec3 local = frame.toLocal(layers[k].normal);
    const float z = std::max(local.z, kMinSlopeZ);
    slope += w[k] * glm::vec2(local.x / z, local.y / z);
  }
  return glm::normalize(frame.toWorld(glm::vec3(slope, 1.0f)));
}

}  // namespace

std::array<float, kMaxLayers> layerWeights(std::span<const MaterialLayer> layers) {
  checkLayerCount(layers.size());
  std::array<float, kMaxLayers> w{};
  float remaining = 1.0f;  // coverage not yet taken by the layers above
  for (std::size_t k = 0; k + 1 < layers.size(); ++k) {
    const float m = std::clamp(layers[k].mask, 0.0f, 1.0f);
    w[k] = remaining * m;
    remaining *= 1.0f - m;
  }
  w[layers.size() - 1] = remaining;
  return w;
}

BlendedSurface blendLayers(std::span<const MaterialLayer> layers,
                           const glm::vec3& referenceNormal) {
  const std::array<float, kMaxLayers> w = layerWeights(layers);
  BlendedSurface out;
  Bsdf& b = out.bsdf;
  b.baseColor = glm::vec3(0.0f);
  b.roughness = b.metallic = b.specular = b.transmission = b.ior = 0.0f;
  b.clearcoat = b.clearcoatRoughness = 0.0f;
  b.energyCompensation = false;
  // The tints: weighted sums like the rest, but exactly white when every layer is untinted (the
  // weights need not sum to exactly 1 in float).
  b.specularTint = b.transmissionTint = glm::vec3(0.0f);
  bool specularTinted = false, transmissionTinted = false;
  // Weighted sums; terms with w = 0 add exactly 0, so a weight of 1 reproduces a layer exactly.
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const Bsdf& l = layers[k].bsdf;
    b.baseColor += w[k] * l.baseColor;
    b.roughness += w[k] * l.roughness;
    b.metallic += w[k] * l.metallic;
    b.specular += w[k] * l.specular;
    b.transmission += w[k] * l.transmission;
    b.ior += w[k] * l.ior;
    b.clearcoat += w[k] * l.clearcoat;
    b.clearcoatRoughness += w[k] * l.clearcoatRoughness;
    b.specularTint += w[k] * l.specularTint;
    b.transmissionTint += w[k] * l.transmissionTint;
    specularTinted = specularTinted || l.specularTint != glm::vec3(1.0f);
    transmissionTinted = transmissionTinted || l.transmissionTint != glm::vec3(1.0f);
    if (w[k] > 0.0f && l.energyCompensation) b.energyCompensation = true;
    if (w[k] > 0.0f && l.thinWalled) b.thinWalled = true;
  }
  if (!specularTinted) b.specularTint = glm::vec3(1.0f);
  if (!transmissionTinted) b.transmissionTint = glm::vec3(1.0f);
  out.normal = blendNormals(layers, w, referenceNormal);
  return out;
}

float multiplyMasks(float a, float b) {
  return std::clamp(a, 0.0f, 1.0f) * std::clamp(b, 0.0f, 1.0f);
}

float applyMaskOps(const MaskOps& ops, float mask, float secondMask) {
  float m = std::clamp(mask, 0.0f, 1.0f);
  if (ops.invert) m = 1.0f - m;
  if (ops.bias != 0.5f) {  // Schlick 1994 rational bias
    const float b = std::clamp(ops.bias, 1e-4f, 1.0f - 1e-4f);
    m = m / ((1.0f / b - 2.0f) * (1.0f - m) + 1.0f);
  }
  if (ops.contrast != 1.0f) m = std::clamp((m - 0.5f) * ops.contrast + 0.5f, 0.0f, 1.0f);
  if (ops.threshold >= 0.0f) {
    const float half = 0.5f * std::max(ops.thresholdSoftness, 0.0f);
    if (half <= 0.0f) {
      m = m >= ops.threshold ? 1.0f : 0.0f;
    } else {
      const float t = std::clamp((m - (ops.threshold - half)) / (2.0f * half), 0.0f, 1.0f);
      m = t * t * (3.0f - 2.0f * t);
    }
  }
  return multiplyMasks(m, secondMask);
}

}  // namespace tessera::mat
