// Mesh-file materials to scene materials: glTF metallic-roughness materials become principled
// ones (factors x textures), OBJ materials diffuse ones.
#include "material_import.h"

#include <algorithm>

#include "tessera/core/error.h"

namespace tessera::scene_detail {

Material diffuseMaterial(const std::string& name, const glm::vec3& color) {
  Material m;
  m.name = name;
  m.kind = MaterialKind::Diffuse;
  m.layers.emplace_back();
  m.layers[0].baseColor.value = color;
  m.layers[0].specular.value = 0.0f;
  return m;
}

void MaterialImporter::fail(const std::string& path, const std::string& message) const {
  throw InputError(sceneFile_ + ": " + path + ": " + message);
}

// Registers an already loaded image as scene texture `name` with the default filter.
TextureRef MaterialImporter::addLoadedTexture(const std::string& name,
                                              std::shared_ptr<const tex::Texture> image) {
  SceneTexture st;
  st.name = name;
  st.filter = textures_.defaultFilter;  // already prepared
  st.image = std::move(image);
  textures_.index[name] = static_cast<int>(textures_.scene.textures.size());
  textures_.scene.textures.push_back(std::move(st));
  return TextureRef{name, textures_.index[name]};
}

// The scene texture of a mesh file's texture: each image is loaded once per colour space and
// wrap modes, however many materials (or shapes using the same file) refer to it.
TextureRef MaterialImporter::imageTexture(const ImportedTexture& t, tex::ColorSpace colorSpace,
                                          const std::string& jsonPath) {
  tex::TextureDesc desc;
  desc.colorSpace = colorSpace;
  desc.wrapU = t.wrapU;
  desc.wrapV = t.wrapV;
  const std::string key = (t.bytes ? "embedded:" + t.name : "file:" + t.path) +
                          (colorSpace == tex::ColorSpace::Srgb ? "|srgb|" : "|linear|") +
                          std::to_string(static_cast<int>(t.wrapU)) + "," +
                          std::to_string(static_cast<int>(t.wrapV));
  if (const auto it = textures_.index.find(key); it != textures_.index.end())
    return TextureRef{it->first, it->second};
  if (!t.bytes) {
    TextureDecl decl;
    decl.name = key;
    decl.source = ImageTexture{t.path, colorSpace};
    decl.desc = desc;
    decl.jsonPath = jsonPath;
    textures_.addDeclared(decl);
    return TextureRef{key, textures_.index.at(key)};
  }
  try {
    return addLoadedTexture(
        key, tex::loadTextureFromMemory(t.bytes->data(), t.bytes->size(), t.name, desc));
  } catch (const tex::TextureError& e) {
    fail(jsonPath, e.what());
  }
}

TextureRef MaterialImporter::importTexture(const ImportedTexture& t, tex::ColorSpace colorSpace,
                                           const std::string& jsonPath) {
  TextureRef ref = imageTexture(t, colorSpace, jsonPath);
  ref.uvSet = t.uvSet;
  ref.transform = UvTransform::fromGltf(t.uvOffset, t.uvRotation, t.uvScale);
  return ref;
}

OcclusionInput MaterialImporter::importOcclusion(const ImportedMaterial& im,
                                                 const std::string& shapePath) {
  OcclusionInput o;
  if (!im.occlusionMap.present()) return o;
  const std::string where = shapePath + " (material '" + im.name + "' map)";
  o.texture = importTexture(im.occlusionMap, tex::ColorSpace::Linear, where);
  o.strength = std::clamp(im.occlusionStrength, 0.0f, 1.0f);
  return o;
}

// A glTF metallic-roughness material: factors x textures (base colour sRGB; roughness from
// G, metallic from B of the linear metallic-roughness map), the normal map with its scale.
Material MaterialImporter::principledMaterial(const ImportedMaterial& im,
                                              const std::string& where) {
  Material m;
  m.name = im.name;
  m.kind = MaterialKind::Principled;
  SurfaceInputs& s = m.layers.emplace_back();
  s.baseColor.value = glm::clamp(im.diffuse, glm::vec3(0.0f), glm::vec3(1.0f));
  s.metallic.value = std::clamp(im.metallic, 0.0f, 1.0f);
  s.roughness.value = std::clamp(im.roughness, 0.0f, 1.0f);
  s.normalMap.strength = im.normalScale;
  if (im.baseColorMap.present())
    s.baseColor.texture = importTexture(im.baseColorMap, tex::ColorSpace::Srgb, where);
  if (im.metallicRoughnessMap.present()) {
    const TextureRef ref = importTexture(im.metallicRoughnessMap, tex::ColorSpace::Linear, where);
    s.roughness.texture = ref;
    s.roughness.channel = 1;
    s.metallic.texture = ref;
    s.metallic.channel = 2;
  }
  if (im.normalMap.present())
    s.normalMap.texture = importTexture(im.normalMap, tex::ColorSpace::Linear, where);
  forEachTexture(s, [&](const TextureRef& r) { m.usesTextures = m.usesTextures || r.present(); });
  return m;
}

// Materials that came inside a mesh file become scene materials (each image once).
int MaterialImporter::importMaterial(const ImportedMaterial& im, const std::string& shapePath) {
  const std::string where = shapePath + " (material '" + im.name + "' map)";
  if (im.principled) {
    Material m = principledMaterial(im, where);
    m.emission = glm::max(im.emission, glm::vec3(0.0f));
    // Emission = factor x texture (sRGB); the baked occlusion feeds the AOV and masks only.
    if (im.emissionMap.present() && m.isEmissive())  // a zero factor emits nothing: not loaded
      m.emissionTexture = importTexture(im.emissionMap, tex::ColorSpace::Srgb, where);
    m.occlusion = importOcclusion(im, shapePath);
    m.usesTextures = m.usesTextures || m.emissionTexture.present() || m.occlusion.texture.present();
    textures_.scene.materials.push_back(std::move(m));
    return static_cast<int>(textures_.scene.materials.size()) - 1;
  }
  Material m = diffuseMaterial(im.name, glm::clamp(im.diffuse, glm::vec3(0.0f), glm::vec3(1.0f)));
  m.emission = glm::max(im.emission, glm::vec3(0.0f));
  ImportedTexture map = im.baseColorMap;
  if (!map.present() && !im.diffuseMap.empty()) map.path = im.diffuseMap;
  if (map.present()) {
    m.layers[0].baseColor.texture = importTexture(map, tex::ColorSpace::Srgb, where);
    m.layers[0].baseColor.value = glm::vec3(1.0f);
    m.usesTextures = true;
  }
  textures_.scene.materials.push_back(m);
  return static_cast<int>(textures_.scene.materials.size()) - 1;
}

}  // namespace tessera::scene_detail
