#include "tessera/renderer/render/differentials.h"

#include <algorithm>
#include <cmath>

namespace tessera {

namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::vec3 orZero(const glm::vec3& v) {
  return finite(v) ? v : glm::vec3(0.0f);
}

float clampDerivative(float v) {
  return std::isfinite(v) ? std::clamp(v, -kMaxUvDerivative, kMaxUvDerivative) : 0.0f;
}

// Least-squares barycentric derivatives: dp = e1 b1 + e2 b2 (normal equations of the 3x2
// system; the 2x2 Gram matrix is singular only for degenerate triangles).
glm::vec2 barycentricDerivative(const glm::vec3& e1, const glm::vec3& e2, const glm::vec3& dp) {
  const float a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
  const float det = a * c - b * b;
  if (!(std::abs(det) > 1e-30f)) return glm::vec2(0.0f);
  const float r1 = glm::dot(e1, dp), r2 = glm::dot(e2, dp);
  const glm::vec2 db((c * r1 - b * r2) / det, (a * r2 - b * r1) / det);
  return std::isfinite(db.x) && std::isfinite(db.y) ? db : glm::vec2(0.0f);
}

// Derivative of n = N / |N| given dN (pbrt-v3 §10.1.1): (dN |N|^2 - N (N . dN)) / |N|^3.
glm::vec3 normalisedDerivative(const glm::vec3& N, const glm::vec3& dN) {
  const float len2 = glm::dot(N, N);
  if (!(len2 > 0.0f)) return glm::vec3(0.0f);
  const float len = std::sqrt(len2);
  return orZero((dN * len2 - N * glm::dot(N, dN)) / (len2 * len));
}

}  // namespace

float differentialScale(int spp) {
  return std::max(0.125f, 1.0f / std::sqrt(static_cast<float>(std::max(spp, 1))));
}

bool transferToSurface(const Ray& ray, const RayDifferential& rd, const glm::vec3& p,
                       const glm::vec3& n, glm::vec3& dpdx, glm::vec3& dpdy) {
  if (!rd.valid) return false;
  // Intersect each offset ray o' + t d' with the plane n . (x - p) = 0.
  auto hitPlane = [&](const glm::vec3& o, const glm::vec3& d, glm::vec3& out) {
    const float denom = glm::dot(n, d);
    if (!(std::abs(denom) > 1e-12f)) return false;
    const float t = glm::dot(n, p - o) / denom;
    out = o + t * d - p;
    return finite(out);
  };
  return hitPlane(ray.origin + rd.dOriginDx, ray.direction + rd.dDirectionDx, dpdx) &&
         hitPlane(ray.origin + rd.dOriginDy, ray.direction + rd.dDirectionDy, dpdy);
}

SurfaceDifferentials attributeDifferentials(const TriangleMesh& m, const glm::uvec3& tri,
                                            const glm::vec3& dpdx, const glm::vec3& dpdy,
                                            const glm::vec3& shadingN) {
  return attributeDifferentials(HitTriangle(m, tri, nullptr), dpdx, dpdy, shadingN);
}

SurfaceDifferentials attributeDifferentials(const HitTriangle& tri, const glm::vec3& dpdx,
                                            const glm::vec3& dpdy, const glm::vec3& shadingN) {
  SurfaceDifferentials sd;
  sd.dpdx = dpdx;
  sd.dpdy = dpdy;
  const glm::vec3 p0 = tri.position(0);
  const glm::vec3 e1 = tri.position(1) - p0;
  const glm::vec3 e2 = tri.position(2) - p0;
  const glm::vec2 bx = barycentricDerivative(e1, e2, dpdx);
  const glm::vec2 by = barycentricDerivative(e1, e2, dpdy);
  if (tri.hasUvs()) {
    const glm::vec2 t1 = tri.uv(1) - tri.uv(0), t2 = tri.uv(2) - tri.uv(0);
    sd.duvdx = t1 * bx.x + t2 * bx.y;
    sd.duvdy = t1 * by.x + t2 * by.y;
  }
  if (tri.hasUvs(1)) {
    const glm::vec2 t1 = tri.uv(1, 1) - tri.uv(1, 0), t2 = tri.uv(1, 2) - tri.uv(1, 0);
    sd.duv1dx = t1 * bx.x + t2 * bx.y;
    sd.duv1dy = t1 * by.x + t2 * by.y;
  }
  if (tri.hasNormals()) {
    const glm::vec3 n0 = tri.normal(0);
    const glm::vec3 n1 = tri.normal(1) - n0, n2 = tri.normal(2) - n0;
    sd.dndx = normalisedDerivative(shadingN, n1 * bx.x + n2 * bx.y);
    sd.dndy = normalisedDerivative(shadingN, n1 * by.x + n2 * by.y);
  }
  return sd;
}

RayDifferential reflectDifferential(const glm::vec3& d, const glm::vec3& n,
                                    const SurfaceDifferentials& sd, const RayDifferential& in) {
  // r = d - 2 (d.n) n  =>  dr = dd - 2 [ (d.n) dn + (dd.n + d.dn) n ]   (Igehy 1999, eq. 14)
  RayDifferential out;
  out.valid = in.valid;
  const float dn = glm::dot(d, n);
  auto reflect = [&](const glm::vec3& dd, const glm::vec3& dN) {
    return orZero(dd - 2.0f * (dn * dN + (glm::dot(dd, n) + glm::dot(d, dN)) * n));
  };
  out.dOriginDx = sd.dpdx;
  out.dOriginDy = sd.dpdy;
  out.dDirectionDx = reflect(in.dDirectionDx, sd.dndx);
  out.dDirectionDy = reflect(in.dDirectionDy, sd.dndy);
  return out;
}

RayDifferential refractDifferential(const glm::vec3& d, const glm::vec3& n, float eta,
                                    const glm::vec3& t, const SurfaceDifferentials& sd,
                                    const RayDifferential& in) {
  // t = eta d + (eta c - k) n, with c = -d.n (n faces the incoming side) and
  // k = cos(theta_t) = sqrt(1 - eta^2 (1 - c^2)) = -t.n. Differentiating (Igehy 1999, eq. 15):
  // dt = eta dd + (eta dc - dk) n + (eta c - k) dn, dc = -(dd.n + d.dn), dk = eta^2 c dc / k.
  RayDifferential out;
  out.valid = in.valid;
  const float c = -glm::dot(d, n);
  const float k = -glm::dot(t, n);
  auto refract = [&](const glm::vec3& dd, const glm::vec3& dN) {
    const float dc = -(glm::dot(dd, n) + glm::dot(d, dN));
    const float dk = k > 1e-6f ? eta * eta * c * dc / k : 0.0f;
    return orZero(eta * dd + (eta * dc - dk) * n + (eta * c - k) * dN);
  };
  out.dOriginDx = sd.dpdx;
  out.dOriginDy = sd.dpdy;
  out.dDirectionDx = refract(in.dDirectionDx, sd.dndx);
  out.dDirectionDy = refract(in.dDirectionDy, sd.dndy);
  return out;
}

tex::Footprint footprintAt(const glm::vec2& uv, const glm::vec2& duvdx, const glm::vec2& duvdy) {
  tex::Footprint fp;
  fp.u = uv.x;
  fp.v = uv.y;
  fp.dudx = clampDerivative(duvdx.x);
  fp.dvdx = clampDerivative(duvdx.y);
  fp.dudy = clampDerivative(duvdy.x);
  fp.dvdy = clampDerivative(duvdy.y);
  return fp;
}

tex::Footprint footprintAt(const glm::vec2& uv, const SurfaceDifferentials& sd) {
  return footprintAt(uv, sd.duvdx, sd.duvdy);
}

void footprintsAt(const glm::vec2& uv, const glm::vec2& uv1, const SurfaceDifferentials* sd,
                  tex::Footprint& set0, tex::Footprint& set1) {
  set0 = sd ? footprintAt(uv, *sd) : tex::Footprint{};
  set0.u = uv.x;
  set0.v = uv.y;
  set1 = sd ? footprintAt(uv1, sd->duv1dx, sd->duv1dy) : tex::Footprint{};
  set1.u = uv1.x;
  set1.v = uv1.y;
}

}  // namespace tessera
