// Surface coverage at a hit: the alpha lookup and the mask / blend decision (alpha.h).
#include "tessera/renderer/render/alpha.h"

#include <algorithm>
#include <bit>

#include "tessera/renderer/render/sampler.h"

namespace tessera {

bool shapeHasAlpha(const Scene& scene, const Shape& shape) {
  std::vector<char> seen(scene.materials.size(), 0);
  for (const int m : shape.triangleMaterial) {
    // (Index checks: test scenes may leave materials out.)
    if (m < 0 || static_cast<std::size_t>(m) >= seen.size() || seen[static_cast<std::size_t>(m)])
      continue;
    seen[static_cast<std::size_t>(m)] = 1;
    if (hasAlpha(scene.materials[static_cast<std::size_t>(m)])) return true;
  }
  return false;
}

glm::vec2 alphaTexCoord(const TriangleMesh& mesh, const glm::uvec3& tri, const glm::vec2& b,
                        const TextureRef& texture) {
  const std::vector<glm::vec2>& uvs = texture.uvSet == 1 ? mesh.uvs1 : mesh.uvs;
  if (uvs.empty()) return glm::vec2(0.0f);
  const float b0 = 1.0f - b.x - b.y;
  return texture.transform.apply(b0 * uvs[tri.x] + b.x * uvs[tri.y] + b.y * uvs[tri.z]);
}

float surfaceAlpha(const Scene& scene, const Material& material, const Shape& shape, int triangle,
                   const glm::vec2& b) {
  const ScalarInput& a = material.alpha.alpha;
  if (a.texture.index < 0) return std::clamp(a.value, 0.0f, 1.0f);
  const glm::vec2 uv = alphaTexCoord(
      shape.mesh, shape.mesh.triangles[static_cast<std::size_t>(triangle)], b, a.texture);
  const SceneTexture& t = scene.textures[static_cast<std::size_t>(a.texture.index)];
  tex::Footprint fp;
  fp.u = uv.x;
  fp.v = uv.y;
  const tex::Rgba c = tex::sample(*t.image, fp, t.filter);
  float v = a.channel == 0 ? c.r : a.channel == 1 ? c.g : a.channel == 2 ? c.b : c.a;
  if (a.invert) v = 1.0f - v;
  return std::clamp(a.value * v, 0.0f, 1.0f);
}

float alphaHash(const glm::vec3& origin, const glm::vec3& direction, int shape, int triangle) {
  const auto bits = [](float x) { return uint64_t(std::bit_cast<uint32_t>(x)); };
  uint64_t h = mix64((uint64_t(uint32_t(shape)) << 32) | uint32_t(triangle));
  h = mix64(h ^ (bits(origin.x) | bits(origin.y) << 32));
  h = mix64(h ^ (bits(origin.z) | bits(direction.x) << 32));
  h = mix64(h ^ (bits(direction.y) | bits(direction.z) << 32));
  return static_cast<float>(h >> 40) * 0x1p-24f;
}

bool hitExists(const Scene& scene, int shape, int triangle, const glm::vec2& b,
               const glm::vec3& origin, const glm::vec3& direction) {
  const Shape& s = scene.shapes[static_cast<std::size_t>(shape)];
  const int m = s.triangleMaterial[static_cast<std::size_t>(triangle)];
  const Material& material = scene.materials[static_cast<std::size_t>(m)];
  switch (material.alpha.mode) {
    case AlphaMode::Opaque:
      return true;
    case AlphaMode::Mask:
      return surfaceAlpha(scene, material, s, triangle, b) >= material.alpha.cutoff;
    case AlphaMode::Blend:
      return alphaHash(origin, direction, shape, triangle) <
             surfaceAlpha(scene, material, s, triangle, b);
  }
  return true;
}

}  // namespace tessera
