// Height-map displacement layers for subdivision surfaces: up to five layers, each a
// texture channel remapped by (value - midlevel) * scale, summed and applied along the
// limit-surface normal. Lookups go through the texturing module with a footprint that matches
// the tessellation spacing in UV, so the height is filtered to what the mesh can represent.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera {

inline constexpr int kMaxDisplacementLayers = 5;

struct DisplacementLayer {
  std::shared_ptr<const tex::Texture> texture;  // required
  int channel = 0;                              // 0..3 = R, G, B, A
  float scale = 1.0f;                           // object-space units per unit of texture value
  float midlevel = 0.5f;                        // texture value that means "no displacement"
  tex::FilterOptions filter;                    // usually the scene texture's filter
};

// Throws InputError (prefixed by `what`, e.g. "shapes[1].displacement") for more than
// kMaxDisplacementLayers layers, a missing texture, a channel outside 0..3 or non-finite numbers.
void validateDisplacementLayers(std::span<const DisplacementLayer> layers, const std::string& what);

// Sum over the layers of (channel value - midlevel) * scale, each filtered over `footprint`.
float displacementHeight(std::span<const DisplacementLayer> layers,
                         const tex::Footprint& footprint);

// Procedural height maps for scenes and tests, values in [0, 1], one channel, `size` x `size`,
// tileable. Bricks: `rows` courses of running-bond bricks with bevelled mortar joints (mortar
// low, brick faces high with a little per-brick tilt). Stones: a cellular (Worley) pattern of
// rounded cobbles from a fixed seed.
std::vector<float> makeBrickHeightMap(int size, int rows);
std::vector<float> makeStoneHeightMap(int size, int cells, uint32_t seed);

}  // namespace tessera
