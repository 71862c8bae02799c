// Materials as the renderer evaluates them (docs/scene-format.md, "materials"). Plain data:
// the parser fills texture *names*, the scene builder resolves them to indices into
// Scene::textures. Evaluation at a hit is in render/shading.
#pragma once

#include <glm/glm.hpp>

#include <concepts>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "tessera/renderer/scene/layer_mask.h"
#include "tessera/renderer/scene/texture_ref.h"
#include "tessera/renderer/scene/variety.h"
#include "tessera/texturing/height_field.h"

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
  // Dielectric and clear-coat extras (mat::Bsdf documents their meaning).
  ColorInput specularTint{glm::vec3(1.0f), {}};  // per-channel factor of the F0 (x texture RGB)
  TextureRef transmissionTexture;                // its R channel multiplies transmission
  glm::vec3 transmissionTint{1.0f};              // extra tint of the transmitted light
  bool thinWalled = false;                       // glass is a thin sheet, not a solid
  ScalarInput clearcoat{0.0f};                   // clear coat weight (0 = none)
  ScalarInput clearcoatRoughness{0.0f};
  MaskInput mask;  // layers only
  // Layers only: this layer's own parallax height (the layer's "parallax": {"texture",
  // "channel"}), read in the material parallax's texture space (its UV set and transform).
  // Without a texture: the material's parallax texture, or none (height 1: at the surface).
  struct ParallaxHeight {
    TextureRef texture;
    int channel = 0;
    std::shared_ptr<const tex::HeightField> field;  // built by the scene builder (null: 1)
  } parallaxHeight;
};

// Parallax occlusion mapping (docs/texturing.md, "Parallax"): the surface is the top of a height
// field `depth` scene units deep (texture value 1 at the surface, 0 at the bottom), traced in
// texture space at every hit; every texture lookup of the material reads the offset point, the
// shading normal is the height field's, and next-event shadow rays test its self-shadowing.
// Silhouettes are not changed (the mesh's outline stays).
struct ParallaxInput {
  TextureRef texture;  // empty: no parallax
  int channel = 0;
  float depth = 0.02f;  // scene units
  tex::HeightTraceMethod method = tex::HeightTraceMethod::MaxMip;
  int steps = 32;    // linear and relief: samples over the depth range
  int upsample = 1;  // the height field this many times finer than the texture (bilinear)
  // Built by the scene builder from the resolved texture.
  std::shared_ptr<const tex::HeightField> field;
  // A layered material with a parallax height on some layer: the blend of the layers' heights
  // by their over weights is traced (render/layer_heights.h); `texture` may then be empty.
  bool layered = false;
  bool active() const { return field != nullptr || layered; }
};

enum class MaterialKind { Diffuse, Principled, Emissive, Layered };

// How a surface's coverage (alpha) decides whether a ray hits it (glTF alphaMode):
//   Opaque  alpha is ignored: every hit exists;
//   Mask    a cut-out: hits where alpha < cutoff do not exist, for every ray (camera, indirect,
//           shadow and ambient-occlusion rays alike);
//   Blend   stochastic transparency: a hit is ignored with probability 1 - alpha, decided
//           by a hash of the ray and the primitive (render/alpha.h), so the image converges to
//           the alpha mix of the surface and what lies behind it.
enum class AlphaMode { Opaque, Mask, Blend };

// A material's coverage. `alpha` is value x one texture channel, like any scalar input (glTF:
// baseColorFactor[3] x the base colour texture's alpha channel).
struct AlphaInput {
  AlphaMode mode = AlphaMode::Opaque;
  float cutoff = 0.5f;  // Mask only
  ScalarInput alpha{1.0f};
};

struct Material {
  std::string name;
  std::string jsonPath;
  MaterialKind kind = MaterialKind::Diffuse;
  std::vector<SurfaceInputs> layers;  // bottom to top; one entry unless Layered
  glm::vec3 emission{0.0f};
  TextureRef emissionTexture;  // sRGB, multiplies `emission` (the radiance is emission x texel)
  OcclusionInput occlusion;    // baked occlusion (AOV and masks only)
  bool energyCompensation = true;
  // The height field every layer's lookups are offset by.
  ParallaxInput parallax;
  AlphaInput alpha;      // coverage; applied by the ray tracer's hit filter (render/alpha.h)
  VarietyInput variety;  // hue/value/roughness noise and per-cell UV moves (scene/variety.h)
  // glTF doubleSided, carried for information: both sides of every surface are rendered and
  // shaded alike, as in Blender Cycles (docs/gltf.md).
  bool doubleSided = true;
  bool usesTextures = false;       // any texture input (needs footprints)
  bool usesCurvature = false;      // needs per-vertex curvature on its meshes
  bool usesFileOcclusion = false;  // a mask reads the mesh file's occlusion maps
  bool transmissive = false;       // some layer transmits (its shading frame is not flipped)
  // Scene::decals that may cover this material's surfaces (scene/decal.h, attachDecals: a
  // copy of the material for the shapes a decal's box meets), applied over it in this order.
  std::vector<int> decals;
  bool isEmissive() const { return emission.x > 0.0f || emission.y > 0.0f || emission.z > 0.0f; }
};

// The texture slots of a surface, in this order: base colour, roughness, metallic, specular,
// normal map, bump map, specular tint, transmission, clear coat, clear-coat roughness, then
// the layer mask's texture and those down its `multiply` chain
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
  fn(s.specularTint.texture);
  fn(s.transmissionTexture);
  fn(s.clearcoat.texture);
  fn(s.clearcoatRoughness.texture);
  forEachTexture(s.mask, fn);
}

// Every texture slot of every layer, bottom layer first, then the material's alpha, emission,
// occlusion and parallax textures, then the layers' own parallax heights (bottom first).
template <class M, class Fn>
requires std::same_as<std::remove_const_t<M>, Material>
void forEachTexture(M& material, Fn&& fn) {
  for (auto& layer : material.layers) forEachTexture(layer, fn);
  fn(material.alpha.alpha.texture);
  fn(material.emissionTexture);
  fn(material.occlusion.texture);
  fn(material.parallax.texture);
  for (auto& layer : material.layers) fn(layer.parallaxHeight.texture);
}

}  // namespace tessera
