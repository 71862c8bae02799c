// Blended height fields for per-layer parallax mapping: up to kMaxHeightLayers height fields on
// one grid, mixed at every point by weights that sum to 1 (a layered material's "over"
// weights), H(u, v) = sum_i w_i(u, v) h_i(u, v), traced in texture space by the same three
// methods as a single field (height_field.h).
//
// The blended surface is piecewise constant on the grid of the layers' fields (which must all
// have the same size and wrap modes): the column of texel (x, y) has the height
// H = sum_i w_i h_i with h_i that texel of layer i's level 0 (1 for a layer without a field: it
// lies at the surface) and w_i the weights at the column's centre, in unwrapped texture
// coordinates (a Repeat field's next period asks for u > 1). The max-MIP traversal stays exact
// and conservative: it skips a cell only where the ray passes above the maximum over the layers
// of each layer's max-MIP texel of that cell (a convex combination never exceeds its largest
// term), and intersects the blended column at level 0. The linear and relief searches sample
// H's columns directly. With one weight exactly 1 everywhere the blend is that layer's field
// (the same hits up to the rounding of the traversal's cell-crossing parameters).
//
// Thread-safety: tracing is as thread-safe as the HeightWeights it calls (const, called from
// the calling thread only). Allocation: none. Degenerate input: a blend failing
// validHeightBlend(), or a non-finite ray, traces as a Miss with no fetch (and never shadows);
// weights are used as given (a caller keeps them in [0, 1] and summing to 1), the blended height
// is clamped to [0, 1]. Fetches count the layers' texels read (each blended read costs one per
// layer with a field), not weight evaluations.
#pragma once

#include <array>

#include "tessera/texturing/height_field.h"

namespace tessera::tex {

inline constexpr int kMaxHeightLayers = 5;

// The layers' weights at a point of texture space.
class HeightWeights {
 public:
  // w[0 .. count) of the blend's layers at (u, v) (unwrapped texture coordinates).
  virtual void weights(double u, double v, float* w) const = 0;

 protected:
  ~HeightWeights() = default;
};

struct HeightBlend {
  std::array<const HeightField*, kMaxHeightLayers> fields{};  // null: height 1 (the surface)
  int count = 0;                                              // layers, 1..kMaxHeightLayers
  const HeightWeights* weights = nullptr;
};

// Whether the blend can be traced: 1..kMaxHeightLayers layers, weights given, at least one field
// and every field of the same size and wrap modes as the first.
bool validHeightBlend(const HeightBlend& blend);

// As traceHeightField, on the blended surface (u, v in the fields' texture space).
HeightHit traceBlendedHeightField(const HeightBlend& blend, const HeightRay& ray,
                                  const HeightTraceOptions& options);
// As heightFieldShadow, on the blended surface.
HeightShadow blendedHeightFieldShadow(const HeightBlend& blend, double u, double v, double depth,
                                      double du, double dv, double ddepth,
                                      const HeightTraceOptions& options);
// The blended column height at (u, v) (the weights at the column's centre; 0 for an invalid
// blend or non-finite (u, v)).
float blendedHeightAt(const HeightBlend& blend, double u, double v);
// The gradient of the smooth blended height sum_i w_i(u, v) b_i(u, v), b_i layer i's bilinear
// height (1 without a field), by central differences one texel apart (as
// HeightField::gradient; the weights' own variation is part of it). Zero for an invalid blend.
void blendedGradient(const HeightBlend& blend, double u, double v, float& dhdu, float& dhdv);

}  // namespace tessera::tex
