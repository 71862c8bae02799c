// Materials as the renderer evaluates them (docs/scene-format.md, "materials"). Plain data:
// the parser fills texture *names*, the scene builder resolves them to indices into
// Scene::textures. Evaluation at a hit is in render/shading.
#pragma once

#include <glm/glm.hpp>

#include <concepts>
#include <string>
#include <type_traits>
#include <vector>

#include "tessera/renderer/scene/layer_mask.h"
#include "tessera/renderer/scene/texture_ref.h"

namespace tessera {

// A colour: value x texture (RGB) when a texture is given.
struct ColorInput {
  glm::vec3 value{0.8f};
  TextureRef texture;
};

// A scalar: value, or value x one channel of a texture (optionally inverted first: 1 - t,
// e.g. a gloss map used as roughness).
struct ScalarInput {
  float value = 0.0f;
  TextureRef texture;
  int channel = 0;
  bool invert = false;
};

struct NormalMapInput {
  TextureRef texture;
  bool directX = false;  // green channel convention
  float strength = 1.0f;
};

// A baked ambient-occlusion map (glTF occlusionTexture): occlusion = 1 + strength (t - 1) with t
// the texture's `channel` (R). Not applied to the beauty — a path tracer computes its own
// occlusion; the `occlusion` AOV and `ao` masks with "source": "mesh" read it.
struct OcclusionInput {
  TextureRef texture;
  float strength = 1.0f;  // 0..1
  int channel = 0;
};

struct BumpInput {
  TextureRef texture;
  int channel = 0;
  float strength = 1.0f;  // height in scene units per unit of texture value
};

// One full set of surface parameters (a principled surface, or one layer of a layered one).
struct SurfaceInputs {
  ColorInput baseColor;
  ScalarInput roughness{0.5f};
  ScalarInput metallic{0.0f};
  ScalarInput specular{0.04f};  // dielectric F0
  float transmission = 0.0f;
  float ior = 1.5f;
  NormalMapInput normalMap;
  BumpInput bump;
  MaskInput mask;  // layers only
};

enum class MaterialKind { Diffuse, Principled, Emissive, Layered };

struct Material {
  std::string name;
  std::string jsonPath;
  MaterialKind kind = MaterialKind::Diffuse;
  std::vector<SurfaceInputs> layers;  // bottom to top; one entry unless Layered
  glm::vec3 emission{0.0f};
  TextureRef emissionTexture;  // sRGB, multiplies `emission` (the radiance is emission x texel)
  OcclusionInput occlusion;    // baked occlusion (AOV and masks only)
  bool energyCompensation = true;
  bool usesTextures = false;       // any texture input (needs footprints)
  bool usesCurvature = false;      // needs per-vertex curvature on its meshes
  bool usesFileOcclusion = false;  // a mask reads the mesh file's occlusion maps
  bool transmissive = false;       // some layer transmits (its shading frame is not flipped)
  bool isEmissive() const { return emission.x > 0.0f || emission.y > 0.0f || emission.z > 0.0f; }
};

// The texture slots of a surface, in this order: base colour, roughness, metallic, specular,
// normal map, bump map, then the layer mask's texture and those down its `multiply` chain
// (scene/layer_mask.h). fn(TextureRef&) — const for a const surface — is called for every
// slot, texture present or not. The one list of them: the scene builder resolves them, the
// parser notes textured materials, constantBsdf refuses any, and the level-of-detail AOVs
// report the first one present.
template <class Surface, class Fn>
requires std::same_as<std::remove_const_t<Surface>, SurfaceInputs>
void forEachTexture(Surface& s, Fn&& fn) {
  fn(s.baseColor.texture);
  fn(s.roughness.texture);
  fn(s.metallic.texture);
  fn(s.specular.texture);
  fn(s.normalMap.texture);
  fn(s.bump.texture);
  forEachTexture(s.mask, fn);
}

// Every texture slot of every layer, bottom layer first, then the material's emission and
// occlusion textures.
template <class M, class Fn>
requires std::same_as<std::remove_const_t<M>, Material>
void forEachTexture(M& material, Fn&& fn) {
  for (auto& layer : material.layers) forEachTexture(layer, fn);
  fn(material.emissionTexture);
  fn(material.occlusion.texture);
}

}  // namespace tessera
