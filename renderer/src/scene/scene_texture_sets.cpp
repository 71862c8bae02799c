// Texture sets in a scene (scene_texture_sets.h): the pre-pass that scans and declares them, and
// the filling of material inputs the material leaves unset.
#include "scene_texture_sets.h"

#include <cstdio>
#include <filesystem>

#include "tessera/core/error.h"
#include "tessera/renderer/scene/scene_limits.h"

namespace tessera {

namespace {

constexpr const char* kKey = "texture_set";

// The options of a "texture_set" value: a path, or {"path", "normal_convention", "height",
// "bump_strength", "parallax_depth", "uv_set", "transform"}.
struct SetOptions {
  std::string path;
  NormalConvention convention = NormalConvention::OpenGl;
  bool conventionGiven = false;
  std::string height = "auto";  // auto | bump | parallax | none
  float bumpStrength = 0.01f;
  float parallaxDepth = 0.02f;
  TextureRef uv;  // the UV set and transform of every map
  std::string key() const { return path + "\n" + normalConventionName(convention); }
};

SetOptions readOptions(JsonObject& o) {
  SetOptions s;
  if (o.raw(kKey).is_string()) {
    s.path = requireFileName(o, kKey);
  } else {
    if (!o.raw(kKey).is_object())
      o.fail(kKey,
             "expected a folder (or folder/prefix) or {\"path\", \"normal_convention\", ...}");
    JsonObject t = o.getObject(kKey);
    s.path = requireFileName(t, "path");
    s.conventionGiven = t.has("normal_convention");
    s.convention = t.getChoice("normal_convention", "opengl", {"opengl", "directx"}) == "directx"
                       ? NormalConvention::DirectX
                       : NormalConvention::OpenGl;
    s.height = t.getChoice("height", "auto", {"auto", "bump", "parallax", "none"});
    s.bumpStrength = t.getFloat("bump_strength", s.bumpStrength);
    s.parallaxDepth = t.getFloat("parallax_depth", s.parallaxDepth);
    if (!(s.parallaxDepth > 0.0f)) t.fail("parallax_depth", "must be > 0");
    parseTextureUv(t, s.uv);
    t.finish();
  }
  if (s.path.empty()) o.fail(kKey, "the path is empty");
  return s;
}

// Pre-pass reading: a JsonObject over a copy is not needed; unknown keys are left to the parser.
void declareOne(JsonObject& owner, const ParseContext& context, SceneTextureSets& sets,
                std::vector<TextureDecl>& textures) {
  if (!owner.has(kKey)) return;
  const SetOptions options = readOptions(owner);
  if (sets.sets.count(options.key())) return;
  SceneTextureSet entry;
  try {
    entry.set = scanTextureSet(context.resolve(options.path), options.convention);
  } catch (const InputError& e) {
    owner.fail(kKey, e.what());
  }
  entry.set.path = options.path;
  for (const std::string& w : entry.set.warnings)
    std::fprintf(stderr, "warning: %s: %s\n", context.file.c_str(), w.c_str());
  for (int k = 0; k < kTextureMapKindCount; ++k) {
    if (entry.set.chosen[k] < 0) continue;
    const TextureSetFile& f = entry.set.files[entry.set.chosen[k]];
    std::filesystem::path relative = f.path;
    if (!context.baseDir.empty())
      relative = std::filesystem::path(f.path).lexically_relative(context.baseDir);
    const std::string name = "texture_set:" + relative.generic_string();
    entry.textures[k] = name;
    bool declared = false;
    for (const TextureDecl& t : textures) declared = declared || t.name == name;
    if (declared) continue;
    TextureDecl t;
    t.name = name;
    t.jsonPath = owner.childPath(kKey);
    ImageTexture image;
    image.file = f.path;
    image.colorSpace =
        entry.set.colorSpace(f) == "srgb" ? tex::ColorSpace::Srgb : tex::ColorSpace::Linear;
    t.source = image;
    textures.push_back(std::move(t));
  }
  sets.sets.emplace(options.key(), std::move(entry));
}

const SceneTextureSet* lookUp(JsonObject& o, const SceneTextureSets& sets, SetOptions& options) {
  if (!o.has(kKey)) return nullptr;
  options = readOptions(o);
  const auto it = sets.sets.find(options.key());
  if (it == sets.sets.end()) o.fail(kKey, "internal: the texture set was not scanned");
  return &it->second;
}

// A reference to a set's texture, in the set's UV set and transform.
TextureRef ref(const SetOptions& options, const std::string& name) {
  TextureRef r = options.uv;
  r.name = name;
  return r;
}

}  // namespace

SceneTextureSets declareTextureSets(const nlohmann::json& materials, const ParseContext& context,
                                    std::vector<TextureDecl>& textures) {
  SceneTextureSets sets;
  if (!materials.is_object()) return sets;  // the parser reports it
  for (auto it = materials.begin(); it != materials.end(); ++it) {
    if (!it.value().is_object()) continue;
    JsonObject m(it.value(), "materials." + it.key(), context.file);
    declareOne(m, context, sets, textures);
    const auto layers = it.value().find("layers");
    if (layers == it.value().end() || !layers->is_array()) continue;
    for (std::size_t i = 0; i < layers->size(); ++i) {
      if (!(*layers)[i].is_object()) continue;
      JsonObject l((*layers)[i], m.childPath("layers") + "[" + std::to_string(i) + "]",
                   context.file);
      declareOne(l, context, sets, textures);
    }
  }
  return sets;
}

void fillSurfaceFromTextureSet(JsonObject& o, const std::string& type, bool layer, SurfaceInputs& s,
                               const SceneTextureSets& sets) {
  SetOptions options;
  const SceneTextureSet* set = lookUp(o, sets, options);
  if (!set) return;
  if (layer && options.height == "parallax")
    o.fail(kKey, "\"height\": \"parallax\" belongs on the material's texture_set, not a layer's");
  const auto has = [&](TextureMapKind k) { return !set->texture(k).empty(); };
  if (!o.has("base_color") && has(TextureMapKind::BaseColor))
    s.baseColor =
        ColorInput{glm::vec3(1.0f), ref(options, set->texture(TextureMapKind::BaseColor))};
  if (type != "diffuse" && !o.has("roughness")) {
    if (has(TextureMapKind::Roughness))
      s.roughness =
          ScalarInput{1.0f, ref(options, set->texture(TextureMapKind::Roughness)), 0, false};
    else if (has(TextureMapKind::Gloss))
      s.roughness = ScalarInput{1.0f, ref(options, set->texture(TextureMapKind::Gloss)), 0, true};
    else if (has(TextureMapKind::Orm))
      s.roughness = ScalarInput{1.0f, ref(options, set->texture(TextureMapKind::Orm)), 1, false};
  }
  if (type != "diffuse" && type != "conductor" && !o.has("metallic")) {
    if (has(TextureMapKind::Metallic))
      s.metallic =
          ScalarInput{1.0f, ref(options, set->texture(TextureMapKind::Metallic)), 0, false};
    else if (has(TextureMapKind::Orm))
      s.metallic = ScalarInput{1.0f, ref(options, set->texture(TextureMapKind::Orm)), 2, false};
  }
  if (!o.has("normal_map") && has(TextureMapKind::Normal)) {
    s.normalMap.texture = ref(options, set->texture(TextureMapKind::Normal));
    const NormalConvention named = set->set.map(TextureMapKind::Normal)->id.convention;
    s.normalMap.directX = options.conventionGiven ? options.convention == NormalConvention::DirectX
                                                  : named == NormalConvention::DirectX;
  }
  const bool bump =
      options.height == "bump" || (options.height == "auto" && !has(TextureMapKind::Normal));
  if (bump && !o.has("bump_map") && has(TextureMapKind::Height)) {
    s.bump.texture = ref(options, set->texture(TextureMapKind::Height));
    s.bump.strength = options.bumpStrength;
  }
}

void fillMaterialFromTextureSet(JsonObject& o, Material& m, const SceneTextureSets& sets) {
  SetOptions options;
  const SceneTextureSet* set = lookUp(o, sets, options);
  if (!set) return;
  const auto has = [&](TextureMapKind k) { return !set->texture(k).empty(); };
  if (!o.has("occlusion")) {
    if (has(TextureMapKind::Occlusion))
      m.occlusion = OcclusionInput{ref(options, set->texture(TextureMapKind::Occlusion)), 1.0f, 0};
    else if (has(TextureMapKind::Orm))
      m.occlusion = OcclusionInput{ref(options, set->texture(TextureMapKind::Orm)), 1.0f, 0};
  }
  if (!o.has("alpha") && has(TextureMapKind::Opacity)) {
    m.alpha.alpha =
        ScalarInput{1.0f, ref(options, set->texture(TextureMapKind::Opacity)), 0, false};
    if (!o.has("alpha_mode")) m.alpha.mode = AlphaMode::Mask;
  }
  if (!o.has("emission_texture") && has(TextureMapKind::Emission)) {
    m.emissionTexture = ref(options, set->texture(TextureMapKind::Emission));
    if (!o.has("emission")) m.emission = glm::vec3(1.0f);
  }
  if (options.height == "parallax" && !o.has("parallax") && has(TextureMapKind::Height)) {
    if (m.kind == MaterialKind::Emissive) o.fail(kKey, "an emissive material has no parallax");
    m.parallax.texture = ref(options, set->texture(TextureMapKind::Height));
    m.parallax.depth = options.parallaxDepth;
  }
  m.usesTextures = m.usesTextures || m.occlusion.texture.present() ||
                   m.alpha.alpha.texture.present() || m.emissionTexture.present() ||
                   m.parallax.texture.present();
}

}  // namespace tessera
