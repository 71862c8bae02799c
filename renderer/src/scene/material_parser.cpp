#include "tessera/renderer/scene/material_parser.h"

#include <algorithm>
#include <cmath>

#include "scene_texture_sets.h"
#include "tessera/core/error.h"
#include "tessera/renderer/render/layer_heights.h"

namespace tessera {

namespace {

class MaterialParser : public MaskParseContext {
 public:
  MaterialParser(const std::vector<std::string>& textures, std::string file,
                 const SceneTextureSets* sets)
      : textures_(textures), file_(std::move(file)), sets_(sets) {}

  Material parse(const std::string& name, JsonObject& o) {
    Material m;
    m.name = name;
    m.jsonPath = o.path();
    // A texture set's maps need a principled surface: the default type with one.
    const std::string type =
        o.getChoice("type", o.has("texture_set") ? "principled" : "diffuse",
                    {"diffuse", "principled", "conductor", "dielectric", "emissive", "layered"});
    m.emission = o.getVec3("emission", glm::vec3(0.0f)) * o.getFloat("emission_strength", 1.0);
    if (m.emission.x < 0 || m.emission.y < 0 || m.emission.z < 0)
      o.fail("emission", "components must be >= 0");
    if (!std::isfinite(m.emission.x + m.emission.y + m.emission.z))
      o.fail("emission_strength", "emission times emission_strength exceeds the float range");
    m.energyCompensation = o.getBool("energy_compensation", true);
    textureInputs(o, m, type == "layered");
    if (type == "emissive") {
      if (o.has("parallax")) o.fail("parallax", "an emissive material has no surface");
      m.kind = MaterialKind::Emissive;
      m.layers.emplace_back();
      m.layers[0].baseColor.value = glm::vec3(0.0f);
    } else if (type == "layered") {
      m.kind = MaterialKind::Layered;
      parseLayers(o, m);
      if (o.has("parallax") && !m.parallax.texture.present() && !m.parallax.layered)
        o.fail("parallax", "needs a \"texture\" (or a layer with its own \"parallax\")");
    } else {
      m.kind = type == "diffuse" ? MaterialKind::Diffuse : MaterialKind::Principled;
      m.layers.push_back(surface(o, type, false));
    }
    m.alpha = alpha(o, m);
    if (sets_) fillMaterialFromTextureSet(o, m, *sets_);
    if (o.has("variety")) variety(o, m);
    refuseProjections(o, m);
    o.finish();
    for (const auto& l : m.layers) noteUses(l, m);
    return m;
  }

 private:
  TextureRef textureName(JsonObject& o, const std::string& key, const std::string& name) const {
    if (std::find(textures_.begin(), textures_.end(), name) == textures_.end()) {
      std::string message = "unknown texture '" + excerptForMessage(name) + "'";
      const std::string s = closestMatch(name, textures_);
      if (!s.empty()) message += " (did you mean '" + excerptForMessage(s) + "'?)";
      o.fail(key, message);
    }
    return TextureRef{name, -1};
  }

  TextureRef texture(JsonObject& o, const std::string& key) const override {
    return textureName(o, key, o.requireString(key));
  }

  int channel(JsonObject& o, const std::string& key) const override {
    if (!o.has(key)) return 0;
    const auto& v = o.raw(key);
    if (v.is_string()) {
      const std::string c = v.get<std::string>();
      const std::string names = "rgba";
      if (c.size() == 1 && names.find(c[0]) != std::string::npos)
        return static_cast<int>(names.find(c[0]));
      o.fail(key, "expected 0..3 or one of r, g, b, a");
    }
    const int i = o.getInt(key, 0);
    if (i < 0 || i > 3) o.fail(key, "expected 0..3 or one of r, g, b, a");
    return i;
  }

  ColorInput color(JsonObject& o, const std::string& key, const glm::vec3& fallback) const {
    ColorInput c;
    c.value = fallback;
    if (!o.has(key)) return c;
    const auto& v = o.raw(key);
    if (v.is_string()) {
      c.texture = textureName(o, key, v.get<std::string>());
      c.value = glm::vec3(1.0f);
    } else if (v.is_object()) {
      JsonObject t = o.getObject(key);
      c.texture = textureName(t, "texture", t.requireString("texture"));
      parseTextureUv(t, c.texture);
      c.value = t.getVec3("scale", glm::vec3(1.0f));
      t.finish();
    } else {
      c.value = checkedVec3(v, o.childPath(key), file_);
      if (glm::any(glm::lessThan(c.value, glm::vec3(0.0f))) ||
          glm::any(glm::greaterThan(c.value, glm::vec3(1.0f)))) {
        o.fail(key, "components must be in [0, 1]");
      }
    }
    return c;
  }

  ScalarInput scalar(JsonObject& o, const std::string& key, float fallback, float lo,
                     float hi) const {
    ScalarInput s;
    s.value = fallback;
    if (!o.has(key)) return s;
    const auto& v = o.raw(key);
    if (v.is_string()) {
      s.texture = textureName(o, key, v.get<std::string>());
      s.value = 1.0f;
      return s;
    }
    if (v.is_object()) {
      JsonObject t = o.getObject(key);
      s.texture = textureName(t, "texture", t.requireString("texture"));
      parseTextureUv(t, s.texture);
      s.channel = channel(t, "channel");
      s.value = t.getFloat("scale", 1.0);
      s.invert = t.getBool("invert", false);
      t.finish();
      return s;
    }
    s.value = checkedFloat(v, o.childPath(key), file_);
    if (s.value < lo || s.value > hi)
      o.fail(key, "must be in [" + std::to_string(lo).substr(0, 4) + ", " +
                      std::to_string(hi).substr(0, 4) + "]");
    return s;
  }

  void maps(JsonObject& o, SurfaceInputs& s) const {
    if (o.has("normal_map")) {
      const auto& v = o.raw("normal_map");
      if (v.is_string()) {
        s.normalMap.texture = textureName(o, "normal_map", v.get<std::string>());
      } else {
        JsonObject n = o.getObject("normal_map");
        s.normalMap.texture = textureName(n, "texture", n.requireString("texture"));
        parseTextureUv(n, s.normalMap.texture);
        s.normalMap.directX =
            n.getChoice("convention", "opengl", {"opengl", "directx"}) == "directx";
        s.normalMap.strength = n.getFloat("strength", 1.0);
        n.finish();
      }
    }
    if (o.has("bump_map")) {
      JsonObject b = o.getObject("bump_map");
      s.bump.texture = textureName(b, "texture", b.requireString("texture"));
      parseTextureUv(b, s.bump.texture);
      s.bump.channel = channel(b, "channel");
      s.bump.strength = b.getFloat("strength", 0.01);
      b.finish();
    }
  }

  // The tinted F0, thin-walled glass and the clear coat (docs/scene-format.md).
  void dielectricExtras(JsonObject& o, SurfaceInputs& s) const {
    s.specularTint = color(o, "specular_tint", glm::vec3(1.0f));
    s.thinWalled = o.getBool("thin_walled", false);
    s.clearcoat = scalar(o, "clearcoat", 0.0f, 0.0f, 1.0f);
    s.clearcoatRoughness = scalar(o, "clearcoat_roughness", 0.0f, 0.0f, 1.0f);
  }

  SurfaceInputs surface(JsonObject& o, const std::string& type, bool layer) const {
    SurfaceInputs s;
    // Defaults: conductors a bright metal, glass untinted (base_color is its transmission tint).
    const float grey = type == "conductor" ? 0.9f : type == "dielectric" ? 1.0f : 0.8f;
    s.baseColor = color(o, "base_color", glm::vec3(grey));
    if (type == "diffuse") {
      s.specular.value = 0.0f;
      s.roughness.value = 1.0f;
      maps(o, s);
      if (sets_) fillSurfaceFromTextureSet(o, type, layer, s, *sets_);
      return s;
    }
    s.roughness = scalar(o, "roughness", type == "dielectric" ? 0.0f : 0.5f, 0.0f, 1.0f);
    s.metallic = type == "conductor" ? ScalarInput{1.0f} : scalar(o, "metallic", 0.0f, 0.0f, 1.0f);
    s.specular = scalar(o, "specular", 0.04f, 0.0f, 1.0f);
    s.transmission = type == "dielectric" ? 1.0f : o.getFloat("transmission", 0.0);
    s.ior = o.getFloat("ior", 1.5);
    if (s.transmission < 0.0f || s.transmission > 1.0f) o.fail("transmission", "must be in [0, 1]");
    if (s.ior < 1.0f || s.ior > 4.0f) o.fail("ior", "must be in [1, 4]");
    dielectricExtras(o, s);
    maps(o, s);
    if (sets_) fillSurfaceFromTextureSet(o, type, layer, s, *sets_);
    if (layer) s.mask = o.has("mask") ? parseMask(o.getObject("mask"), *this) : MaskInput{};
    return s;
  }

  // alpha_mode, alpha_cutoff and alpha; without `alpha`, a masked or blended material's alpha is
  // its (bottom layer's) base colour texture's alpha channel, as in glTF.
  AlphaInput alpha(JsonObject& o, const Material& m) const {
    AlphaInput a;
    const std::string mode = o.getChoice("alpha_mode", "opaque", {"opaque", "mask", "blend"});
    a.mode = mode == "mask"    ? AlphaMode::Mask
             : mode == "blend" ? AlphaMode::Blend
                               : AlphaMode::Opaque;
    a.cutoff = o.getFloat("alpha_cutoff", 0.5);
    if (!(a.cutoff >= 0.0f && a.cutoff <= 1.0f)) o.fail("alpha_cutoff", "must be in [0, 1]");
    a.alpha = scalar(o, "alpha", 1.0f, 0.0f, 1.0f);
    const TextureRef& base = m.layers.front().baseColor.texture;
    if (!o.has("alpha") && a.mode != AlphaMode::Opaque && base.present()) {
      a.alpha.texture = base;
      a.alpha.channel = 3;
    }
    return a;
  }

  void parseLayers(JsonObject& o, Material& m) const {
    const auto& arr = o.raw("layers");
    if (!arr.is_array() || arr.empty()) o.fail("layers", "expected an array of 1 to 5 layers");
    if (arr.size() > static_cast<std::size_t>(mat::kMaxLayers)) {
      o.fail("layers", "material '" + excerptForMessage(m.name) + "' has " +
                           std::to_string(arr.size()) + " layers; at most " +
                           std::to_string(mat::kMaxLayers) + " are supported");
    }
    for (std::size_t i = 0; i < arr.size(); ++i) {
      JsonObject layer(arr[i], o.childPath("layers") + "[" + std::to_string(i) + "]", file_);
      const std::string type = layer.getChoice(
          "type", "principled", {"principled", "conductor", "dielectric", "diffuse"});
      m.layers.push_back(surface(layer, type, true));
      if (type == "diffuse")
        m.layers.back().mask =
            layer.has("mask") ? parseMask(layer.getObject("mask"), *this) : MaskInput{};
      if (layer.has("parallax")) layerHeight(o, layer, m);
      layer.finish();
    }
    if (!m.parallax.layered) return;
    int geometric = 0;
    for (std::size_t i = 1; i < m.layers.size(); ++i)
      geometric += geometricMaskSources(m.layers[i].mask);
    if (geometric > kMaxCachedMaskSources) {
      o.fail("layers", "with per-layer parallax at most " + std::to_string(kMaxCachedMaskSources) +
                           " non-texture mask sources are supported, not " +
                           std::to_string(geometric));
    }
  }

  // A layer's own parallax height: a texture name or {"texture", "channel"}, read in the
  // material parallax's texture space (its "uv_set" and "transform"), which must be given.
  void layerHeight(JsonObject& material, JsonObject& layer, Material& m) const {
    if (!material.has("parallax"))
      layer.fail("parallax",
                 "needs the material's \"parallax\" (depth, method, steps, upsample, uv_set)");
    SurfaceInputs::ParallaxHeight& h = m.layers.back().parallaxHeight;
    if (layer.raw("parallax").is_string()) {
      h.texture = textureName(layer, "parallax", layer.requireString("parallax"));
    } else {
      JsonObject t = layer.getObject("parallax");
      h.texture = textureName(t, "texture", t.requireString("texture"));
      h.channel = channel(t, "channel");
      t.finish();
    }
    h.texture.uvSet = m.parallax.texture.uvSet;
    h.texture.transform = m.parallax.texture.transform;
    m.parallax.layered = true;
    m.usesTextures = true;
  }

  // A texture given as a name or as {"texture", "uv_set"} plus the keys `more` reads.
  template <class More>
  TextureRef textureInput(JsonObject& o, const std::string& key, More&& more) const {
    if (o.raw(key).is_string()) return textureName(o, key, o.requireString(key));
    JsonObject t = o.getObject(key);
    TextureRef r = textureName(t, "texture", t.requireString("texture"));
    parseTextureUv(t, r);
    more(t);
    t.finish();
    return r;
  }

  // The material-wide texture inputs: the emission texture and the baked occlusion map.
  void textureInputs(JsonObject& o, Material& m, bool layered) const {
    if (o.has("emission_texture"))
      m.emissionTexture = textureInput(o, "emission_texture", [](JsonObject&) {});
    if (o.has("occlusion")) {
      m.occlusion.texture = textureInput(o, "occlusion", [&](JsonObject& t) {
        m.occlusion.channel = channel(t, "channel");
        m.occlusion.strength = t.getFloat("strength", 1.0);
        if (m.occlusion.strength < 0.0f || m.occlusion.strength > 1.0f)
          t.fail("strength", "must be in [0, 1]");
      });
    }
    if (o.has("parallax")) parallax(o, m.parallax, layered);
    m.usesTextures = m.emissionTexture.present() || m.occlusion.texture.present() ||
                     m.parallax.texture.present();
  }

  // {"texture", "channel", "depth", "method", "steps", "upsample", "uv_set", "transform"}
  // (docs/scene-format.md); a layered material may leave out the texture when its layers have
  // their own heights.
  void parallax(JsonObject& o, ParallaxInput& p, bool layered) const {
    if (!o.raw("parallax").is_object())
      o.fail("parallax", "expected an object {\"texture\", \"depth\", ...}");
    JsonObject t = o.getObject("parallax");
    if (!layered || t.has("texture"))
      p.texture = textureName(t, "texture", t.requireString("texture"));
    parseTextureUv(t, p.texture);
    p.channel = channel(t, "channel");
    p.depth = t.getFloat("depth", 0.02);
    if (!(p.depth > 0.0f && std::isfinite(p.depth))) t.fail("depth", "must be > 0");
    const std::string method = t.getChoice("method", "maxmip", {"maxmip", "linear", "relief"});
    tex::heightTraceMethodFromName(method.c_str(), p.method);
    p.steps = t.getInt("steps", 32);
    if (p.steps < 1 || p.steps > 4096) t.fail("steps", "must be in [1, 4096]");
    p.upsample = t.getInt("upsample", 1);
    if (p.upsample < 1 || p.upsample > 16) t.fail("upsample", "must be in [1, 16]");
    t.finish();
  }

  // "variety" (scene/variety.h); its per-cell UV moves reach neither the parallax trace nor
  // the ray tracer's alpha test, so they are refused with either.
  static void variety(JsonObject& o, Material& m) {
    m.variety = parseVariety(o.getObject("variety"));
    if (m.variety.movesLookups() && (m.parallax.texture.present() || m.parallax.layered))
      o.fail("variety", "\"tile\" does not combine with \"parallax\"");
    if (m.variety.movesLookups() && m.alpha.alpha.texture.present())
      o.fail("variety", "\"tile\" does not combine with a textured \"alpha\"");
  }

  // Projected mappings need the hit's position and normal, which the ray tracer's coverage test,
  // the emitters' light samples and the parallax trace do not have: their textures read UVs.
  static void refuseProjections(JsonObject& o, const Material& m) {
    const auto check = [&](const TextureRef& r, const char* key) {
      if (r.mapping.projected())
        o.fail(key, "a projected \"mapping\" is not supported here (only UVs)");
    };
    check(m.alpha.alpha.texture, o.has("alpha") ? "alpha" : "alpha_mode");
    check(m.emissionTexture, "emission_texture");
    check(m.occlusion.texture, "occlusion");
    if (!o.has("parallax")) return;
    forEachTexture(m, [&](const TextureRef& r) { check(r, "parallax"); });
  }

  static void noteUses(const SurfaceInputs& s, Material& m) {
    m.transmissive = m.transmissive || s.transmission > 0.0f;
    forEachTexture(s, [&](const TextureRef& r) { m.usesTextures = m.usesTextures || r.present(); });
    m.usesCurvature = m.usesCurvature || readsCurvature(s.mask);
    m.usesFileOcclusion = m.usesFileOcclusion || readsFileOcclusion(s.mask);
    m.usesTextures = m.usesTextures || m.usesFileOcclusion;  // the file's maps need footprints
  }

  const std::vector<std::string>& textures_;
  std::string file_;
  const SceneTextureSets* sets_;  // null: no "texture_set" keys allowed
};

}  // namespace

Material parseMaterial(const std::string& name, JsonObject object,
                       const std::vector<std::string>& textureNames, const std::string& fileName,
                       const SceneTextureSets* textureSets) {
  return MaterialParser(textureNames, fileName, textureSets).parse(name, object);
}

}  // namespace tessera
