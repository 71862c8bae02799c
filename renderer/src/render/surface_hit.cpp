// Hits on instances: the attributes makeSurfaceHit gives, from the prototype's triangle placed
// by the instance's transform (out of line: world-space shapes never come here).
#include "tessera/renderer/render/surface_hit.h"

namespace tessera {

SurfaceHit makeInstanceSurfaceHit(const Scene& scene, const RayHit& hit) {
  const Shape& shape = scene.shapes[hit.shape];
  const MeshPlacement& place = shape.instances[hit.instance];
  const HitTriangle tri(shape.mesh, shape.mesh.triangles[hit.triangle], &place);
  // Embree weights the mesh's vertices 1 and 2; a mirroring placement swaps those corners.
  const glm::vec2 b = place.mirrored ? glm::vec2(hit.b2, hit.b1) : glm::vec2(hit.b1, hit.b2);
  const float b0 = 1.0f - b.x - b.y;
  SurfaceHit s;
  const glm::vec3 p0 = tri.position(0), p1 = tri.position(1), p2 = tri.position(2);
  s.position = b0 * p0 + b.x * p1 + b.y * p2;
  const glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
  const float len2 = glm::dot(c, c);
  s.geometricNormal = len2 > 0.0f ? c * fastRsqrt(len2) : glm::vec3(0.0f, 0.0f, 1.0f);
  s.shadingNormal = s.geometricNormal;
  if (tri.hasNormals()) {
    const glm::vec3 n = b0 * tri.normal(0) + b.x * tri.normal(1) + b.y * tri.normal(2);
    const float nl2 = glm::dot(n, n);
    if (nl2 > 0.0f && std::isfinite(nl2)) {
      s.shadingNormal = n * fastRsqrt(nl2);
      // Keep the shading normal on the geometric normal's side.
      if (glm::dot(s.shadingNormal, s.geometricNormal) < 0.0f) s.shadingNormal = -s.shadingNormal;
    }
  }
  if (tri.hasUvs()) s.uv = b0 * tri.uv(0) + b.x * tri.uv(1) + b.y * tri.uv(2);
  if (tri.hasUvs(1)) s.uv1 = b0 * tri.uv(1, 0) + b.x * tri.uv(1, 1) + b.y * tri.uv(1, 2);
  if (!shape.mesh.colors.empty()) {
    s.vertexColor = b0 * tri.color(0) + b.x * tri.color(1) + b.y * tri.color(2);
  }
  s.barycentrics = b;
  s.shape = hit.shape;
  s.triangle = hit.triangle;
  s.instance = hit.instance;
  s.material = shape.triangleMaterial[hit.triangle];
  return s;  // never an emitter: emissive meshes are not instanced
}

}  // namespace tessera
