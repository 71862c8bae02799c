// Ray differentials (Igehy 1999, "Tracing Ray Differentials") and the texture footprints they
// give at surface hits.
//
// A ray carries the derivatives of its origin and direction with respect to the image-plane
// coordinates x and y (one pixel apart, scaled for the sample count). At a hit:
//  1. transfer: the offset rays are intersected with the hit's tangent plane, giving dp/dx, dp/dy;
//  2. the barycentric derivatives (db1, db2)/dx follow from dp/dx = e1 db1 + e2 db2 by least
//     squares, and every interpolated attribute's derivative from them: du/dx, dv/dx (the
//     texture footprint) and dn/dx of the shading normal;
//  3. a perfectly specular bounce reflects or refracts the differentials exactly (Igehy §3),
//     using dn/dx;
//  4. after any non-specular bounce the path's differentials are no longer followed; instead,
//     as in pbrt-v4 (Pharr et al., "Physically Based Rendering" 4th ed., §10.1.1,
//     Camera::Approximate_dp_dxy), the footprint at a hit is that of a camera ray with the
//     camera's per-pixel spread reaching the same point. Glossy/diffuse lobes are not used to
//     widen it (pbrt-v4's rule): secondary texture lookups stay at least as sharp as seen from
//     the camera.
// Every derivative is finite: non-finite or degenerate cases fall back to zero derivatives
// (the texture filter then magnifies), and magnitudes are clamped to kMaxUvDerivative.
#pragma once

#include <glm/glm.hpp>

#include "tessera/geometry/mesh.h"
#include "tessera/renderer/render/hit_triangle.h"
#include "tessera/renderer/render/ray.h"
#include "tessera/texturing/texture.h"

namespace tessera {

struct RayDifferential {
  bool valid = false;
  glm::vec3 dOriginDx{0.0f}, dDirectionDx{0.0f};
  glm::vec3 dOriginDy{0.0f}, dDirectionDy{0.0f};
};

// Derivatives at a surface point with respect to image x and y.
struct SurfaceDifferentials {
  glm::vec3 dpdx{0.0f}, dpdy{0.0f};
  glm::vec2 duvdx{0.0f}, duvdy{0.0f};
  glm::vec2 duv1dx{0.0f}, duv1dy{0.0f};  // of the second UV set (TriangleMesh::uvs1)
  glm::vec3 dndx{0.0f}, dndy{0.0f};      // of the unit shading normal
};

constexpr float kMaxUvDerivative = 1e4f;

// Step 1: dp/dx, dp/dy from the ray's differentials and the tangent plane (p, n).
bool transferToSurface(const Ray& ray, const RayDifferential& rd, const glm::vec3& p,
                       const glm::vec3& n, glm::vec3& dpdx, glm::vec3& dpdy);

// Step 2: attribute derivatives on triangle `tri` of `mesh` from dp/dx and dp/dy. `shadingNormal`
// is the interpolated unit normal (for the derivative of the normalisation).
SurfaceDifferentials attributeDifferentials(const TriangleMesh& mesh, const glm::uvec3& tri,
                                            const glm::vec3& dpdx, const glm::vec3& dpdy,
                                            const glm::vec3& unnormalisedShadingNormal);
// The same on a hit triangle read in world space (a world-space mesh's or an instance's).
SurfaceDifferentials attributeDifferentials(const HitTriangle& tri, const glm::vec3& dpdx,
                                            const glm::vec3& dpdy,
                                            const glm::vec3& unnormalisedShadingNormal);

// Step 3: differentials of a mirror reflection about unit normal n (facing the incoming ray),
// and of a refraction with relative index eta = eta_incident / eta_transmitted.
RayDifferential reflectDifferential(const glm::vec3& d, const glm::vec3& n,
                                    const SurfaceDifferentials& sd, const RayDifferential& in);
RayDifferential refractDifferential(const glm::vec3& d, const glm::vec3& n, float eta,
                                    const glm::vec3& t, const SurfaceDifferentials& sd,
                                    const RayDifferential& in);

// The texture footprint at uv with the given derivatives (clamped, finite); the second form
// for the first UV set's derivatives.
tex::Footprint footprintAt(const glm::vec2& uv, const glm::vec2& duvdx, const glm::vec2& duvdy);
tex::Footprint footprintAt(const glm::vec2& uv, const SurfaceDifferentials& sd);
// The footprints of both UV sets at a hit with those UVs (zero derivatives without `sd`).
void footprintsAt(const glm::vec2& uv, const glm::vec2& uv1, const SurfaceDifferentials* sd,
                  tex::Footprint& set0, tex::Footprint& set1);

// pbrt-v4's sample-count scale for camera differentials: max(1/8, 1/sqrt(spp)).
float differentialScale(int spp);

}  // namespace tessera
