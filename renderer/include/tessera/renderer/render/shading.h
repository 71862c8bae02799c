// Evaluating a scene material at a surface hit: texture lookups with the hit's footprint,
// normal and bump maps, layer masks (texture, vertex colour, ambient occlusion, cavity,
// curvature, normal direction) and the top-down layer blend — the result is one mat::Bsdf in a
// shading frame, plus the mask values for the mask AOVs.
#pragma once

#include <glm/glm.hpp>

#include <array>

#include "tessera/materials/ambient_occlusion.h"
#include "tessera/materials/bsdf.h"
#include "tessera/materials/normal_mapping.h"
#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/render/parallax.h"
#include "tessera/renderer/render/sampler.h"
#include "tessera/renderer/render/surface_hit.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

struct ShadingContext {
  const Scene& scene;
  const SurfaceHit& hit;
  glm::vec3 normal;                           // shading normal, flipped to the viewer's side
  glm::vec3 geometricNormal;                  // flipped to the viewer's side
  const SurfaceDifferentials* differentials;  // null: no footprint (zero derivatives)
  const mat::SceneQuery* query;               // for ambient-occlusion masks (may be null: AO = 1)
  PathSampler* sampler;                       // for ambient-occlusion rays
  // Random numbers of the vertex's stochastic texture lookups (every lookup of the material
  // with the hit's footprints gets them; absent: stochastic filters return their expectation).
  tex::LookupRandom textureRandom{};
  // Towards the viewer (unit); zero: no parallax mapping at this hit.
  glm::vec3 wo{0.0f};
};

struct ShadedSurface {
  mat::Bsdf bsdf;
  glm::vec3 normal{0.0f, 0.0f, 1.0f};          // final shading normal (world, viewer's side)
  // The normal the normal and bump maps perturbed: the interpolated normal, or a parallax
  // field's normal at the offset point (whose relief the field's self-shadowing already
  // traces). The bump shadowing term (mat::bumpShadowing) measures the maps' tilt from it.
  glm::vec3 smoothNormal{0.0f, 0.0f, 1.0f};
  std::array<float, mat::kMaxLayers> masks{};  // per layer, bottom to top (base = 1)
  // The values of the last ambient-occlusion and cavity/curvature masks evaluated (layers
  // bottom to top, a mask's multiply chain before the mask), if any (scene/layer_mask.h).
  float ambientOcclusion = 1.0f;
  float cavity = 0.0f;
  float decal = 0.0f;  // the decals' total coverage, 1 - prod (1 - coverage_i)
  // The offset point of a parallax-mapped material, for the self-shadow test of next-event
  // directions (input null otherwise).
  ParallaxPoint parallax;
};

ShadedSurface shadeSurface(const Material& material, const ShadingContext& ctx);

// Texture `r`'s filtered value given the footprints of the hit's two UV sets (its own set's,
// transformed by its UV transform).
glm::vec4 lookupTexture(const Scene& scene, const TextureRef& r, const tex::Footprint& set0,
                        const tex::Footprint& set1);
// A baked occlusion input's value, 1 + strength (t - 1); 1 without a texture.
float occlusionAt(const Scene& scene, const OcclusionInput& o, const tex::Footprint& set0,
                  const tex::Footprint& set1);

// The tangent frame a normal map `r` is decoded in at `hit` (a corner triangle of it, `tri`),
// around the shading normal n: the mesh's vertex tangents when it has them (and r's UV
// transform keeps the UV axes), else the frame of the triangle's UVs in r's UV set. Bakers
// encode normals in this same frame, so a baked map decodes to the normal it was baked from.
mat::TangentFrame normalMapFrame(const HitTriangle& tri, const SurfaceHit& hit, const glm::vec3& n,
                                 const TextureRef& r);

// Materials whose BSDF is the same at every hit but for the vertex-colour tint: one layer, no
// texture input, not emissive. For them `constantBsdf` gives that BSDF (untinted) once, and
// shadeConstant gives at a hit exactly what shadeSurface would, without evaluating inputs.
bool constantBsdf(const Material& material, mat::Bsdf& out);
inline ShadedSurface shadeConstant(const mat::Bsdf& bsdf, const glm::vec3& vertexColor,
                                   const glm::vec3& facingNormal) {
  ShadedSurface out;
  out.bsdf = bsdf;
  out.bsdf.baseColor = glm::clamp(bsdf.baseColor * vertexColor, 0.0f, 1.0f);
  out.normal = facingNormal;
  out.smoothNormal = facingNormal;
  out.masks[0] = 1.0f;
  return out;
}

}  // namespace tessera
