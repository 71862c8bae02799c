// Texture lookups of projected mappings (scene/texture_mapping.h: planar, triplanar,
// spherical): the lookups a mapping makes at a hit, each with its own footprint — the hit's
// ray differentials dp/dx, dp/dy taken to the mapping space and projected on that lookup's
// plane — and the normal-map reorientation of Golus 2017 ("Normal Mapping for a Triplanar
// Shader", the whiteout blend).
//
// Pure functions of their arguments; no allocation; safe from any thread. Degenerate input
// (zero derivatives, a hit at the mapping origin, a normal along the spherical axis) gives
// finite footprints: zero or clamped derivatives (render/differentials.h, kMaxUvDerivative).
#pragma once

#include <glm/glm.hpp>

#include <array>

#include "tessera/renderer/scene/texture_ref.h"
#include "tessera/texturing/texture.h"

namespace tessera {

struct Scene;

// The hit as a projected mapping reads it, in world space.
struct MappingHit {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};        // unit shading normal on the viewer's side
  glm::vec3 dpdx{0.0f}, dpdy{0.0f};          // zero: no footprint (the filter magnifies)
  const glm::mat4* worldToObject = nullptr;  // the hit shape's (Shape::worldToObject)
  tex::LookupRandom random{};                // for stochastic filters
};

// Triplanar lookups whose normalised weight is below this are skipped (and the others
// renormalised): at most a 0.2 % change of the blend, and exactly one lookup of weight 1 on a
// face perpendicular to an axis, where the other two weights are exactly 0.
inline constexpr float kMinTriplanarWeight = 1e-3f;

// One lookup of a mapping: its footprint in the texture's UVs (the texture's UV transform
// applied), its blend weight and the frame of its projection in the mapping space: image right
// `s`, image up `t` and `n` = s x t, which faces the viewer. `right` and `up` are the unit
// directions of increasing u and of decreasing v after the texture's UV transform (s and t
// exactly when it is the identity): a normal map's x and y; `dqdu`, `dqdv` the mapping-space
// steps per unit of u and v (for bump maps).
struct ProjectedLookup {
  tex::Footprint footprint;
  float weight = 1.0f;
  glm::vec3 s{1.0f, 0.0f, 0.0f}, t{0.0f, 1.0f, 0.0f}, n{0.0f, 0.0f, 1.0f};
  glm::vec3 right{1.0f, 0.0f, 0.0f}, up{0.0f, 1.0f, 0.0f};
  glm::vec3 dqdu{1.0f, 0.0f, 0.0f}, dqdv{0.0f, -1.0f, 0.0f};
};

struct ProjectedLookups {
  std::array<ProjectedLookup, 3> lookup;
  int count = 0;
  glm::mat3 toMapping{1.0f};           // the linear part of world -> mapping space
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // the hit's unit normal in the mapping space
};

// The lookups texture `r`'s mapping makes at `hit` (r.mapping.projected() must hold).
ProjectedLookups projectLookups(const TextureRef& r, const MappingHit& hit);

// The filtered value: the weighted sum of the lookups (a single lookup's value as it is).
glm::vec4 lookupProjected(const Scene& scene, const TextureRef& r, const MappingHit& hit);

// The lookup with the largest weight (the one the level-of-detail AOVs report).
const ProjectedLookup& dominantLookup(const ProjectedLookups& lookups);

// Whiteout reorientation (Golus 2017) of one lookup's tangent-space normal `nt` (x right, y up,
// z out) around the hit normal: (nt.xy + n_xy, nt.z n_z) in the lookup's frame (right, up, n),
// returned in the mapping space, unnormalised. On a face perpendicular to the projection it is
// the tangent-space normal in that frame, as a UV-mapped face with the same UVs decodes it.
glm::vec3 whiteoutNormal(const ProjectedLookup& l, const glm::vec3& normal, const glm::vec3& nt);

// A normal in the mapping space back to world space (the inverse transpose of toMapping),
// normalised; `fallback` when it is degenerate.
glm::vec3 normalToWorld(const ProjectedLookups& lookups, const glm::vec3& n,
                        const glm::vec3& fallback);

}  // namespace tessera
