// PathIntegrator::recordFirstHit: the AOVs of a path's first hit (render/aov.h) -- albedo,
// normal, depth, layer masks, mask values, decal coverage, the baked occlusion map and the
// level-of-detail AOVs of the material's first texture.
#include <glm/glm.hpp>

#include "tessera/core/isa.h"
#include "tessera/renderer/render/mapped_lookup.h"
#include "tessera/renderer/render/path_integrator.h"

namespace tessera {

// The footprint the level-of-detail AOVs report for texture `r`: its UV set's, or that of its
// projection's lookup of largest weight (render/mapped_lookup.h).
namespace {
tex::Footprint firstHitFootprint(const Scene& scene, const SurfaceHit& hit, const Ray& ray,
                                 const SurfaceDifferentials& sd, const TextureRef& r,
                                 const tex::Footprint& set0, const tex::Footprint& set1) {
  if (!r.mapping.projected()) return r.footprint(set0, set1);
  MappingHit at;
  at.position = hit.position;
  at.normal =
      glm::dot(hit.shadingNormal, ray.direction) > 0.0f ? -hit.shadingNormal : hit.shadingNormal;
  at.dpdx = sd.dpdx;
  at.dpdy = sd.dpdy;
  at.worldToObject = &scene.shapes[hit.shape].worldToObject;
  return dominantLookup(projectLookups(r, at)).footprint;
}
}  // namespace

TESSERA_ISA_CLONES void PathIntegrator::recordFirstHit(const SurfaceHit& hit,
                                                       const FirstHitSurface& s, const Ray& ray,
                                                       const SurfaceDifferentials* sd,
                                                       PathResult& result) const {
  result.setAov(Aov::Albedo, s.albedo);
  result.setAov(Aov::Normal, s.normal);
  result.setAov(Aov::Depth, glm::dot(hit.position - ray.origin, camera_.forward()));
  static_assert(aovInfo(Aov::Mask).floats == mat::kMaxLayers);
  if (s.masks) {
    std::copy(s.masks, s.masks + mat::kMaxLayers, result.aov(Aov::Mask));
  } else {
    std::fill_n(result.aov(Aov::Mask), mat::kMaxLayers, 0.0f);
    result.aov(Aov::Mask)[0] = 1.0f;  // the base layer covers everything
  }
  result.setAov(Aov::AmbientOcclusion, s.ambientOcclusion);
  result.setAov(Aov::Cavity, s.cavity);
  result.setAov(Aov::Decal, s.decal);
  const Material& m = scene_.materials[hit.material];
  tex::Footprint set0, set1;  // the footprints of both UV sets
  if (m.usesTextures) footprintsAt(hit.uv, hit.uv1, sd, set0, set1);
  if (m.variety.movesLookups())  // as shading moved them (scene/variety.h)
    varyFootprint(m.variety, varietySeed(m.variety, hit.shape, hit.instance), set0);
  if (s.parallax && s.parallax->input != nullptr) {  // at a parallax-mapped surface's offset point
    set0.u += s.parallax->uvOffsets[0].x;
    set0.v += s.parallax->uvOffsets[0].y;
    set1.u += s.parallax->uvOffsets[1].x;
    set1.v += s.parallax->uvOffsets[1].y;
  }
  // The baked occlusion map, read only here: it does not darken the beauty.
  result.setAov(Aov::Occlusion, occlusionAt(scene_, m.occlusion, set0, set1));
  // Level-of-detail AOVs: the material's first texture (scene/material.h, forEachTexture order).
  if (!m.usesTextures || !sd) return;
  bool found = false;
  forEachTexture(m, [&](const TextureRef& r) {
    if (found || r.index < 0) return;
    found = true;
    const SceneTexture& t = scene_.textures[r.index];
    const tex::FootprintLod lod = tex::footprintLod(
        *t.image, firstHitFootprint(scene_, hit, ray, *sd, r, set0, set1), t.filter);
    result.setAov(Aov::MipLevel, lod.mipLevel);
    result.setAov(Aov::Anisotropy, lod.anisotropy);
  });
}

}  // namespace tessera
