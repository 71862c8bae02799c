// Normal maps and bump maps as pure functions (namespace tessera::mat).
//
// Tangent space: x = tangent T (direction of increasing u), y = bitangent B, z = normal n.
// UVs follow the texturing convention (v = 0 is the top row of the image), so "up in the image"
// is the direction of DECREASING v: B = bitangentSign * cross(n, T) is oriented along -dp/dv.
// This is the glTF / OpenGL ("Y+", green up) normal-map convention; DirectX ("Y-") maps store
// the opposite green channel and are flipped on decode.
#pragma once

#include <glm/glm.hpp>

namespace tessera::mat {

enum class NormalMapConvention { OpenGL, DirectX };

// Tangent-space unit normal from an RGB texel in [0,1]: n = normalize(2 rgb - 1), with the
// green channel negated for DirectX maps. A degenerate texel (zero vector) decodes to (0,0,1).
glm::vec3 decodeNormalMap(const glm::vec3& rgb, NormalMapConvention convention);
// Two-channel normal maps (X, Y stored, Z reconstructed) are the texturing library's normal-xy
// codec: tex::decodeNormalXy (tessera/texturing/map_codec.h) is the one reconstruction.
// Inverse of decodeNormalMap for a unit tangent-space normal: rgb = (n + 1) / 2.
glm::vec3 encodeNormalMap(const glm::vec3& nTangent, NormalMapConvention convention);
// Normal-map strength: scales the slope (x/z, y/z) by strength, renormalised (0 = flat,
// 1 = as authored). z is clamped to >= 1e-3 so that slopes stay finite.
glm::vec3 scaleNormalStrength(const glm::vec3& nTangent, float strength);

struct TangentFrame {
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};  // unit, orthogonal to n
  float bitangentSign = 1.0f;           // B = bitangentSign * cross(n, tangent)
};

// Tangent of a triangle from its UVs, for meshes without tangents: dp/du and dp/dv solve
// [e1 e2] = [dp/du dp/dv] [duv1 duv2] (e = edge vectors), T = dp/du made orthogonal to n
// (Gram-Schmidt), bitangentSign chosen so B points along -dp/dv (image up). Degenerate UVs
// (zero UV area) fall back to an arbitrary orthonormal tangent with sign +1.
TangentFrame tangentFromTriangle(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                                 const glm::vec2& uv0, const glm::vec2& uv1, const glm::vec2& uv2,
                                 const glm::vec3& n);

// Perturbed world-space shading normal from a tangent-space normal:
// T' = normalize(T - n (n.T)), B = sign cross(n, T'), n' = normalize(x T' + y B + z n).
glm::vec3 perturbNormal(const glm::vec3& n, const glm::vec3& tangent, float bitangentSign,
                        const glm::vec3& nTangent);

// Bump mapping (Blinn 1978): the surface displaced by h(u, v) along n has, ignoring the
// curvature term h dn/du, the partial derivatives dp/du + strength dh/du n and
// dp/dv + strength dh/dv n; the perturbed normal is their normalised cross product, oriented to
// n's side (so mirrored UVs are handled). dhdu, dhdv: height derivatives per unit of u and v in
// world units; strength scales the height.
glm::vec3 bumpNormal(const glm::vec3& n, const glm::vec3& dpdu, const glm::vec3& dpdv, float dhdu,
                     float dhdv, float strength);

// A shading normal n whose mirror reflection of the view direction wo would point below the
// geometric surface (normal ng, on wo's side) -- the dark rim a strongly tilted normal map or
// an interpolated normal shows at grazing views -- rotated towards ng in the plane of n and ng,
// just far enough that the reflection rises threshold = min(0.9 (ng.wo), 0.01) above the
// surface; any other n is returned unchanged (bit for bit). Cycles does the same to every BSDF
// normal ("ensure_valid_reflection"). Closed form: with n(theta) = cos(theta) ng +
// sin(theta) x (x the unit tangential part of n), the reflection's height is
// ng.r = wz cos(2 theta) + wx sin(2 theta) (wz = ng.wo, wx = x.wo), so the largest admissible
// angle is 2 theta = atan2(wx, wz) + acos(threshold / |(wx, wz)|). Unit inputs; returns unit.
// Degenerate input (wo grazing or below ng, n parallel to ng) returns n.
glm::vec3 bendTowardsValidReflection(const glm::vec3& n, const glm::vec3& ng, const glm::vec3& wo);

// The shadowing term of Chiang, Li and Burley 2019, "Taming the Shadow Terminator" (eq. 4):
// a diffuse lobe shaded with a normal n that a normal or bump map (or the bend above) moved
// away from the smooth normal ns fades out smoothly towards ns's terminator instead of ending
// hard. g = (ns.wi) / ((n.wi)(ns.n)); G = 1 for g >= 1, 0 for g <= 0, else -g^3 + g^2 + g.
// Unit inputs. When n.wi or ns.n is not positive the term is 1 (the lobe is zero there or
// the frames disagree), so n == ns always gives exactly 1.
float bumpShadowing(const glm::vec3& ns, const glm::vec3& n, const glm::vec3& wi);

}  // namespace tessera::mat
