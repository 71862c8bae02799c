// Layered materials: parameter blending of up to five layers by masks, and mask operations
// (namespace tessera::mat). Pure functions on plain data; the scene loader turns JSON into these.
//
// Blending rule. Layers are listed top first; layers.back() is the base (its mask is ignored).
// Coverage is distributed top-down with the "over" operator: the top layer takes its mask m0,
// the next takes m1 of what is left, and so on, so the weights are
//   w_0 = m_0,  w_k = m_k prod_{j<k} (1 - m_j),  w_base = prod_{j<base} (1 - m_j),  sum w = 1.
// Every Bsdf parameter (baseColor, roughness, metallic, specular, transmission, ior, clearcoat,
// clearcoatRoughness, the tints) is the w-weighted sum; energyCompensation and thinWalled are on
// when any layer with w > 0 asks for them. A weight of
// exactly 1 reproduces that layer exactly (mask 0 -> the layer below, mask 1 -> this layer).
// Limits: parameters are blended, not BSDFs - a 50 % mix of a rough and a smooth layer is one
// medium-rough lobe, not the sum of two lobes (the usual layered-texture model; it is exact only
// where the weights are 0 or 1).
//
// Normals are blended as surface gradients (Mikkelsen 2020, "Surface Gradient-Based Bump
// Mapping Framework"): each layer normal n_k is expressed as the slope (x/z, y/z) of a height
// field over the reference (geometric or interpolated) normal, the slopes are weighted by w,
// and the result is the normal of the blended height field normalize(-grad h, 1) - exactly what
// blending the layers' heights would give, never the average of unnormalised vectors.
// Limit: layer normals at or below the reference tangent plane have unbounded slope and are
// clamped to 89.9 degrees (z >= 1e-3).
#pragma once

#include "tessera/materials/bsdf.h"

#include <glm/glm.hpp>

#include <array>
#include <span>

namespace tessera::mat {

inline constexpr int kMaxLayers = 5;

struct MaterialLayer {
  Bsdf bsdf;                           // this layer's parameters after its textures
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // this layer's shading normal (world space, unit)
  float mask = 1.0f;                   // coverage in [0, 1] after applyMaskOps (ignored: base)
};

struct BlendedSurface {
  Bsdf bsdf;
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

// The over-operator weights of the layers (entries beyond layers.size() are 0).
// Throws std::invalid_argument for 0 or more than kMaxLayers layers.
std::array<float, kMaxLayers> layerWeights(std::span<const MaterialLayer> layers);

// Blends 1..kMaxLayers layers (top first) over referenceNormal (unit, world space).
// Throws std::invalid_argument for 0 or more than kMaxLayers layers.
BlendedSurface blendLayers(std::span<const MaterialLayer> layers, const glm::vec3& referenceNormal);

// Mask operations, applied in this order to a mask value clamped to [0, 1]:
//   1. invert:    m = 1 - m
//   2. bias:      Schlick's bias m / ((1/b - 2)(1 - m) + 1), b in (0, 1), 0.5 = identity
//                 (Schlick 1994, "Fast Alternatives to Perlin's Bias and Gain Functions");
//                 b > 0.5 pushes values up, b < 0.5 down, 0 and 1 stay fixed
//   3. contrast:  m = (m - 0.5) contrast + 0.5 (1 = identity, 0 = flat grey)
//   4. threshold: if threshold >= 0, m = smoothstep(threshold - s/2, threshold + s/2, m) with
//                 s = thresholdSoftness (s = 0: a hard step, m >= threshold -> 1)
//   5. multiply by the second mask (multiplyMasks), then clamp to [0, 1].
// The defaults are the identity.
struct MaskOps {
  bool invert = false;
  float bias = 0.5f;
  float contrast = 1.0f;
  float threshold = -1.0f;  // < 0: no threshold
  float thresholdSoftness = 0.0f;
};

float applyMaskOps(const MaskOps& ops, float mask, float secondMask = 1.0f);
// The product of two masks (each clamped to [0, 1]): both must cover.
float multiplyMasks(float a, float b);

}  // namespace tessera::mat
