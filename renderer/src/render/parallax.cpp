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

// The view trace through whichever surface `trace` and `gradient` read.
template <class Trace, class Gradient>
bool traceWith(const ParallaxInput& input, const ParallaxFrame& frame, const glm::vec2& uv,
               const glm::vec3& wo, ParallaxResult& out, const Trace& trace,
               const Gradient& gradient) {
  tex::HeightRay ray;
  ray.u = uv.x;
  ray.v = uv.y;
  ray.depth = 0;
  if (!textureDirection(frame, -wo, ray) || !(ray.ddepth > 0)) return false;
  const tex::HeightHit hit = trace(ray, options(input));
  if (hit.outcome == tex::HeightOutcome::Miss) return false;
  out.point.input = &input;
  out.point.frame = frame;
  out.point.u = hit.u;
  out.point.v = hit.v;
  out.point.depth = hit.depth;
  out.offset = glm::vec2(static_cast<float>(hit.u - ray.u), static_cast<float>(hit.v - ray.v));
  // The surface is hit + (h - 1) depth normal: its normal is a bump map of strength `depth`.
  float dhdu = 0, dhdv = 0;
  gradient(static_cast<float>(hit.u), static_cast<float>(hit.v), dhdu, dhdv);
  const glm::vec3 n =
      mat::bumpNormal(frame.normal, frame.dpdu, frame.dpdv, dhdu, dhdv, frame.depth);
  const bool finite = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
  out.normal = finite && glm::dot(n, n) > 0.0f ? glm::normalize(n) : frame.normal;
  return true;
}

// The top of the tallest column touching (u, v) of a surface read by `height`.
template <class Height>
float columnTop(const tex::HeightField& grid, double u, double v, const Height& height) {
  const float eu = 0.25f / grid.width(), ev = 0.25f / grid.height();
  const auto fu = static_cast<float>(u), fv = static_cast<float>(v);
  return std::max(std::max(height(fu - eu, fv - ev), height(fu + eu, fv - ev)),
                  std::max(height(fu - eu, fv + ev), height(fu + eu, fv + ev)));
}

const tex::HeightField* blendGrid(const tex::HeightBlend& blend) {
  for (int i = 0; i < blend.count; ++i)
    if (blend.fields[static_cast<std::size_t>(i)]) return blend.fields[static_cast<std::size_t>(i)];
  return nullptr;
}

}  // namespace

bool traceParallax(const ParallaxInput& input, const ParallaxFrame& frame, const glm::vec2& uv,
                   const glm::vec3& wo, ParallaxResult& out) {
  if (!input.field) return false;
  const tex::HeightField& field = *input.field;
  return traceWith(
      input, frame, uv, wo, out,
      [&](const tex::HeightRay& ray, const tex::HeightTraceOptions& o) {
        return tex::traceHeightField(field, ray, o);
      },
      [&](float u, float v, float& dhdu, float& dhdv) { field.gradient(u, v, dhdu, dhdv); });
}

bool traceLayeredParallax(const ParallaxInput& input, const LayerHeights& heights,
                          const ParallaxFrame& frame, const glm::vec2& uv, const glm::vec3& wo,
                          ParallaxResult& out) {
  const tex::HeightBlend blend = heights.blend();
  if (!tex::validHeightBlend(blend)) return false;
  out.point.heights = heights;
  return traceWith(
      input, frame, uv, wo, out,
      [&](const tex::HeightRay& ray, const tex::HeightTraceOptions& o) {
        return tex::traceBlendedHeightField(blend, ray, o);
      },
      [&](float u, float v, float& dhdu, float& dhdv) {
        tex::blendedGradient(blend, u, v, dhdu, dhdv);
      });
}

bool parallaxShadowed(const ParallaxPoint& point, const glm::vec3& wi) {
  if (point.input == nullptr) return false;
  tex::HeightRay ray;
  if (!textureDirection(point.frame, wi, ray)) return false;
  // The shadow ray leaves from the top of the tallest column touching the hit (a view ray may
  // stop on a column's wall, which a smooth surface does not have), lifted by
  // kParallaxShadowLift: without the lift each step up of the piecewise-constant field towards
  // a grazing light (8-bit quantisation, small bumps) would cast a sliver of shadow that the
  // smooth surface does not have. Occluders higher than that (a brick over its mortar) shadow.
  const auto lifted = [&](float top) {
    const double depth = std::min(point.depth, 1.0 - static_cast<double>(top));
    return std::max(0.0, depth - kParallaxShadowLift);
  };
  if (point.heights) {
    const tex::HeightBlend blend = point.heights->blend();
    const tex::HeightField* grid = blendGrid(blend);
    if (grid == nullptr || !tex::validHeightBlend(blend)) return false;
    const float top = columnTop(*grid, point.u, point.v, [&](float u, float v) {
      return tex::blendedHeightAt(blend, u, v);
    });
    return tex::blendedHeightFieldShadow(blend, point.u, point.v, lifted(top), ray.du, ray.dv,
                                         ray.ddepth, options(*point.input))
        .shadowed;
  }
  if (!point.input->field) return false;
  const tex::HeightField& field = *point.input->field;
  const float top =
      columnTop(field, point.u, point.v, [&](float u, float v) { return field.heightAt(u, v); });
  return tex::heightFieldShadow(field, point.u, point.v, lifted(top), ray.du, ray.dv, ray.ddepth,
                                options(*point.input))
      .shadowed;
}

}  // namespace tessera
