// A material's reference to a scene texture: the name the scene file gives, the index into
// Scene::textures the scene builder resolves it to, its mapping (scene/texture_mapping.h), the
// UV set it reads and the affine transform of those UVs (glTF KHR_texture_transform, or a
// scene texture object's "transform"), which applies to the lookup point and to its footprint
// alike.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <string>

#include "tessera/renderer/scene/texture_mapping.h"
#include "tessera/texturing/texture.h"

namespace tessera {

// uv' = linear * uv + offset. glTF's KHR_texture_transform is offset + R * S with
// S = diag(scale) and R the rotation by `rotation` radians counter-clockwise in UV space, whose
// v axis points down: u' = cos r u + sin r v, v' = -sin r u + cos r v (the matrix the
// extension's worked example, the sample models and other implementations use; the README's
// GLSL listing turns counter-clockwise with v up, which is the other rotation).
struct UvTransform {
  glm::mat2 linear{1.0f};
  glm::vec2 offset{0.0f};
  bool identity = true;  // lookups skip the transform (and stay bit-identical)

  static UvTransform fromGltf(const glm::vec2& offset, float rotation, const glm::vec2& scale) {
    UvTransform t;
    const float c = std::cos(rotation), s = std::sin(rotation);
    // glm is column-major: linear[c] is column c.
    t.linear = glm::mat2(glm::vec2(c, -s), glm::vec2(s, c)) * glm::mat2(scale.x, 0, 0, scale.y);
    t.offset = offset;
    t.identity = offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f);
    return t;
  }
  glm::vec2 apply(const glm::vec2& uv) const { return identity ? uv : linear * uv + offset; }
  // The footprint at the transformed point: the UV derivatives get the linear part.
  tex::Footprint apply(const tex::Footprint& fp) const {
    if (identity) return fp;
    tex::Footprint out = fp;
    const glm::vec2 uv = linear * glm::vec2(fp.u, fp.v) + offset;
    const glm::vec2 dx = linear * glm::vec2(fp.dudx, fp.dvdx);
    const glm::vec2 dy = linear * glm::vec2(fp.dudy, fp.dvdy);
    out.u = uv.x;
    out.v = uv.y;
    out.dudx = dx.x;
    out.dvdx = dx.y;
    out.dudy = dy.x;
    out.dvdy = dy.y;
    return out;
  }
};

struct TextureRef {
  std::string name;  // empty = none
  int index = -1;    // resolved by the scene builder
  int uvSet = 0;     // 0: the mesh's first UV set, 1: its second (TriangleMesh::uvs1)
  UvTransform transform;
  // Where the UVs come from: the mesh's (uv, the default) or a projection of the hit
  // (render/mapped_lookup.h); `uvSet` is not read by a projection, `transform` applies after it.
  TextureMapping mapping;
  bool present() const { return !name.empty(); }
  // The texture's footprint given those of the two UV sets at the hit.
  tex::Footprint footprint(const tex::Footprint& set0, const tex::Footprint& set1) const {
    return transform.apply(uvSet == 1 ? set1 : set0);
  }
};

}  // namespace tessera
