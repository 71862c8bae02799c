#include "tessera/geometry/displacement.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "tessera/core/error.h"

namespace tessera {

void validateDisplacementLayers(std::span<const DisplacementLayer> layers,
                                const std::string& what) {
  if (layers.size() > size_t(kMaxDisplacementLayers)) {
    throw InputError(what + ": at most " + std::to_string(kMaxDisplacementLayers) +
                     " layers, got " + std::to_string(layers.size()));
  }
  for (size_t i = 0; i < layers.size(); ++i) {
    const DisplacementLayer& l = layers[i];
    const std::string at = what + "[" + std::to_string(i) + "]";
    if (!l.texture) throw InputError(at + ".texture: missing");
    if (l.channel < 0 || l.channel > 3) {
      throw InputError(at + ".channel: must be 0..3 (r, g, b, a), got " +
                       std::to_string(l.channel));
    }
    if (!std::isfinite(l.scale)) throw InputError(at + ".scale: must be finite");
    if (!std::isfinite(l.midlevel)) throw InputError(at + ".midlevel: must be finite");
  }
}

float displacementHeight(std::span<const DisplacementLayer> layers,
                         const tex::Footprint& footprint) {
  float h = 0.0f;
  for (const DisplacementLayer& l : layers) {
    const tex::Rgba c = tex::sample(*l.texture, footprint, l.filter);
    const float value = l.channel == 0 ? c.r : l.channel == 1 ? c.g : l.channel == 2 ? c.b : c.a;
    h += (value - l.midlevel) * l.scale;
  }
  return h;
}

namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A small integer hash (PCG-style output permutation) for per-cell random values in [0, 1).
float hash01(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return float(x >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

std::vector<float> makeBrickHeightMap(int size, int rows) {
  std::vector<float> h(size_t(size) * size);
  const int columns = std::max(1, rows / 2);  // bricks twice as wide as tall
  const float mortar = 0.06f;                 // joint half-width, in brick heights
  for (int y = 0; y < size; ++y) {
    const float by = (float(y) + 0.5f) / float(size) * float(rows);
    const int row = int(by);
    for (int x = 0; x < size; ++x) {
      // Running bond: every other course shifted by half a brick.
      float bx = (float(x) + 0.5f) / float(size) * float(columns) + (row % 2 ? 0.5f : 0.0f);
      const int col = int(std::floor(bx)) % columns;
      bx -= std::floor(bx);
      const float fy = by - float(row);
      // Distance to the nearest joint, in brick heights (a brick is 2 x 1).
      const float d = std::min({fy, 1.0f - fy, 2.0f * bx, 2.0f * (1.0f - bx)});
      const float face = smoothstep(mortar, mortar + 0.08f, d);
      const float tilt = (hash01(uint32_t(row * 977 + col)) - 0.5f) * 0.15f * (fy - 0.5f);
      h[size_t(y) * size + x] = 0.15f + face * (0.75f + tilt);
    }
  }
  return h;
}

std::vector<float> makeStoneHeightMap(int size, int cells, uint32_t seed) {
  std::vector<float> h(size_t(size) * size);
  // One feature point per cell (jittered grid), periodic so the map tiles.
  const auto feature = [&](int cx, int cy) {
    const int wx = (cx % cells + cells) % cells, wy = (cy % cells + cells) % cells;
    const uint32_t id = seed * 7919u + uint32_t(wy * cells + wx) * 2u;
    return glm::vec2(float(cx) + 0.15f + 0.7f * hash01(id),
                     float(cy) + 0.15f + 0.7f * hash01(id + 1));
  };
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const glm::vec2 p((float(x) + 0.5f) / float(size) * float(cells),
                        (float(y) + 0.5f) / float(size) * float(cells));
      const int cx = int(p.x), cy = int(p.y);
      float d1 = 1e9f, d2 = 1e9f;
      for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i) {
          const float d = glm::length(p - feature(cx + i, cy + j));
          if (d < d1) {
            d2 = d1;
            d1 = d;
          } else if (d < d2) {
            d2 = d;
          }
        }
      }
      // Worley F2 - F1 is 0 on cell borders: rounded stones with dark gaps between them.
      const float edge = d2 - d1;
      h[size_t(y) * size + x] = std::sqrt(smoothstep(0.0f, 0.45f, edge));
    }
  }
  return h;
}

}  // namespace tessera
