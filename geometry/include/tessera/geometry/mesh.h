// Triangle meshes as the renderer consumes them, and the loaders/builders that make them.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tessera/texturing/texture.h"

namespace tessera {

// A texture a mesh file's material refers to: its image — an external file, or the encoded
// bytes of an image embedded in the mesh file (a .glb buffer view, a data URI) — its wrap
// modes, the UV set it reads and the transform of those UVs (glTF KHR_texture_transform:
// uv' = offset + R(rotation) (scale * uv), docs/gltf.md). Exactly one of `path` and `bytes` is
// set when the texture is present.
struct ImportedTexture {
  std::string path;                                         // resolved image file path
  std::shared_ptr<const std::vector<unsigned char>> bytes;  // encoded image (PNG, JPEG, ...)
  std::string name;  // embedded image's identity and name in messages, e.g. "model.glb#image3"
  tex::WrapMode wrapU = tex::WrapMode::Repeat;
  tex::WrapMode wrapV = tex::WrapMode::Repeat;
  int uvSet = 0;  // 0: TriangleMesh::uvs (TEXCOORD_0), 1: TriangleMesh::uvs1 (TEXCOORD_1)
  glm::vec2 uvOffset{0.0f};
  float uvRotation = 0.0f;  // radians, counter-clockwise in UV space (v down)
  glm::vec2 uvScale{1.0f};
  bool present() const { return !path.empty() || bytes != nullptr; }
};

// glTF alphaMode: how the base colour's alpha covers the surface (opaque: ignored; mask: cut
// out where alpha < alphaCutoff; blend: seen with probability alpha).
enum class ImportedAlphaMode { Opaque, Mask, Blend };
// The glTF material extensions that map onto Tessera's dielectric and clear coat
// (docs/gltf.md): KHR_materials_transmission, _ior, _volume, _specular and _clearcoat. The
// defaults are a material without them (then the dielectric F0 stays the scene default).
struct ImportedDielectric {
  float transmission = 0.0f;
  ImportedTexture transmissionMap;  // linear: R x transmission
  float ior = 1.5f;
  // KHR_materials_ior or KHR_materials_specular present: the dielectric F0 is
  // min(F0(ior) specularColor, 1) specularFactor, F0(ior) = ((ior - 1) / (ior + 1))^2.
  bool specifiesF0 = false;
  float specularFactor = 1.0f;
  ImportedTexture specularMap;  // linear: A x specularFactor
  glm::vec3 specularColor{1.0f};
  ImportedTexture specularColorMap;  // sRGB: RGB x specularColor
  bool thinWalled = true;            // no KHR_materials_volume, or thicknessFactor 0
  glm::vec3 transmissionTint{1.0f};  // volume attenuation, applied per surface crossing
  float clearcoat = 0.0f;
  ImportedTexture clearcoatMap;  // linear: R x clearcoat
  float clearcoatRoughness = 0.0f;
  ImportedTexture clearcoatRoughnessMap;  // linear: G x clearcoatRoughness
};

// A material found inside a mesh file (OBJ .mtl or glTF), used when the scene names none.
// `principled` materials (every glTF material: metallic-roughness) use every field; the others
// (OBJ) are diffuse: diffuse x diffuseMap, plus emission.
struct ImportedMaterial {
  std::string name;
  glm::vec3 diffuse{0.8f};   // base colour (linear RGB)
  std::string diffuseMap;    // OBJ map_Kd: absolute or scene-relative-resolved path; empty = none
  glm::vec3 emission{0.0f};  // linear RGB radiance
  bool principled = false;
  ImportedTexture baseColorMap;  // sRGB, multiplies `diffuse`
  float metallic = 0.0f;
  float roughness = 1.0f;
  ImportedTexture metallicRoughnessMap;  // linear: G x roughness, B x metallic
  ImportedTexture normalMap;             // linear, tangent space, +Y up (OpenGL)
  float normalScale = 1.0f;              // normal map strength
  ImportedAlphaMode alphaMode = ImportedAlphaMode::Opaque;
  float alphaCutoff = 0.5f;  // mask only
  float alpha = 1.0f;        // baseColorFactor[3]; x the base colour texture's alpha channel
  bool doubleSided = false;  // glTF doubleSided (both sides are rendered either way)
  ImportedDielectric dielectric;         // glTF material extensions (transmission, clear coat...)
  ImportedTexture occlusionMap;          // linear, R = ambient occlusion (baked)
  float occlusionStrength = 1.0f;        // occlusion = 1 + strength (R - 1)
  ImportedTexture emissionMap;           // sRGB, multiplies `emission`
};

// Indexed triangles. Optional attributes are either empty or have one entry per position.
// UVs follow the texturing convention: v = 0 is the first (top) row of the image.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec2> uvs1;  // a second UV set (glTF TEXCOORD_1), same convention
  std::vector<glm::vec3> colors;
  // glTF TANGENT: xyz the unit tangent (direction of increasing u), w = +-1 the bitangent sign,
  // B = w cross(N, T) pointing to image up (decreasing v), N the vertex normal. A vertex with
  // w = 0 has none (merged meshes pad with it); normal mapping then derives the tangent from
  // the triangle's UVs.
  std::vector<glm::vec4> tangents;
  std::vector<glm::uvec3> triangles;
  std::vector<int32_t> triangleMaterial;  // per triangle: index into importedMaterials or -1
  std::vector<ImportedMaterial> importedMaterials;
};

}  // namespace tessera
