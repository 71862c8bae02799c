// glTF 2.0 (.gltf with external or embedded buffers, and binary .glb) loading.
#pragma once

#include "tessera/geometry/mesh.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace tessera {

// Loads the default scene (else scene 0, else every root node) of a glTF file into one mesh in
// scene space: every primitive of mode TRIANGLES (also strips and fans) reachable through the
// node hierarchy, with node transforms (matrix or TRS) accumulated; a mesh used by several
// nodes is copied once per node (loadGltfInstanced keeps it once). Reads POSITION, NORMAL (by the
// inverse transpose), TEXCOORD_0 (already top-left, unchanged), COLOR_0 (vec3/vec4, float or
// normalised u8/u16; alpha dropped) and u8/u16/u32 indices or non-indexed vertices. Materials
// become importedMaterials in file order (docs/gltf.md): baseColorFactor (RGB) -> diffuse,
// baseColorTexture -> baseColorMap, metallicFactor / roughnessFactor -> metallic / roughness,
// metallicRoughnessTexture -> metallicRoughnessMap, normalTexture (+ scale) -> normalMap
// (normalScale), emissiveFactor (x KHR_materials_emissive_strength) -> emission; textures carry
// their sampler's wrap modes. Images may be external files (resolved relative to the file) or
// embedded (buffer view, data URI): those keep their encoded bytes, shared by every material
// using them. Pixels are never decoded here; the texturing library decodes them. Only
// TEXCOORD_0 is read (a texture naming another set warns); emissive textures are ignored with a
// warning.
//
// Format is detected from the content ("glTF" magic = binary). Throws InputError for missing
// files, parse errors, invalid references or data, Draco/meshopt-compressed files, or a scene
// without any usable triangle primitive. Skipped primitives (points, lines) and other non-fatal
// problems go to `warnings` (stderr when null). Degenerate triangles are removed.
TriangleMesh loadGltf(const std::string& path, std::vector<std::string>* warnings = nullptr);

// One placement of a prototype: its index in InstancedGltf::prototypes and the node's
// accumulated object-to-scene transform (usable: finite and invertible).
struct GltfInstance {
  std::size_t prototype = 0;
  glm::mat4 objectToWorld{1.0f};
};

// A glTF scene with every mesh that two or more nodes place stored once:
//   flat        the meshes placed once, in scene space, exactly as loadGltf gives them (it is
//               loadGltf's mesh when no mesh is shared); may have no triangles
//   prototypes  the shared meshes (glTF mesh order), each in its own space, its primitives
//               merged; triangleMaterial indexes `materials`
//   instances   every placement of a prototype, in node order
//   materials   the file's materials (the meshes' importedMaterials stay empty)
struct InstancedGltf {
  TriangleMesh flat;
  std::vector<TriangleMesh> prototypes;
  std::vector<GltfInstance> instances;
  std::vector<ImportedMaterial> materials;
};

// Loads like loadGltf, with the same checks and errors, but keeps shared meshes once. A
// prototype whose triangles all have zero area is dropped with its instances.
InstancedGltf loadGltfInstanced(const std::string& path,
                                std::vector<std::string>* warnings = nullptr);

}  // namespace tessera
