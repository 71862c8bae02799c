// Projected texture mappings: planar, triplanar and spherical lookups with their footprints
// (render/mapped_lookup.h).
#include "tessera/renderer/render/mapped_lookup.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

#include "tessera/renderer/render/differentials.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera {

namespace {

// The projection frame along axis a seen from the side `positive`: image right s, image up t,
// s x t = the side's outward normal. Chosen so that no side shows a mirrored image and so that
// each face of the built-in unit box reads, with scale 1 and offset 0.5, exactly its own UVs
// (geometry/src/shapes.cpp makeBox: u along s, v along -t).
struct PlaneFrame {
  glm::vec3 s, t, n;
};
constexpr PlaneFrame kPlaneFrames[3][2] = {
    // {negative side, positive side}
    {{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}},  // x
    {{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}, {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}},  // y
    {{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},  // z
};

struct MappingPoint {
  glm::vec3 q, dqdx, dqdy;  // position and its image derivatives in the mapping space
};

// The texture's footprint from mapping-space (u, v) and derivatives: clamped, finite, then the
// texture's UV transform.
tex::Footprint finish(const TextureRef& r, const MappingHit& hit, const glm::vec2& uv,
                      const glm::vec2& dx, const glm::vec2& dy) {
  tex::Footprint fp = r.transform.apply(footprintAt(uv, dx, dy));
  fp.random = hit.random;
  return fp;
}

// The lookup's normal-map and bump axes: `uvFromPlane` takes steps (along s, along t) to steps
// of the texture's (u, v), its UV transform included.
void orient(ProjectedLookup& l, const TextureRef& r, const glm::vec2& perUnit) {
  const glm::mat2 plane(perUnit.x, 0.0f, 0.0f, -perUnit.y);
  const glm::mat2 uvFromPlane = r.transform.identity ? plane : r.transform.linear * plane;
  const glm::mat2 inverse = glm::inverse(uvFromPlane);
  l.dqdu = inverse[0].x * l.s + inverse[0].y * l.t;
  l.dqdv = inverse[1].x * l.s + inverse[1].y * l.t;
  if (r.transform.identity) {
    l.right = l.s;
    l.up = l.t;
    return;
  }
  const float lu = glm::length(l.dqdu), lv = glm::length(l.dqdv);
  if (lu > 0.0f && lv > 0.0f && std::isfinite(lu + lv)) {
    l.right = l.dqdu / lu;
    l.up = -l.dqdv / lv;
  } else {
    l.right = l.s;
    l.up = l.t;
  }
}

// One planar projection along `axis` (orthographic: dq is projected on the plane by dropping
// its component along the axis).
ProjectedLookup planar(const TextureRef& r, const MappingHit& hit, const MappingPoint& p,
                       const glm::vec3& normal, int axis) {
  const PlaneFrame& f = kPlaneFrames[axis][normal[axis] >= 0.0f ? 1 : 0];
  const TextureMapping& m = r.mapping;
  ProjectedLookup l;
  l.s = f.s;
  l.t = f.t;
  l.n = f.n;
  orient(l, r, m.scale);
  const auto project = [&](const glm::vec3& v) {
    return glm::vec2(glm::dot(v, f.s), -glm::dot(v, f.t)) * m.scale;
  };
  l.footprint = finish(r, hit, project(p.q) + m.offset, project(p.dqdx), project(p.dqdy));
  return l;
}

// Longitude / latitude around the mapping origin: u = 0.5 + atan2(x, z) / 2pi (increasing
// eastwards, seen from outside: not mirrored), v = acos(y / |q|) / pi (0 at +y). The
// derivatives are analytic, so the footprint is continuous across the u seam (behind, -z):
// with a repeating wrap the filter reads across it without a line. Towards the poles the u
// derivative grows as 1 / distance from the axis and is clamped there (kMaxUvDerivative): the
// lookup blurs along the latitude to the coarsest level near the pole points.
ProjectedLookup spherical(const TextureRef& r, const MappingHit& hit, const MappingPoint& p) {
  const TextureMapping& m = r.mapping;
  const float radius = glm::length(p.q);
  const float rho = std::sqrt(p.q.x * p.q.x + p.q.z * p.q.z);
  ProjectedLookup l;
  l.n = radius > 0.0f ? p.q / radius : glm::vec3(0.0f, 1.0f, 0.0f);
  l.s = rho > 1e-6f * radius ? glm::vec3(p.q.z, 0.0f, -p.q.x) / rho : glm::vec3(1.0f, 0.0f, 0.0f);
  l.t = glm::cross(l.n, l.s);
  const glm::vec2 uv(0.5f + std::atan2(p.q.x, p.q.z) * glm::one_over_two_pi<float>(),
                     std::acos(std::clamp(radius > 0.0f ? p.q.y / radius : 1.0f, -1.0f, 1.0f)) *
                         glm::one_over_pi<float>());
  // Huge but finite on the axis, so that footprintAt clamps it rather than dropping it.
  const float perU = glm::one_over_two_pi<float>() / std::max(rho, 1e-30f);
  const float perV = glm::one_over_pi<float>() / std::max(radius, 1e-30f);
  orient(l, r, glm::vec2(perU, perV) * m.scale);
  const auto derivative = [&](const glm::vec3& d) {
    return glm::vec2(glm::dot(d, l.s) * perU, -glm::dot(d, l.t) * perV) * m.scale;
  };
  l.footprint = finish(r, hit, uv * m.scale + m.offset, derivative(p.dqdx), derivative(p.dqdy));
  return l;
}

}  // namespace

ProjectedLookups projectLookups(const TextureRef& r, const MappingHit& hit) {
  const TextureMapping& m = r.mapping;
  ProjectedLookups out;
  glm::mat4 toMapping = m.fromSpace;
  if (m.space == MappingSpace::Object && hit.worldToObject)
    toMapping = toMapping * *hit.worldToObject;
  out.toMapping = glm::mat3(toMapping);
  MappingPoint p;
  p.q = glm::vec3(toMapping * glm::vec4(hit.position, 1.0f));
  p.dqdx = out.toMapping * hit.dpdx;
  p.dqdy = out.toMapping * hit.dpdy;
  const glm::vec3 n = glm::transpose(glm::inverse(out.toMapping)) * hit.normal;
  const float len2 = glm::dot(n, n);
  out.normal = len2 > 0.0f && std::isfinite(len2) ? n / std::sqrt(len2) : hit.normal;
  switch (m.kind) {
    case MappingKind::Uv:  // not projected: the caller reads the UVs
    case MappingKind::Planar:
      out.lookup[0] = planar(r, hit, p, out.normal, m.kind == MappingKind::Planar ? m.axis : 2);
      out.count = 1;
      return out;
    case MappingKind::Spherical:
      out.lookup[0] = spherical(r, hit, p);
      out.count = 1;
      return out;
    case MappingKind::Triplanar:
      break;
  }
  // Golus 2017: blend weights |n_axis|^sharpness, normalised to sum 1.
  glm::vec3 w(std::pow(std::abs(out.normal.x), m.sharpness),
              std::pow(std::abs(out.normal.y), m.sharpness),
              std::pow(std::abs(out.normal.z), m.sharpness));
  w /= w.x + w.y + w.z;
  float kept = 0.0f;
  for (int axis = 0; axis < 3; ++axis)
    if (w[axis] >= kMinTriplanarWeight) kept += w[axis];
  for (int axis = 0; axis < 3; ++axis) {
    if (!(w[axis] >= kMinTriplanarWeight)) continue;
    ProjectedLookup& l = out.lookup[out.count++];
    l = planar(r, hit, p, out.normal, axis);
    l.weight = w[axis] / kept;  // exactly 1 for a lone lookup
  }
  if (out.count == 0) {  // a non-finite normal: one lookup along z
    out.lookup[0] = planar(r, hit, p, glm::vec3(0.0f, 0.0f, 1.0f), 2);
    out.count = 1;
  }
  return out;
}

glm::vec4 lookupProjected(const Scene& scene, const TextureRef& r, const MappingHit& hit) {
  const SceneTexture& t = scene.textures[r.index];
  const ProjectedLookups lookups = projectLookups(r, hit);
  const auto value = [&](const ProjectedLookup& l) {
    const tex::Rgba c = tex::sample(*t.image, l.footprint, t.filter);
    return glm::vec4(c.r, c.g, c.b, c.a);
  };
  if (lookups.count == 1) return value(lookups.lookup[0]);
  glm::vec4 sum(0.0f);
  for (int i = 0; i < lookups.count; ++i)
    sum += lookups.lookup[i].weight * value(lookups.lookup[i]);
  return sum;
}

const ProjectedLookup& dominantLookup(const ProjectedLookups& lookups) {
  int best = 0;
  for (int i = 1; i < lookups.count; ++i)
    if (lookups.lookup[i].weight > lookups.lookup[best].weight) best = i;
  return lookups.lookup[best];
}

glm::vec3 whiteoutNormal(const ProjectedLookup& l, const glm::vec3& normal, const glm::vec3& nt) {
  // Golus 2017, "Whiteout blend": the tangent normal's slopes plus the surface normal's
  // components in the plane, its z scaled by the normal's component along the projection.
  const glm::vec3 blended(nt.x + glm::dot(normal, l.right), nt.y + glm::dot(normal, l.up),
                          nt.z * glm::dot(normal, l.n));
  return blended.x * l.right + blended.y * l.up + blended.z * l.n;
}

glm::vec3 normalToWorld(const ProjectedLookups& lookups, const glm::vec3& n,
                        const glm::vec3& fallback) {
  const glm::vec3 w = glm::transpose(lookups.toMapping) * n;
  const float len2 = glm::dot(w, w);
  return len2 > 1e-20f && std::isfinite(len2) ? w / std::sqrt(len2) : fallback;
}

}  // namespace tessera
