// Mesh-file materials to scene materials: glTF metallic-roughness materials become principled
// ones (factors x textures), OBJ materials diffuse ones.
#include "material_import.h"

#include <algorithm>
#include <chrono>

#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"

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

std::size_t TextureMemory::budget() const {
  const std::uint64_t limit = memoryLimit(), used = addBytes(film, loaded);
  const std::uint64_t left = used >= limit ? 1 : limit - used;
  return static_cast<std::size_t>(std::min<std::uint64_t>(left, SIZE_MAX));
}

std::string TextureMemory::explanation() const {
  return ": what the memory limit of " + formatBytes(memoryLimit()) +
         " (set with --max-memory) leaves after " + formatBytes(film) + " for the film and " +
         formatBytes(loaded) + " of images loaded before";
}

void MaterialImporter::fail(const std::string& path, const std::string& message) const {
  throw InputError(sceneFile_ + ": " + path + ": " + message);
}

// Registers an already loaded image as scene texture `name` with the default filter.
TextureRef MaterialImporter::addLoadedTexture(const std::string& name, const std::string& source,
                                              std::shared_ptr<const tex::Texture> image) {
  SceneTexture st;
  st.name = name;
  st.source = source;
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
  const std::string key = imageKey(t.bytes ? "embedded:" + t.name : "file:" + t.path, desc);
  if (const auto it = textures_.index.find(key); it != textures_.index.end())
    return TextureRef{it->first, it->second};
  if (collecting_) {
    ImageRequest r;
    r.key = key;
    r.file = t.path;
    r.bytes = t.bytes.get();
    r.name = t.name;
    r.desc = desc;
    collecting_->push_back(std::move(r));
    return TextureRef{};
  }
  if (!t.bytes) {
    TextureDecl decl;
    decl.name = key;
    decl.source = ImageTexture{t.path, colorSpace};
    decl.desc = desc;
    decl.jsonPath = jsonPath;
    textures_.addDeclared(decl);
    return TextureRef{key, textures_.index.at(key)};
  }
  desc.maxBytes = textures_.memory.budget();
  std::shared_ptr<const tex::Texture> image = textures_.prefetch.take(key, desc.maxBytes);
  const auto start = std::chrono::steady_clock::now();
  try {
    if (!image) image = tex::loadTextureFromMemory(t.bytes->data(), t.bytes->size(), t.name, desc);
  } catch (const tex::TextureMemoryError& e) {
    fail(jsonPath, e.what() + textures_.memory.explanation());
  } catch (const tex::TextureError& e) {
    fail(jsonPath, e.what());
  }
  textures_.scene.textureLoadSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  textures_.memory.add(*image);
  return addLoadedTexture(key, t.name, std::move(image));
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

void MaterialImporter::prefetchImages(const std::vector<const ImportedMaterial*>& materials,
                                      const std::string& shapePath) {
  std::vector<ImageRequest> requests;
  collecting_ = &requests;
  try {
    for (const ImportedMaterial* im : materials) (void)importMaterial(*im, shapePath);
  } catch (const std::exception&) {
    // The import itself reports it, in its turn; the images before it are still decoded.
  }
  collecting_ = nullptr;
  textures_.prefetch.decode(requests, textures_.memory.budget(), textures_.threads,
                            textures_.scene.textureLoadSeconds);
}

namespace {

// glTF alpha: alphaMode and alphaCutoff; alpha = baseColorFactor[3] x the base colour
// texture's alpha channel (its 4th channel: RGBA images keep their alpha, linear).
void importAlpha(const ImportedMaterial& im, Material& m) {
  m.doubleSided = im.doubleSided;
  if (im.alphaMode == ImportedAlphaMode::Opaque) return;  // alpha ignored
  m.alpha.mode = im.alphaMode == ImportedAlphaMode::Mask ? AlphaMode::Mask : AlphaMode::Blend;
  m.alpha.cutoff = im.alphaCutoff;
  m.alpha.alpha.value = std::clamp(im.alpha, 0.0f, 1.0f);
  const TextureRef& base = m.layers.front().baseColor.texture;
  if (base.present()) {
    m.alpha.alpha.texture = base;
    m.alpha.alpha.channel = 3;
  }
}

}  // namespace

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
  importDielectric(im.dielectric, s, where);
  m.transmissive = s.transmission > 0.0f;
  forEachTexture(s, [&](const TextureRef& r) { m.usesTextures = m.usesTextures || r.present(); });
  importAlpha(im, m);
  return m;
}

// glTF's material extensions on the dielectric: transmission (x texture R) with its ior, thin
// or solid; the F0 of KHR_materials_ior / KHR_materials_specular as specular = specularFactor
// (x texture A) and specular tint = F0(ior) specularColor (x texture RGB), so the Bsdf's
// specular x min(tint, 1) is the specification's min(F0(ior) specularColor, 1) specularFactor;
// the clear coat's weight (x texture R) and roughness (x texture G).
void MaterialImporter::importDielectric(const ImportedDielectric& d, SurfaceInputs& s,
                                        const std::string& where) {
  s.transmission = std::clamp(d.transmission, 0.0f, 1.0f);
  if (d.transmissionMap.present())
    s.transmissionTexture = importTexture(d.transmissionMap, tex::ColorSpace::Linear, where);
  s.ior = std::clamp(d.ior, 1.0f, 4.0f);
  s.thinWalled = d.thinWalled;
  s.transmissionTint = d.transmissionTint;
  if (d.specifiesF0) {
    const float r = (s.ior - 1.0f) / (s.ior + 1.0f);
    s.specular.value = d.specularFactor;
    s.specularTint.value = r * r * d.specularColor;
    if (d.specularMap.present()) {
      s.specular.texture = importTexture(d.specularMap, tex::ColorSpace::Linear, where);
      s.specular.channel = 3;
    }
    if (d.specularColorMap.present())
      s.specularTint.texture = importTexture(d.specularColorMap, tex::ColorSpace::Srgb, where);
  }
  s.clearcoat.value = std::clamp(d.clearcoat, 0.0f, 1.0f);
  s.clearcoatRoughness.value = std::clamp(d.clearcoatRoughness, 0.0f, 1.0f);
  if (d.clearcoatMap.present())
    s.clearcoat.texture = importTexture(d.clearcoatMap, tex::ColorSpace::Linear, where);
  if (d.clearcoatRoughnessMap.present()) {
    s.clearcoatRoughness.texture =
        importTexture(d.clearcoatRoughnessMap, tex::ColorSpace::Linear, where);
    s.clearcoatRoughness.channel = 1;
  }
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
    if (collecting_) return -1;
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
  if (collecting_) return -1;
  textures_.scene.materials.push_back(m);
  return static_cast<int>(textures_.scene.materials.size()) - 1;
}

}  // namespace tessera::scene_detail
