// Parallax offsets at a hit and per-layer parallax heights of layered materials
// (docs/scene-format.md, "Parallax mapping"):
//  - ParallaxOffsetMap carries an offset of the parallax texture's (transformed) UVs to both UV
//    sets and to the hit triangle's barycentrics (both UV sets are affine in the barycentrics:
//    delta uv -> delta barycentrics -> delta uv of the other set);
//  - LayerHeights is the layers' "over" weights at any point of the parallax texture space, the
//    tex::HeightWeights that the blend of the layers' heights is traced with: texture masks are
//    read at that point, geometric masks (constant, vertex colour, ambient-occlusion rays,
//    cavity, curvature, normal direction) once at the hit and reused.
// Thread-safety: plain values, const members callable from any thread (they read the scene).
// Allocation: none. Degenerate input: a degenerate UV triangle (|det| <= 1e-20) maps no offset
// to the barycentrics or to the other UV set (that set then reads at the hit).
#pragma once

#include <glm/glm.hpp>

#include <array>

#include "tessera/renderer/scene/layer_mask.h"
#include "tessera/texturing/height_blend.h"

namespace tessera {

struct Material;
struct Scene;
struct OcclusionInput;

struct ParallaxOffsetMap {
  int uvSet = 0;                   // the parallax texture's UV set
  bool transformed = false;        // the parallax texture has a UV transform
  glm::mat2 untransform{1.0f};     // its inverse linear part: transformed -> own-set offsets
  bool barycentric = false;        // the own set's UV triangle is not degenerate
  glm::mat2 toBarycentrics{1.0f};  // own-set UV offset -> (b1, b2) offset
  bool other = false;              // the mesh has the other set (and barycentric)
  glm::mat2 toOther{1.0f};         // (b1, b2) offset -> the other set's UV offset

  // Moves the footprints of both sets by a transformed parallax offset; `barycentrics` gets the
  // offset of (b1, b2) (zero when the own set's triangle is degenerate).
  void apply(const glm::vec2& offset, tex::Footprint& set0, tex::Footprint& set1,
             glm::vec2& barycentrics) const;
};

// At most this many geometric mask sources over all layers of a layered material with per-layer
// parallax (the parser rejects more).
inline constexpr int kMaxCachedMaskSources = 16;

// Whether the mask source reads a texture at the lookup point (texture masks, "ao" from a
// texture or from the mesh file's occlusion map).
bool maskSourceReadsTexture(const MaskSource& source);
// The geometric sources of a mask chain (those that do not read a texture).
int geometricMaskSources(const MaskInput& mask);

class LayerHeights final : public tex::HeightWeights {
 public:
  const Material* material = nullptr;  // null: not a layered blend
  const Scene* scene = nullptr;
  tex::Footprint set0, set1;  // the footprints at the hit
  glm::dvec2 origin{0.0};     // the parallax texture's (transformed) UVs at the hit
  ParallaxOffsetMap map;
  const OcclusionInput* fileOcclusion = nullptr;

  // Evaluates every layer's mask at the hit, keeping the geometric sources' values; returns
  // nothing (the masks are read again by mask()).
  void cacheGeometricMasks(const MaskHit& hit, MaskReadings& readings);
  // Layer i's mask (1 for the bottom layer) with texture masks read at the footprints given.
  float mask(int layer, const tex::Footprint& at0, const tex::Footprint& at1,
             MaskReadings& readings) const;
  // The layers' over weights, bottom layer first, at (u, v) of the parallax texture space.
  void weights(double u, double v, float* w) const override;
  // The blend of the layers' heights (each layer's field, null = height 1) with these weights.
  tex::HeightBlend blend() const;

 private:
  std::array<float, kMaxCachedMaskSources> cached_{};
  std::array<int, mat::kMaxLayers> start_{};  // layer i's first entry in cached_
};

}  // namespace tessera
