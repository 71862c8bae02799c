// Baking a shape's surface into texture maps (docs/baking.md): every texel its UVs cover
// (bake/uv_raster.h) becomes a surface hit on the shape, at which each requested map kind
// (bake/bake_maps.h) is evaluated — ambient occlusion traced against the whole scene, the
// masks' cavity and curvature, the flattened layer stack through the renderer's own shading,
// geometry, and normals from a high-poly source — then padded past the islands' borders.
//
// Thread-safety: bakeShape reads the scenes (const) from worker threads of a oneTBB arena of
// `threads` threads; the result never depends on the thread count (every texel's random
// numbers derive only from the seed and the texel's index). Allocation: per map resolution^2 x
// channels floats (checked with requireMemory), the coverage and padding maps, the Embree BVHs.
// Degenerate input: a shape without UVs or a bad shape index throws InputError; an empty
// coverage (all UVs degenerate or outside the map) bakes all-zero maps.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tessera/bake/bake_maps.h"
#include "tessera/bake/uv_raster.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera::bake {

struct BakeSettings {
  int resolution = 1024;        // map side in texels, 1..kMaxBakeResolution
  int padding = 4;              // rings of texels padded past the islands' borders
  std::uint64_t seed = 0;       // random numbers of the AO rays and the AO masks
  int threads = 0;              // 0: all cores
  float aoRadius = 1.0f;        // ambient occlusion: as the "ao" mask's radius ...
  int aoRays = 16;              // ... and ray count (1..256)
  float curvatureScale = 1.0f;  // cavity / curvature: as the masks' "scale"
  float cage = 0.0f;  // high-poly search distance along the normal, both ways; 0: 2 % of the
                      // shape's bounding-box diagonal
};

// Where the high-poly surface is: a scene holding it as its shape 0 (its materials and
// textures as the scene's own, so its hits shade as they would render).
struct HighPolySource {
  const Scene* scene = nullptr;  // null: no high-poly source
};

struct BakeRequest {
  const Scene* scene = nullptr;   // the whole scene: AO rays see all of it
  int shape = -1;                 // the low-poly shape in `scene`
  glm::mat4 objectToWorld{1.0f};  // the shape's transform (object_normal)
  HighPolySource highPoly;        // for "normal" (when present) and "height"
  std::vector<BakeMapKind> maps;  // in output order
  BakeSettings settings;
};

struct BakedMap {
  BakeMapKind kind;
  std::vector<float> texels;  // resolution^2 x channels, row 0 = v 0; padded
  // Evaluation and padding of the map's pass over the texels: the maps that read the
  // flattened layer stack (albedo, roughness, metallic, and normal without a high-poly source)
  // share one pass, one shading per texel, and so its seconds; every other map has its own.
  double seconds = 0.0;
  int pass = 0;
};

struct BakeResult {
  int resolution = 0;
  std::uint64_t coveredTexels = 0, paddedTexels = 0, overlappingTexels = 0;
  std::uint64_t skippedTriangles = 0;
  float cage = 0.0f;                           // the high-poly search distance used
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // of the shape: "position" maps them to [0, 1]
  std::vector<BakedMap> maps;
  double rasterSeconds = 0.0;  // coverage and padding
};

// Called from worker threads, serialised, with the fraction of all maps' texels done.
using BakeProgress = std::function<void(double fraction)>;

BakeResult bakeShape(const BakeRequest& request, const BakeProgress& progress = {});

}  // namespace tessera::bake
