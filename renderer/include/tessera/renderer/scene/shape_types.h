// Where a shape's geometry comes from (docs/scene-format.md, "shapes"): one struct per JSON
// `type`, with its parameters and its parse + validation. The common keys (material,
// transform, flip_normals, subdivision, displacement) stay in ShapeDecl (scene_desc.h); the
// builder (scene_builder.cpp) turns each source into a mesh or a subdivision control mesh.
#pragma once

#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "tessera/renderer/scene/kind_table.h"

namespace tessera {

// Tags: built-ins whose triangles are made directly, and built-in subdivision control meshes
// (always subdivided, default level 3).
struct BuiltinMesh {};
struct BuiltinControlMesh {};

// "mesh": a triangle mesh file (.obj with .mtl, .gltf, .glb); with "subdivision" an .obj
// control mesh.
struct MeshFile {
  static constexpr std::string_view kType = "mesh";
  std::string file;  // "file", required: resolved path

  static MeshFile parse(JsonObject& o, const ParseContext& context);
};

// "quad": the unit square in the XZ plane centred at the origin, normal +Y.
struct QuadShape : BuiltinMesh {
  static constexpr std::string_view kType = "quad";
  static QuadShape parse(JsonObject&, const ParseContext&) { return {}; }
};

// "box": the unit cube centred at the origin.
struct BoxShape : BuiltinMesh {
  static constexpr std::string_view kType = "box";
  static BoxShape parse(JsonObject&, const ParseContext&) { return {}; }
};

// "sphere": the unit sphere, a UV tessellation.
struct SphereShape : BuiltinMesh {
  static constexpr std::string_view kType = "sphere";
  int segments = 64;  // "segments", 3..4096: around the axis
  int rings = 32;     // "rings", 2..4096: from pole to pole

  static SphereShape parse(JsonObject& o, const ParseContext& context);
};

// "disk": the unit disk in the XZ plane, normal +Y, a triangle fan.
struct DiskShape : BuiltinMesh {
  static constexpr std::string_view kType = "disk";
  int segments = 64;  // "segments", 3..4096

  static DiskShape parse(JsonObject& o, const ParseContext& context);
};

// "subdiv-cube": a cube control mesh.
struct SubdivCube : BuiltinControlMesh {
  static constexpr std::string_view kType = "subdiv-cube";
  static SubdivCube parse(JsonObject&, const ParseContext&) { return {}; }
};

// "subdiv-sphere": a cube-sphere control mesh.
struct SubdivSphere : BuiltinControlMesh {
  static constexpr std::string_view kType = "subdiv-sphere";
  int controlResolution = 4;  // "resolution", 1..256: control faces per cube edge

  static SubdivSphere parse(JsonObject& o, const ParseContext& context);
};

// "subdiv-plane": a planar control grid.
struct SubdivPlane : BuiltinControlMesh {
  static constexpr std::string_view kType = "subdiv-plane";
  int controlResolution = 4;  // "resolution", 1..256: control faces per side

  static SubdivPlane parse(JsonObject& o, const ParseContext& context);
};

// Adding a shape source: a struct above, an alternative here, and its mesh (or control mesh)
// in scene_builder.cpp's meshOf() / controlMeshOf() (the compiler points at each).
using ShapeSource = std::variant<MeshFile, QuadShape, BoxShape, SphereShape, DiskShape, SubdivCube,
                                 SubdivSphere, SubdivPlane>;

// Built-in subdivision surfaces: subdivided whatever the JSON says.
inline bool isBuiltinSubdivision(const ShapeSource& s) {
  return std::visit(
      [](const auto& k) {
        return std::is_base_of_v<BuiltinControlMesh, std::decay_t<decltype(k)>>;
      },
      s);
}

}  // namespace tessera
