// How a texture input finds its texture coordinates at a hit (docs/scene-format.md, "Texture
// mapping"): from the mesh's UVs (the default), or projected from the hit's position, so that
// meshes without UVs can be textured. The kinds are listed once, in kMappingKinds; the parser,
// its error message and the documentation follow that table. Evaluation (lookups, footprints,
// normal-map reorientation) is in render/mapped_lookup.h.
//
// Plain data, copied with the texture reference that carries it; no allocation, no shared
// state. A default-constructed mapping is `uv`: lookups take the existing UV path unchanged.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <string_view>

#include "tessera/renderer/scene/json_reader.h"

namespace tessera {

enum class MappingKind {
  Uv,         // the mesh's UV set (uv_set) and the texture's UV transform: today's lookups
  Planar,     // one projection along an axis of the mapping space
  Triplanar,  // three planar projections along x, y, z blended by |n|^sharpness
  Spherical,  // longitude / latitude around the mapping space's origin
};

struct MappingKindInfo {
  MappingKind kind;
  std::string_view name;  // the JSON "type"
  std::string_view help;  // one line for the documentation and messages
};

// The one table of mapping kinds, indexed by MappingKind.
inline constexpr std::array<MappingKindInfo, 4> kMappingKinds{{
    {MappingKind::Uv, "uv", "the mesh's UVs (default)"},
    {MappingKind::Planar, "planar", "projection along one axis of the mapping space"},
    {MappingKind::Triplanar, "triplanar", "three axis projections blended by the normal"},
    {MappingKind::Spherical, "spherical", "longitude/latitude around the mapping origin"},
}};

constexpr const MappingKindInfo& mappingKindInfo(MappingKind k) {
  return kMappingKinds[static_cast<std::size_t>(k)];
}

// Which coordinates the projection reads: the shape's own (before its "transform": the
// texture moves with the object) or the world's (the object slides through the texture).
enum class MappingSpace { Object, World };

// A projected mapping. The hit is taken to `space`, then by the inverse of `transform` to the
// mapping space, where (a = the projection axis, s and t the plane's right and up axes, chosen
// per side so that the image is never mirrored, render/mapped_lookup.h):
//   planar, triplanar   (u, v) = (q . s, -(q . t)) * scale + offset
//   spherical           u = 0.5 + atan2(q.x, -q.z) / 2pi, v = acos(q.y / |q|) / pi, then
//                       (u, v) * scale + offset
// and the texture's own UV transform applies after that.
struct TextureMapping {
  MappingKind kind = MappingKind::Uv;
  MappingSpace space = MappingSpace::Object;
  glm::mat4 fromSpace{1.0f};  // inverse of the mapping's "transform"
  glm::vec2 scale{1.0f};      // texture repeats per unit of the mapping space
  glm::vec2 offset{0.0f};
  float sharpness = 4.0f;  // triplanar: blend weights |n_axis|^sharpness, normalised
  int axis = 2;            // planar: 0, 1, 2 = x, y, z (the direction projected along)
  bool projected() const { return kind != MappingKind::Uv; }
};

// Reads the "mapping" key of a texture input's object form, if present: a kind name, or
// {"type", "space", "transform", "scale", "offset", "sharpness" (triplanar), "axis" (planar)}.
// Throws InputError naming the key for an unknown kind or a bad value.
void parseTextureMapping(JsonObject& textureObject, TextureMapping& mapping);

}  // namespace tessera
