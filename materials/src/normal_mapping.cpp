// Normal-map decoding, tangent construction and bump mapping (see normal_mapping.h).
#include "tessera/materials/normal_mapping.h"

#include "tessera/materials/bsdf.h"

#include <algorithm>
#include <cmath>

namespace tessera::mat {

namespace {
constexpr float kMinSlopeZ = 1e-3f;

glm::vec3 normalizeOr(const glm::vec3& v, const glm::vec3& fallback) {
  const float len2 = glm::dot(v, v);
  return len2 > 1e-20f ? v / std::sqrt(len2) : fallback;
}
}  // namespace

glm::vec3 decodeNormalMap(const glm::vec3& rgb, NormalMapConvention convention) {
  glm::vec3 n = 2.0f * rgb - 1.0f;
  if (convention == NormalMapConvention::DirectX) n.y = -n.y;
  return normalizeOr(n, glm::vec3(0.0f, 0.0f, 1.0f));
}

glm::vec3 encodeNormalMap(const glm::vec3& nTangent, NormalMapConvention convention) {
  glm::vec3 n = nTangent;
  if (convention == NormalMapConvention::DirectX) n.y = -n.y;
  return 0.5f * (n + 1.0f);
}

glm::vec3 scaleNormalStrength(const glm::vec3& nTangent, float strength) {
  const float z = std::max(nTangent.z, kMinSlopeZ);
  return glm::normalize(glm::vec3(strength * nTangent.x / z, strength * nTangent.y / z, 1.0f));
}

TangentFrame tangentFromTriangle(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                                 const glm::vec2& uv0, const glm::vec2& uv1, const glm::vec2& uv2,
                                 const glm::vec3& n) {
  const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
  const float det = d1.x * d2.y - d2.x * d1.y;
  TangentFrame frame;
  frame.tangent = Frame::fromNormal(n).t;
  const float scale = std::max(glm::dot(e1, e1), glm::dot(e2, e2));
  if (!(std::abs(det) > 1e-12f) || !(scale > 0.0f)) return frame;
  // Invert the 2x2 UV matrix: dp/du = (dv2 e1 - dv1 e2) / det, dp/dv = (du1 e2 - du2 e1) / det.
  const glm::vec3 dpdu = (d2.y * e1 - d1.y * e2) / det;
  const glm::vec3 dpdv = (d1.x * e2 - d2.x * e1) / det;
  const glm::vec3 t = dpdu - n * glm::dot(n, dpdu);
  if (!(glm::dot(t, t) > 1e-12f * glm::dot(dpdu, dpdu))) return frame;
  frame.tangent = glm::normalize(t);
  // B must point along -dp/dv (texture v grows downwards, normal-map green grows upwards).
  frame.bitangentSign = glm::dot(glm::cross(n, frame.tangent), -dpdv) < 0.0f ? -1.0f : 1.0f;
  return frame;
}

glm::vec3 perturbNormal(const glm::vec3& n, const glm::vec3& tangent, float bitangentSign,
                        const glm::vec3& nTangent) {
  // Gram-Schmidt: the interpolated tangent is generally not orthogonal to the shading normal.
  const glm::vec3 t = normalizeOr(tangent - n * glm::dot(n, tangent), Frame::fromNormal(n).t);
  const glm::vec3 b = (bitangentSign < 0.0f ? -1.0f : 1.0f) * glm::cross(n, t);
  return normalizeOr(nTangent.x * t + nTangent.y * b + nTangent.z * n, n);
}

glm::vec3 bumpNormal(const glm::vec3& n, const glm::vec3& dpdu, const glm::vec3& dpdv, float dhdu,
                     float dhdv, float strength) {
  // Blinn 1978: p'(u, v) = p + h n, dp'/du ~= dp/du + dh/du n (the h dn/du term is dropped).
  const glm::vec3 pu = dpdu + (strength * dhdu) * n;
  const glm::vec3 pv = dpdv + (strength * dhdv) * n;
  const glm::vec3 c = glm::cross(pu, pv);
  // Orient by the unperturbed parametrisation: a mirrored UV layout flips cross(dpdu, dpdv).
  const float side = glm::dot(glm::cross(dpdu, dpdv), n) < 0.0f ? -1.0f : 1.0f;
  const glm::vec3 result = normalizeOr(side * c, n);
  return glm::dot(result, n) > 0.0f ? result : n;
}

glm::vec3 bendTowardsValidReflection(const glm::vec3& n, const glm::vec3& ng, const glm::vec3& wo) {
  const float wz = glm::dot(ng, wo);
  if (!(wz > 0.0f)) return n;
  const float threshold = std::min(0.9f * wz, 0.01f);
  const float nwo = glm::dot(n, wo);
  const glm::vec3 r = 2.0f * nwo * n - wo;  // the mirror reflection of wo about n
  if (glm::dot(ng, r) >= threshold) return n;
  const glm::vec3 tangential = n - glm::dot(n, ng) * ng;
  const float length = glm::length(tangential);
  if (!(length > 1e-7f)) return n;
  const glm::vec3 x = tangential / length;
  const float wx = glm::dot(x, wo);
  const float a = std::sqrt(wz * wz + wx * wx);
  const float twoTheta = std::atan2(wx, wz) + std::acos(std::min(threshold / a, 1.0f));
  const float theta = 0.5f * twoTheta;
  return glm::normalize(std::cos(theta) * ng + std::sin(theta) * x);
}

float bumpShadowing(const glm::vec3& ns, const glm::vec3& n, const glm::vec3& wi) {
  if (ns == n) return 1.0f;  // exactly, whatever the rounding of ns.n
  const float d = glm::dot(n, wi) * glm::dot(ns, n);
  if (!(d > 0.0f)) return 1.0f;
  const float g = glm::dot(ns, wi) / d;
  if (g >= 1.0f) return 1.0f;
  if (g <= 0.0f) return 0.0f;
  return g * (1.0f + g * (1.0f - g));  // -g^3 + g^2 + g
}

}  // namespace tessera::mat
