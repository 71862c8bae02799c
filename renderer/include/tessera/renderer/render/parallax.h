// Parallax occlusion mapping at a surface hit (docs/texturing.md, "Parallax"): the world-space
// frame of the height field's texture space at the hit, the view ray traced through the height
// field (tex::traceHeightField) to the offset texture coordinates and the height-field normal,
// and the self-shadow test of a light direction from the offset point; for one height field or
// for the blend of a layered material's per-layer heights (render/layer_heights.h).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <optional>

#include "tessera/renderer/render/layer_heights.h"
#include "tessera/renderer/scene/material.h"

namespace tessera {

// Texture space at a hit: position = hit + dpdu du + dpdv dv - normal depth (the height field's
// depth range [0, 1] is `depth` scene units below the surface).
struct ParallaxFrame {
  glm::vec3 dpdu{0.0f}, dpdv{0.0f};    // of the parallax texture's (transformed) UVs
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // the shading normal, on the viewer's side
  float depth = 0.0f;
};

// A parallax-mapped hit, kept in ShadedSurface for the next-event self-shadow test.
struct ParallaxPoint {
  const ParallaxInput* input = nullptr;  // null: no parallax at this hit
  ParallaxFrame frame;
  double u = 0, v = 0, depth = 0;  // the offset point in texture space
  // A layered material's blend; empty otherwise (constructed only then: ShadedSurface stays
  // cheap to make for every other material).
  std::optional<LayerHeights> heights;
  // The offset point on the hit triangle: the offsets of UV sets 0 and 1 and of the
  // barycentrics (b1, b2) (ParallaxOffsetMap; zero where it maps none; the barycentrics are
  // mapped only for a mesh with both UV sets or an emitting material with an emission texture).
  std::array<glm::vec2, 2> uvOffsets{glm::vec2(0.0f), glm::vec2(0.0f)};
  glm::vec2 barycentricOffset{0.0f};
};

struct ParallaxResult {
  ParallaxPoint point;
  glm::vec2 offset{0.0f};  // offset of the parallax texture's UVs (its transformed space)
  glm::vec3 normal{0.0f};  // the height field's shading normal at the offset point
};

// Traces the view direction `wo` (towards the viewer) into the height field from the hit's
// parallax UVs `uv`. Returns false — no offset — when the frame is degenerate (zero UV
// derivatives) or `wo` does not enter the field.
bool traceParallax(const ParallaxInput& input, const ParallaxFrame& frame, const glm::vec2& uv,
                   const glm::vec3& wo, ParallaxResult& out);
// The same through the blend of the layers' heights (`heights.material` set): the offset, the
// normal of the blended height, and out.point.heights = heights.
bool traceLayeredParallax(const ParallaxInput& input, const LayerHeights& heights,
                          const ParallaxFrame& frame, const glm::vec2& uv, const glm::vec3& wo,
                          ParallaxResult& out);

// Whether the height field (or the layers' blend) shadows the offset point towards the light
// direction `wi`, tested from kParallaxShadowLift (of the depth range) above the top of the
// column at the point.
inline constexpr double kParallaxShadowLift = 1.0 / 64.0;
bool parallaxShadowed(const ParallaxPoint& point, const glm::vec3& wi);

}  // namespace tessera
