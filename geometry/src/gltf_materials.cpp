// glTF materials: the metallic-roughness model, its textures (images from files, data URIs and
// buffer views; sampler wrap modes) and the material extensions Tessera maps, to ImportedMaterial.
#include "gltf_materials.h"

#include "tessera/core/error.h"
#include "tessera/geometry/load_util.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

namespace tessera::geometry_detail {
namespace {

// The wrap mode of a glTF sampler's wrapS / wrapT value (repeat when unknown).
tex::WrapMode wrapMode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return tex::WrapMode::Clamp;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return tex::WrapMode::Mirror;
    default:
      return tex::WrapMode::Repeat;
  }
}

// Converts a file's textures, sharing each embedded image's bytes between the materials that
// use it.
class TextureConverter {
 public:
  TextureConverter(const tinygltf::Model& model, const std::string& path,
                   std::vector<std::string>* warnings)
      : model_(model), path_(path), warnings_(warnings), embedded_(model.images.size()) {}

  // The texture a textureInfo (TextureInfo, NormalTextureInfo, OcclusionTextureInfo) gives
  // material slot `slot`: its image, sampler, UV set and KHR_texture_transform; absent (with a
  // warning when unusable).
  template <class Info>
  ImportedTexture convert(const Info& info, const char* slot, const std::string& context) {
    ImportedTexture out = convert(info.index, slot, context);
    if (!out.present()) return out;
    int texCoord = info.texCoord;
    const auto ext = info.extensions.find("KHR_texture_transform");
    if (ext != info.extensions.end()) {
      readTextureTransform(ext->second, context + ": " + slot + " texture KHR_texture_transform",
                           out, texCoord);
    }
    out.uvSet = texCoord == 1 ? 1 : 0;
    if (texCoord != 0 && texCoord != 1 && !warnedTexCoord_) {
      warnedTexCoord_ = true;  // once per file
      reportWarnings(context,
                     std::string(slot) + " texture uses TEXCOORD_" + std::to_string(texCoord) +
                         "; only TEXCOORD_0 and TEXCOORD_1 are read, so TEXCOORD_0 is used "
                         "instead (warned once per file)",
                     warnings_);
    }
    return out;
  }

 private:
  // Texture `index` as material slot `slot` uses it: image and wrap modes.
  ImportedTexture convert(int index, const char* slot, const std::string& context) {
    if (index < 0) return {};
    if (static_cast<size_t>(index) >= model_.textures.size()) {
      throw InputError(context + ": " + slot + " texture " + std::to_string(index) +
                       " does not exist");
    }
    const tinygltf::Texture& texture = model_.textures[static_cast<size_t>(index)];
    const int source = texture.source;
    if (source < 0 || static_cast<size_t>(source) >= model_.images.size()) {
      reportWarnings(context, std::string(slot) + " texture has no usable image source; ignored",
                     warnings_);
      return {};
    }
    ImportedTexture out;
    if (!imageOf(static_cast<size_t>(source), out)) {
      reportWarnings(context, std::string(slot) + " image has no data; texture ignored", warnings_);
      return {};
    }
    if (texture.sampler >= 0 && static_cast<size_t>(texture.sampler) < model_.samplers.size()) {
      const tinygltf::Sampler& sampler = model_.samplers[static_cast<size_t>(texture.sampler)];
      out.wrapU = wrapMode(sampler.wrapS);
      out.wrapV = wrapMode(sampler.wrapT);
    }
    return out;
  }

  // KHR_texture_transform's offset, rotation, scale and texCoord override (defaults: none).
  static void readTextureTransform(const tinygltf::Value& v, const std::string& where,
                                   ImportedTexture& out, int& texCoord) {
    if (!v.IsObject()) throw InputError(where + ": expected an object");
    const auto vec2 = [&](const char* key, glm::vec2& value) {
      if (!v.Has(key)) return;
      const tinygltf::Value& a = v.Get(key);
      if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber())
        throw InputError(where + "." + key + ": expected 2 numbers");
      value = glm::vec2(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble());
    };
    vec2("offset", out.uvOffset);
    vec2("scale", out.uvScale);
    if (v.Has("rotation")) {
      if (!v.Get("rotation").IsNumber()) throw InputError(where + ".rotation: expected a number");
      out.uvRotation = static_cast<float>(v.Get("rotation").GetNumberAsDouble());
    }
    if (v.Has("texCoord")) {
      const tinygltf::Value& t = v.Get("texCoord");
      if (!t.IsNumber() || t.GetNumberAsDouble() < 0)
        throw InputError(where + ".texCoord: expected an integer >= 0");
      texCoord = static_cast<int>(t.GetNumberAsDouble());
    }
    const bool finite = std::isfinite(out.uvOffset.x) && std::isfinite(out.uvOffset.y) &&
                        std::isfinite(out.uvScale.x) && std::isfinite(out.uvScale.y) &&
                        std::isfinite(out.uvRotation);
    if (!finite) throw InputError(where + ": values must be finite");
  }

  // Fills `out`'s image: the external file, or the embedded bytes (shared); false if neither.
  bool imageOf(size_t source, ImportedTexture& out) {
    const tinygltf::Image& image = model_.images[source];
    if (!image.uri.empty() && !isDataUri(image.uri)) {
      out.path = resolveAssetPath(path_, percentDecode(image.uri));
      return true;
    }
    if (image.image.empty()) return false;
    if (!embedded_[source]) {
      embedded_[source] = std::make_shared<const std::vector<unsigned char>>(image.image);
    }
    out.bytes = embedded_[source];
    out.name = path_ + "#image" + std::to_string(source);
    return true;
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  std::vector<std::string>* warnings_;
  std::vector<std::shared_ptr<const std::vector<unsigned char>>> embedded_;  // per image
  bool warnedTexCoord_ = false;
};

// The number extension `name` of material `mat` gives under `key`, if any.
std::optional<double> extensionNumber(const tinygltf::Material& mat, const char* name,
                                      const char* key) {
  const auto it = mat.extensions.find(name);
  if (it == mat.extensions.end() || !it->second.Has(key)) return std::nullopt;
  const tinygltf::Value& v = it->second.Get(key);
  if (!v.IsNumber()) return std::nullopt;
  return v.GetNumberAsDouble();
}

// alphaMode and alphaCutoff (defaults OPAQUE and 0.5); an unknown mode warns and is opaque.
void convertAlpha(const tinygltf::Material& mat, const std::string& context, ImportedMaterial& m,
                  std::vector<std::string>* warnings) {
  if (mat.alphaMode == "MASK") {
    m.alphaMode = ImportedAlphaMode::Mask;
  } else if (mat.alphaMode == "BLEND") {
    m.alphaMode = ImportedAlphaMode::Blend;
  } else if (!mat.alphaMode.empty() && mat.alphaMode != "OPAQUE") {
    reportWarnings(context, "unknown alphaMode '" + mat.alphaMode + "'; the surface is opaque",
                   warnings);
  }
  m.alphaCutoff = static_cast<float>(mat.alphaCutoff);
  if (!(m.alphaCutoff >= 0.0f)) {
    throw InputError(context + ": alphaCutoff must be >= 0, got " +
                     std::to_string(mat.alphaCutoff));
  }
}

// Reads one material extension's properties (KHR_materials_*): numbers, colours and texture
// infos, each checked. A value of the wrong type is an InputError naming the property's JSON
// path; a number outside its range is clamped with a warning.
class ExtensionReader {
 public:
  ExtensionReader(const tinygltf::Value& ext, std::string where, std::vector<std::string>* warnings)
      : ext_(ext), where_(std::move(where)), warnings_(warnings) {}

  float number(const char* key, float fallback, float lo, float hi) const {
    if (!ext_.Has(key)) return fallback;
    const tinygltf::Value& v = ext_.Get(key);
    if (!v.IsNumber()) throw InputError(where_ + "." + key + ": expected a number");
    const double x = v.GetNumberAsDouble();
    if (!(x >= lo && x <= hi)) {
      reportWarnings(where_ + "." + key,
                     std::to_string(x) + " is outside [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]; clamped",
                     warnings_);
      return std::isnan(x) ? fallback : static_cast<float>(std::clamp<double>(x, lo, hi));
    }
    return static_cast<float>(x);
  }

  glm::vec3 color(const char* key, const glm::vec3& fallback) const {
    if (!ext_.Has(key)) return fallback;
    const tinygltf::Value& v = ext_.Get(key);
    glm::vec3 c(0.0f);
    if (!v.IsArray() || v.ArrayLen() != 3)
      throw InputError(where_ + "." + key + ": expected 3 numbers");
    for (int i = 0; i < 3; ++i) {
      if (!v.Get(i).IsNumber()) throw InputError(where_ + "." + key + ": expected 3 numbers");
      c[i] = static_cast<float>(std::max(0.0, v.Get(i).GetNumberAsDouble()));
    }
    return c;
  }

  // The texture info under `key` ({"index", "texCoord"}), converted; absent when not given.
  ImportedTexture texture(const char* key, const char* slot, TextureConverter& textures) const {
    if (!ext_.Has(key)) return {};
    const tinygltf::Value& info = ext_.Get(key);
    const std::string path = where_ + "." + key;
    if (!info.IsObject() || !info.Has("index") || !info.Get("index").IsInt())
      throw InputError(path + ": expected a texture info with an integer \"index\"");
    // As a core textureInfo: index, texCoord and its own extensions (KHR_texture_transform).
    tinygltf::TextureInfo core;
    core.index = info.Get("index").GetNumberAsInt();
    core.texCoord = 0;
    if (info.Has("texCoord")) {
      if (!info.Get("texCoord").IsInt()) throw InputError(path + ".texCoord: expected an integer");
      core.texCoord = info.Get("texCoord").GetNumberAsInt();
    }
    if (info.Has("extensions")) {
      const tinygltf::Value& extensions = info.Get("extensions");
      for (const std::string& name : extensions.Keys())
        core.extensions[name] = extensions.Get(name);
    }
    return textures.convert(core, slot, path);
  }

 private:
  const tinygltf::Value& ext_;
  std::string where_;
  std::vector<std::string>* warnings_;
};

// Material extension `name` of `mat`, or null when the material does not use it.
const tinygltf::Value* materialExtension(const tinygltf::Material& mat, const char* name) {
  const auto it = mat.extensions.find(name);
  if (it == mat.extensions.end()) return nullptr;
  return &it->second;
}

// KHR_materials_transmission, KHR_materials_ior, KHR_materials_volume and
// KHR_materials_specular: the dielectric's transmission, ior, thin or solid volume and F0.
void convertDielectric(const tinygltf::Material& mat, const std::string& context,
                       TextureConverter& textures, std::vector<std::string>* warnings,
                       ImportedDielectric& d) {
  const std::string where = context + ": extensions.";
  if (const tinygltf::Value* ext = materialExtension(mat, "KHR_materials_transmission")) {
    const ExtensionReader r(*ext, where + "KHR_materials_transmission", warnings);
    d.transmission = r.number("transmissionFactor", 0.0f, 0.0f, 1.0f);
    d.transmissionMap = r.texture("transmissionTexture", "transmission", textures);
  }
  if (const tinygltf::Value* ext = materialExtension(mat, "KHR_materials_ior")) {
    d.ior = ExtensionReader(*ext, where + "KHR_materials_ior", warnings)
                .number("ior", 1.5f, 1.0f, 4.0f);
    d.specifiesF0 = true;
  }
  if (const tinygltf::Value* ext = materialExtension(mat, "KHR_materials_specular")) {
    const ExtensionReader r(*ext, where + "KHR_materials_specular", warnings);
    d.specularFactor = r.number("specularFactor", 1.0f, 0.0f, 1.0f);
    d.specularMap = r.texture("specularTexture", "specular", textures);
    d.specularColor = r.color("specularColorFactor", glm::vec3(1.0f));
    d.specularColorMap = r.texture("specularColorTexture", "specular colour", textures);
    d.specifiesF0 = true;
  }
  if (const tinygltf::Value* ext = materialExtension(mat, "KHR_materials_volume")) {
    const ExtensionReader r(*ext, where + "KHR_materials_volume", warnings);
    const float thickness = r.number("thicknessFactor", 0.0f, 0.0f, 1e30f);
    const float distance = r.number("attenuationDistance", INFINITY, 0.0f, INFINITY);
    const glm::vec3 color = r.color("attenuationColor", glm::vec3(1.0f));
    d.thinWalled = thickness <= 0.0f;  // the specification's thin-walled case
    // Beer-Lambert over the thickness, c^(thickness / distance), split between the two surface
    // crossings of a path through the object (an approximation: the real path length varies).
    if (!d.thinWalled && distance > 0.0f && std::isfinite(distance)) {
      d.transmissionTint = glm::pow(glm::clamp(color, glm::vec3(0.0f), glm::vec3(1.0f)),
                                    glm::vec3(0.5f * thickness / distance));
    }
    if (ext->Has("thicknessTexture")) {
      reportWarnings(context,
                     "KHR_materials_volume thicknessTexture is ignored; thicknessFactor is used",
                     warnings);
    }
  }
}

// KHR_materials_clearcoat: the clear coat's weight and roughness (factors x textures).
void convertClearcoat(const tinygltf::Material& mat, const std::string& context,
                      TextureConverter& textures, std::vector<std::string>* warnings,
                      ImportedDielectric& d) {
  const tinygltf::Value* ext = materialExtension(mat, "KHR_materials_clearcoat");
  if (!ext) return;
  const ExtensionReader r(*ext, context + ": extensions.KHR_materials_clearcoat", warnings);
  d.clearcoat = r.number("clearcoatFactor", 0.0f, 0.0f, 1.0f);
  d.clearcoatMap = r.texture("clearcoatTexture", "clear coat", textures);
  d.clearcoatRoughness = r.number("clearcoatRoughnessFactor", 0.0f, 0.0f, 1.0f);
  d.clearcoatRoughnessMap =
      r.texture("clearcoatRoughnessTexture", "clear coat roughness", textures);
  if (ext->Has("clearcoatNormalTexture")) {
    reportWarnings(context,
                   "KHR_materials_clearcoat clearcoatNormalTexture is ignored; the coat follows "
                   "the base's shading normal",
                   warnings);
  }
}

// Converts one material's metallic-roughness model, normal and occlusion maps and emission.
ImportedMaterial convertMaterial(const tinygltf::Material& mat, const std::string& name,
                                 const std::string& context, TextureConverter& textures,
                                 std::vector<std::string>* warnings) {
  ImportedMaterial m;
  m.name = name;
  const tinygltf::PbrMetallicRoughness& pbr = mat.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() >= 3) {
    m.diffuse = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
  }
  if (pbr.baseColorFactor.size() >= 4) m.alpha = static_cast<float>(pbr.baseColorFactor[3]);
  convertAlpha(mat, context, m, warnings);
  m.doubleSided = mat.doubleSided;
  m.metallic = static_cast<float>(pbr.metallicFactor);
  m.roughness = static_cast<float>(pbr.roughnessFactor);
  m.normalScale = static_cast<float>(mat.normalTexture.scale);
  m.baseColorMap = textures.convert(pbr.baseColorTexture, "base colour", context);
  m.metallicRoughnessMap =
      textures.convert(pbr.metallicRoughnessTexture, "metallic-roughness", context);
  m.normalMap = textures.convert(mat.normalTexture, "normal", context);
  m.occlusionMap = textures.convert(mat.occlusionTexture, "occlusion", context);
  m.occlusionStrength = static_cast<float>(mat.occlusionTexture.strength);
  // Every glTF material is a metallic-roughness one, with the specification's defaults where
  // the file says nothing (metallic 1, roughness 1): what glTF viewers and Blender show.
  m.principled = true;
  if (mat.emissiveFactor.size() >= 3) {
    m.emission = glm::vec3(mat.emissiveFactor[0], mat.emissiveFactor[1], mat.emissiveFactor[2]);
  }
  // KHR_materials_emissive_strength scales the emissive factor beyond 1.
  if (const auto strength =
          extensionNumber(mat, "KHR_materials_emissive_strength", "emissiveStrength")) {
    m.emission *= static_cast<float>(*strength);
  }
  convertDielectric(mat, context, textures, warnings, m.dielectric);
  convertClearcoat(mat, context, textures, warnings, m.dielectric);
  // The emissive texture (sRGB) multiplies the factor: glTF's emission = factor x texture.
  m.emissionMap = textures.convert(mat.emissiveTexture, "emissive", context);
  return m;
}

}  // namespace

// Converts every material of the file, in order.
std::vector<ImportedMaterial> convertMaterials(const tinygltf::Model& model,
                                               const std::string& path,
                                               std::vector<std::string>* warnings) {
  TextureConverter textures(model, path, warnings);
  std::vector<ImportedMaterial> out;
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& mat = model.materials[i];
    const std::string name = mat.name.empty() ? "material" + std::to_string(i) : mat.name;
    const std::string context = path + ": material '" + name + "'";
    out.push_back(convertMaterial(mat, name, context, textures, warnings));
  }
  return out;
}

}  // namespace tessera::geometry_detail
