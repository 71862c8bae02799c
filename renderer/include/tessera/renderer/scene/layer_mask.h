// Layer masks (docs/scene-format.md, "layered"): where a layer of a layered material covers
// the ones below. A mask is a source — one of the alternatives of MaskSource, each defined
// here with its JSON `type`, its parameters, its parsing and validation (layer_mask.cpp) and its
// value at a hit — followed by the operators of mat::MaskOps (invert, bias, contrast,
// threshold) and optionally multiplied by a second mask.
//
// Adding a mask source: a struct below (kType, parameters, parse, evaluate; kReadsCurvature if
// it reads the mesh curvature; a `texture` member is a texture slot for forEachTexture), its
// name in the MaskSource variant, and its parse/evaluate bodies in layer_mask.cpp.
#pragma once

#include <glm/glm.hpp>

#include <concepts>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "tessera/materials/ambient_occlusion.h"
#include "tessera/materials/layering.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/texture_ref.h"
#include "tessera/texturing/texture.h"

namespace tessera {

struct Scene;
struct OcclusionInput;
struct MappingHit;
class PathSampler;

// What a mask may read at a surface hit.
struct MaskHit {
  const Scene& scene;
  tex::Footprint footprint;   // texture lookups in UV set 0 ...
  tex::Footprint footprint1;  // ... and in UV set 1
  glm::vec3 vertexColor;
  glm::vec3 position;
  glm::vec3 geometricNormal;            // flipped to the viewer's side
  glm::vec3 normal;                     // shading normal, flipped to the viewer's side
  const std::vector<float>* curvature;  // per vertex of the hit mesh (empty: none)
  glm::uvec3 triangle;                  // the hit triangle's vertices
  glm::vec2 barycentrics;               // of vertices 1 and 2
  const mat::SceneQuery* query;         // ambient-occlusion rays (null: AO = 1)
  PathSampler* sampler;                 // ... and their random numbers (null: AO = 1)
  const OcclusionInput* fileOcclusion;  // the mesh file's occlusion map here (null: none)
  const MappingHit* mapping;            // for projected mappings (null: they read the UVs)

  // Filtered value at r's (UV set's) footprint, or of r's projected mapping.
  glm::vec4 texture(const TextureRef& r) const;
  float interpolatedCurvature() const;  // mean curvature at the hit (0 without curvature)
};

// Values some sources leave for the AOVs: the last ambient-occlusion and cavity/curvature
// values evaluated.
struct MaskReadings {
  float ambientOcclusion = 1.0f;
  float cavity = 0.0f;
};

// What parsing a mask source needs from the material parser.
class MaskParseContext {
 public:
  // The texture named by the required string `key`, checked against the declared textures.
  virtual TextureRef texture(JsonObject& o, const std::string& key) const = 0;
  // A channel: 0..3 or one of "r", "g", "b", "a" (0 when absent).
  virtual int channel(JsonObject& o, const std::string& key) const = 0;

 protected:
  ~MaskParseContext() = default;
};

// "constant": {"value": v} (default 1).
struct ConstantMask {
  static constexpr std::string_view kType = "constant";
  static constexpr bool kReadsCurvature = false;
  float value = 1.0f;
  static ConstantMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// "texture": {"texture": name, "channel": c} — one channel of a texture (default r).
struct TextureMask {
  static constexpr std::string_view kType = "texture";
  static constexpr bool kReadsCurvature = false;
  TextureRef texture;
  int channel = 0;
  static TextureMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// "vertex_color": {"channel": c} — one channel of the vertex colour (alpha, c = 3: 1).
struct VertexColorMask {
  static constexpr std::string_view kType = "vertex_color";
  static constexpr bool kReadsCurvature = false;
  int channel = 0;
  static VertexColorMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// "ao": ambient occlusion at the hit, from one of three sources ("source"):
//  - "rays" (default without "texture"): {"radius": r > 0 (default 1), "rays": 1..256
//    (default 8)} — traced at shading time (mat::ambientOcclusion); draws `rays` uniform2
//    numbers from the path's sampler;
//  - "texture" (default with "texture"): {"texture": name, "channel": c (default r),
//    "uv_set": 0|1, "strength": 0..1 (default 1)} — a baked map: 1 + strength (t - 1);
//  - "mesh": the baked occlusion map of the mesh file's own material at the hit (glTF
//    occlusionTexture with its strength, texCoord and KHR_texture_transform), for a scene
//    material that overrides the file's materials; 1 where that material has none.
struct AmbientOcclusionMask {
  static constexpr std::string_view kType = "ao";
  static constexpr bool kReadsCurvature = false;
  enum class Source { Rays, Texture, Mesh };
  Source source = Source::Rays;
  float radius = 1.0f;
  int rays = 8;
  TextureRef texture;  // Source::Texture
  int channel = 0;
  float strength = 1.0f;
  static AmbientOcclusionMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// "cavity": {"scale": s} — concave parts: clamp(-H x s, 0, 1) with H the mean curvature.
struct CavityMask {
  static constexpr std::string_view kType = "cavity";
  static constexpr bool kReadsCurvature = true;
  float scale = 1.0f;  // curvature (1/length) -> mask units
  static CavityMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// "curvature": {"scale": s} — convex parts: clamp(H x s, 0, 1).
struct CurvatureMask {
  static constexpr std::string_view kType = "curvature";
  static constexpr bool kReadsCurvature = true;
  float scale = 1.0f;
  static CurvatureMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// "normal": {"direction": d} (non-zero, default up) — max(0, n . d/|d|), n the shading normal.
struct NormalDirectionMask {
  static constexpr std::string_view kType = "normal";
  static constexpr bool kReadsCurvature = false;
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // unit
  static NormalDirectionMask parse(JsonObject& o, const MaskParseContext& ctx);
  float evaluate(const MaskHit& hit, MaskReadings& readings) const;
};

// A mask without "type" is a constant one.
using MaskSource = std::variant<ConstantMask, TextureMask, VertexColorMask, AmbientOcclusionMask,
                                CavityMask, CurvatureMask, NormalDirectionMask>;

// An owned optional value that copies with its owner (a copied material gets its own mask
// chain, whose texture indices the scene builder then resolves).
template <class T>
class DeepCopied {
 public:
  DeepCopied() = default;
  explicit DeepCopied(T value) : p_(std::make_unique<T>(std::move(value))) {}
  DeepCopied(const DeepCopied& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
  DeepCopied(DeepCopied&&) noexcept = default;
  DeepCopied& operator=(const DeepCopied& o) {
    if (this != &o) p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
    return *this;
  }
  DeepCopied& operator=(DeepCopied&&) noexcept = default;
  explicit operator bool() const { return p_ != nullptr; }
  T& operator*() const { return *p_; }
  T* get() const { return p_.get(); }

 private:
  std::unique_ptr<T> p_;
};

struct MaskInput {
  MaskSource source;
  mat::MaskOps ops;
  DeepCopied<MaskInput> multiply;  // optional second mask
};

// Parses a mask object: "type" (one of the sources' kType), the source's parameters, the
// operators (invert, bias, contrast, threshold, softness) and an optional "multiply" mask.
MaskInput parseMask(JsonObject o, const MaskParseContext& ctx);

// Whether any mask down the chain reads the mesh curvature.
bool readsCurvature(const MaskInput& mask);
// Whether any mask down the chain reads the mesh file's occlusion maps ("ao", "source": "mesh").
bool readsFileOcclusion(const MaskInput& mask);

// The optional "uv_set" key of a texture input: 0 (default) or 1.
int parseUvSet(JsonObject& o);
// A texture input's UV keys into r: "uv_set", the optional "mapping" (scene/texture_mapping.h)
// and the optional "transform" {"offset": [u, v], "rotation": radians, "scale": [su, sv]}
// (KHR_texture_transform's T · R · S, UvTransform); each value within ±kMaxUvTransformValue.
inline constexpr double kMaxUvTransformValue = 1e6;
void parseTextureUv(JsonObject& o, TextureRef& r);

// fn(TextureRef&) for the texture of every source down the chain that has one, outer first.
template <class Mask, class Fn>
requires std::same_as<std::remove_const_t<Mask>, MaskInput>
void forEachTexture(Mask& mask, Fn&& fn) {
  for (Mask* k = &mask; k; k = k->multiply.get()) {
    std::visit(
        [&](auto& source) {
          if constexpr (requires { source.texture; }) fn(source.texture);
        },
        k->source);
  }
}

}  // namespace tessera
