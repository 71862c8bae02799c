// Surface coverage (alpha) as the ray tracer applies it: which hits on a masked or blended
// material exist (scene/material.h, AlphaMode). The Embree scene calls hitExists from its
// intersection and occlusion filters, which it sets only on shapes with such materials, so
// opaque scenes never run any of this.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "tessera/renderer/scene/scene.h"

namespace tessera {

// Whether a material's alpha decides which of its hits exist (alpha mode mask or blend).
inline bool hasAlpha(const Material& m) {
  return m.alpha.mode != AlphaMode::Opaque;
}

// Whether any triangle of the shape has such a material.
bool shapeHasAlpha(const Scene& scene, const Shape& shape);

// The texture coordinates alpha textures are read at: the triangle's UVs at barycentrics
// (b1, b2) of vertices 1 and 2 ((0, 0) without UVs). The one place alpha reads UVs.
glm::vec2 alphaTexCoord(const TriangleMesh& mesh, const glm::uvec3& tri, const glm::vec2& b,
                        const TextureRef& texture);

// The material's alpha at a point of the triangle: value x the texture channel (point-sampled:
// the texture's filter at a zero footprint), in [0, 1].
float surfaceAlpha(const Scene& scene, const Material& material, const Shape& shape, int triangle,
                   const glm::vec2& b);

// A uniform number in [0, 1) from the ray (origin, direction) and the primitive hit (shape,
// triangle): the same ray meeting the same triangle always gets the same number — Embree may
// test a triangle more than once per ray — and the decision depends on nothing else (no
// thread, no traversal order, no random stream).
float alphaHash(const glm::vec3& origin, const glm::vec3& direction, int shape, int triangle);

// Whether the hit of ray (origin, direction) on triangle `triangle` of shape `shape` at
// barycentrics b exists: always for opaque materials; mask: alpha >= cutoff; blend: with
// probability alpha (alphaHash < alpha), which keeps the estimate unbiased.
bool hitExists(const Scene& scene, int shape, int triangle, const glm::vec2& b,
               const glm::vec3& origin, const glm::vec3& direction);

}  // namespace tessera
