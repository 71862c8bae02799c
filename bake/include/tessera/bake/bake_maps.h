// The kinds of map `tessera bake` writes, each defined once: its name, channels, how an 8- or
// 16-bit file stores it, and (bake_maps.cpp) its evaluator at a texel. Adding a map: a value in
// BakeMapKind, its row in kBakeMaps at the same position, its evaluator in bake_maps.cpp's
// table; names, help and the command's parsing follow from the table.
//
// Thread-safety: constant data and pure functions.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace tessera::bake {

enum class BakeMapKind {
  Ao,
  Cavity,
  Curvature,
  Albedo,
  Roughness,
  Metallic,
  Normal,
  Height,
  Position,
  ObjectNormal,
};

struct BakeMapInfo {
  BakeMapKind kind;
  std::string_view name;
  int channels;  // 1 or 3
  bool srgb;     // an 8- or 16-bit file stores it sRGB-encoded (colour); else linear
  std::string_view help;
};

inline constexpr std::array<BakeMapInfo, 10> kBakeMaps = {{
    {BakeMapKind::Ao, "ao", 1, false,
     "ambient occlusion: cosine rays against the whole scene (--ao-radius, --rays)"},
    {BakeMapKind::Cavity, "cavity", 1, false,
     "concave parts, as the cavity mask: clamp(-H x scale, 0, 1) (--curvature-scale)"},
    {BakeMapKind::Curvature, "curvature", 1, false,
     "convex parts, as the curvature mask: clamp(H x scale, 0, 1)"},
    {BakeMapKind::Albedo, "albedo", 3, true, "base colour of the flattened layer stack"},
    {BakeMapKind::Roughness, "roughness", 1, false, "roughness of the flattened layer stack"},
    {BakeMapKind::Metallic, "metallic", 1, false, "metalness of the flattened layer stack"},
    {BakeMapKind::Normal, "normal", 3, false,
     "tangent-space normal (OpenGL, the renderer's frame): the high-poly source's when there "
     "is one (--from, or a subdivided shape), else the flattened stack's normal maps"},
    {BakeMapKind::Height, "height", 1, false,
     "high-poly offset along the normal: 0.5 + d / (2 cage)"},
    {BakeMapKind::Position, "position", 3, false,
     "world position, the shape's bounding box mapped to [0, 1]"},
    {BakeMapKind::ObjectNormal, "object_normal", 3, false,
     "shading normal in the shape's object space, (n + 1) / 2"},
}};

constexpr const BakeMapInfo& bakeMapInfo(BakeMapKind k) {
  return kBakeMaps[static_cast<int>(k)];
}

// The kind named `name`; false if there is none.
bool parseBakeMap(std::string_view name, BakeMapKind& out);
// "ao, cavity, ..." for messages.
std::string bakeMapNames();

}  // namespace tessera::bake
