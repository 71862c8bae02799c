// Parallax occlusion mapping at a hit: world directions to texture space, the view trace and
// the height-field normal, and the self-shadow test of next-event directions.
#include "tessera/renderer/render/parallax.h"

#include <algorithm>
#include <cmath>

#include "tessera/materials/normal_mapping.h"

namespace tessera {

namespace {

// d = a dpdu + b dpdv + c normal, solved exactly (the UV derivatives need not be orthogonal to
// the shading normal); (du, dv, ddepth) = (a, b, -c / depth). False for a degenerate frame.
bool textureDirection(const ParallaxFrame& f, const glm::vec3& d, tex::HeightRay& ray) {
  const glm::mat3 basis(f.dpdu, f.dpdv, f.normal);
  const float det = glm::determinant(basis);
  if (!(std::abs(det) > 1e-30f) || !(f.depth > 0.0f)) return false;
  const glm::vec3 abc = glm::inverse(basis) * d;
  if (!std::isfinite(abc.x) || !std::isfinite(abc.y) || !std::isfinite(abc.z)) return false;
  ray.du = abc.x;
  ray.dv = abc.y;
  ray.ddepth = -static_cast<double>(abc.z) / f.depth;
  return true;
}

tex::HeightTraceOptions options(const ParallaxInput& input) {
  return {input.method, input.steps, 8};
}

}  // namespace

bool traceParallax(const ParallaxInput& input, const ParallaxFrame& frame, const glm::vec2& uv,
                   const glm::vec3& wo, ParallaxResult& out) {
  if (!input.field) return false;
  tex::HeightRay ray;
  ray.u = uv.x;
  ray.v = uv.y;
  ray.depth = 0;
  if (!textureDirection(frame, -wo, ray) || !(ray.ddepth > 0)) return false;
  const tex::HeightHit hit = tex::traceHeightField(*input.field, ray, options(input));
  if (hit.outcome == tex::HeightOutcome::Miss) return false;
  out.point = {&input, frame, hit.u, hit.v, hit.depth};
  out.offset = glm::vec2(static_cast<float>(hit.u - ray.u), static_cast<float>(hit.v - ray.v));
  // The surface is hit + (h - 1) depth normal: its normal is a bump map of strength `depth`.
  float dhdu = 0, dhdv = 0;
  input.field->gradient(static_cast<float>(hit.u), static_cast<float>(hit.v), dhdu, dhdv);
  const glm::vec3 n =
      mat::bumpNormal(frame.normal, frame.dpdu, frame.dpdv, dhdu, dhdv, frame.depth);
  const bool finite = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
  out.normal = finite && glm::dot(n, n) > 0.0f ? glm::normalize(n) : frame.normal;
  return true;
}

bool parallaxShadowed(const ParallaxPoint& point, const glm::vec3& wi) {
  if (point.input == nullptr || !point.input->field) return false;
  tex::HeightRay ray;
  if (!textureDirection(point.frame, wi, ray)) return false;
  // The shadow ray leaves from the top of the tallest column touching the hit (a view ray may
  // stop on a column's wall, which a smooth surface does not have), lifted by
  // kParallaxShadowLift: without the lift each step up of the piecewise-constant field towards
  // a grazing light (8-bit quantisation, small bumps) would cast a sliver of shadow that the
  // smooth surface does not have. Occluders higher than that (a brick over its mortar) shadow.
  const tex::HeightField& field = *point.input->field;
  const float eu = 0.25f / field.width(), ev = 0.25f / field.height();
  const auto u = static_cast<float>(point.u), v = static_cast<float>(point.v);
  const float top =
      std::max(std::max(field.heightAt(u - eu, v - ev), field.heightAt(u + eu, v - ev)),
               std::max(field.heightAt(u - eu, v + ev), field.heightAt(u + eu, v + ev)));
  const double depth = std::min(point.depth, 1.0 - static_cast<double>(top));
  const double lifted = std::max(0.0, depth - kParallaxShadowLift);
  return tex::heightFieldShadow(field, point.u, point.v, lifted, ray.du, ray.dv, ray.ddepth,
                                options(*point.input))
      .shadowed;
}

}  // namespace tessera
