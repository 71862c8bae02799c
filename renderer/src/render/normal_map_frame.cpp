// The tangent frame normal maps are decoded in (shading.h, normalMapFrame): the mesh's vertex
// tangents or the frame of the triangle's UVs. Shared by shading and the baker.
#include <cmath>

#include "tessera/renderer/render/shading.h"

namespace tessera {

namespace {

// True for a UV transform that keeps the directions of increasing u and v (a positive
// per-axis scale and an offset): the mesh's tangents still point along u.
bool keepsUvDirections(const UvTransform& t) {
  return t.identity || (t.linear[0][1] == 0.0f && t.linear[1][0] == 0.0f && t.linear[0][0] > 0.0f &&
                        t.linear[1][1] > 0.0f);
}

}  // namespace

// The normal map's tangent frame at the hit, around the shading normal n: the mesh's vertex
// tangents (glTF TANGENT) when the triangle has them, interpolated and made orthogonal to n
// (Gram-Schmidt), the sign chosen so that the bitangent is the one the tangents define,
// w cross(N, T) with N the vertex normal, whichever way n faces; otherwise the frame from the
// triangle's UVs (those the normal map `r` reads, transformed: also when the transform
// turns the UV axes, which the vertex tangents do not follow).
mat::TangentFrame normalMapFrame(const HitTriangle& tri, const SurfaceHit& hit, const glm::vec3& n,
                                 const TextureRef& r) {
  if (tri.hasTangents() && keepsUvDirections(r.transform)) {
    const glm::vec4 t0 = tri.tangent(0), t1 = tri.tangent(1), t2 = tri.tangent(2);
    const glm::vec2 b = hit.barycentrics;
    const glm::vec3 t(tri.interpolatedTangent(b));
    const glm::vec3 tangent = t - glm::dot(t, n) * n;
    const float len2 = glm::dot(tangent, tangent);
    if (t0.w != 0.0f && t1.w != 0.0f && t2.w != 0.0f && len2 > 1e-12f) {
      const glm::vec3 vertexNormal =
          tri.hasNormals() ? tri.interpolatedNormal(b) : hit.geometricNormal;
      mat::TangentFrame frame;
      frame.tangent = tangent / std::sqrt(len2);
      const glm::vec3 bitangent = t0.w * glm::cross(vertexNormal, frame.tangent);
      frame.bitangentSign =
          glm::dot(glm::cross(n, frame.tangent), bitangent) >= 0.0f ? 1.0f : -1.0f;
      return frame;
    }
  }
  const int set = r.uvSet;
  return mat::tangentFromTriangle(
      tri.position(0), tri.position(1), tri.position(2), r.transform.apply(tri.uv(set, 0)),
      r.transform.apply(tri.uv(set, 1)), r.transform.apply(tri.uv(set, 2)), n);
}

}  // namespace tessera
