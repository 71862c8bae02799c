// glTF materials: the metallic-roughness model, its textures (images from files, data URIs and
// buffer views; sampler wrap modes) and the material extensions Tessera maps, to ImportedMaterial.
#include "gltf_materials.h"

#include "tessera/core/error.h"
#include "tessera/geometry/load_util.h"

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

// Converts one material's metallic-roughness model, normal and occlusion maps and emission.
ImportedMaterial convertMaterial(const tinygltf::Material& mat, const std::string& name,
                                 const std::string& context, TextureConverter& textures,
                                 std::vector<std::string>* /*warnings*/) {
  ImportedMaterial m;
  m.name = name;
  const tinygltf::PbrMetallicRoughness& pbr = mat.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() >= 3) {
    m.diffuse = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
  }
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
