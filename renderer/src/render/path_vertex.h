// Small steps every kind of path vertex shares (path_integrator.cpp, path_packet.cpp,
// lambert_lanes.cpp): the MIS weight, the shadow ray of a light sample and the way a path leaves
// a vertex. Inline, pure or acting on the one path passed in; no allocation.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tessera/renderer/render/lights.h"
#include "tessera/renderer/render/path_integrator.h"
#include "tessera/renderer/render/sampler.h"
#include "tessera/renderer/render/surface_hit.h"

namespace tessera::path_vertex {

// Veach's power heuristic (beta = 2) for a sample of pdf a against a strategy of pdf b.
inline float powerHeuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

constexpr glm::vec3 kUp{0.0f, 0.0f, 1.0f};  // the shading normal in a shading frame

// The largest component: std::max({x, y, z}) -- max_element's comparisons in the same order --
// without the iterator, so that loops across paths vectorise.
inline float maxComponent(const glm::vec3& v) {
  return std::max(std::max(v.x, v.y), v.z);
}

// Shadow ray of a next-event sample, shortened at the light end by a relative epsilon. Towards a
// point on an emissive surface the ray is aimed from the offset origin, which may lie nearer the
// emitter than the hit point by more than that epsilon: measured from the hit point, the segment
// would reach the emitter's own surface and count the light as occluded by itself. Always
// inline: once per path vertex.
[[gnu::always_inline]] inline Ray shadowRay(const SurfaceHit& hit, const LightSample& ls) {
  Ray r;
  r.origin = offsetRayOrigin(hit.position, hit.geometricNormal, ls.direction);
  r.direction = ls.direction;
  r.tMax = std::isinf(ls.distance) ? ls.distance : ls.distance * (1.0f - 1e-4f);
  if (!ls.delta && !std::isinf(ls.distance)) {
    const glm::vec3 d = hit.position + ls.distance * ls.direction - r.origin;
    const float length = glm::length(d);
    r.direction = d / length;
    r.tMax = length * (1.0f - 1e-4f);
  }
  return r;
}

// The end of every scattering vertex: the path leaves `hit` along the unit direction wi, one
// bounce deeper, through Russian roulette after three bounces (survival probability from the
// throughput). Returns whether it goes on.
inline bool leaveVertex(PathState& path, const SurfaceHit& hit, const glm::vec3& wi,
                        PathSampler& sampler) {
  path.previous = hit.position;
  path.ray.origin = offsetRayOrigin(hit.position, hit.geometricNormal, wi);
  path.ray.direction = wi;
  path.ray.tMax = std::numeric_limits<float>::infinity();
  ++path.depth;
  if (path.depth > 3) {
    const float q = std::min(0.95f, maxComponent(path.beta));
    sampler.seek(VertexDimension::Roulette);
    if (q <= 0.0f || sampler.uniform() >= q) return false;
    path.beta *= 1.0f / q;
  }
  return maxComponent(path.beta) > 0.0f;
}

}  // namespace tessera::path_vertex
