// What every texel's evaluation reads (private to the bake library): the scene and its BVH,
// the high-poly source, the shape's curvature and frame, and one texel's surface hit.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "tessera/bake/bake.h"
#include "tessera/materials/ambient_occlusion.h"
#include "tessera/renderer/render/embree_scene.h"
#include "tessera/renderer/render/shading.h"
#include "tessera/renderer/render/surface_hit.h"

namespace tessera::bake {

// Occlusion rays of the AO map and of the materials' AO masks, through Embree.
class EmbreeOcclusion : public mat::SceneQuery {
 public:
  explicit EmbreeOcclusion(const EmbreeScene& embree) : embree_(embree) {}
  bool occluded(const glm::vec3& origin, const glm::vec3& dir, float maxDistance) const override {
    return embree_.occluded(origin, dir, maxDistance);
  }

 private:
  const EmbreeScene& embree_;
};

struct BakeJob {
  const Scene& scene;
  int shape;
  const mat::SceneQuery& query;         // the whole scene
  const Scene* highScene;               // null: no high-poly source
  const EmbreeScene* highEmbree;        // its BVH
  const std::vector<float>& curvature;  // per vertex of the shape (empty if no map needs it)
  glm::mat3 worldToObjectNormal;        // transpose of the shape's linear transform
  float cage;
  glm::vec3 boundsMin, boundsMax;
  const BakeSettings& settings;
};

struct TexelContext {
  const BakeJob& job;
  SurfaceHit hit;
  std::uint64_t texel;  // y * resolution + x: keys the texel's random numbers
  // The material shaded at the hit, once for all the maps of a pass that read it (bake_maps.cpp
  // shadeTexel fills it on first use).
  mutable std::optional<ShadedSurface> shaded;
};

// Whether map `kind` reads the flattened layer stack (shades the material at the low-poly
// hit): the maps that do are evaluated in one pass, sharing one shading per texel.
bool readsFlattenedStack(BakeMapKind kind, const BakeJob& job);

// Map `kind`'s value at the texel into out[0 .. channels).
void evaluateMap(BakeMapKind kind, const TexelContext& ctx, float* out);

}  // namespace tessera::bake
