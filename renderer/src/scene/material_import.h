// Internal to the scene builder: materials that come inside mesh files (ImportedMaterial: OBJ
// .mtl, glTF) become scene materials, their images scene textures (each loaded once).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "tessera/geometry/mesh.h"
#include "tessera/renderer/scene/scene.h"

#include "image_prefetch.h"

namespace tessera::scene_detail {

// A diffuse material of the given base colour (no specular).
Material diffuseMaterial(const std::string& name, const glm::vec3& color);

// The memory budget of the scene's images: the memory limit (`--max-memory`) less the film and
// the images loaded so far, so that many textures fail with their total as early as one huge
// one does.
struct TextureMemory {
  std::uint64_t film = 0;    // reserved for the film (filmBytes of the camera's resolution)
  std::uint64_t loaded = 0;  // memoryBytes() of every image loaded so far

  // tex::TextureDesc::maxBytes for the next image: what is left (at least 1: 0 = no budget).
  std::size_t budget() const;
  void add(const tex::Texture& texture) { loaded += texture.memoryBytes(); }
  // Appended to a tex::TextureMemoryError's message: where the budget came from.
  std::string explanation() const;
};

// The scene textures being built: the Scene, its name -> index map, how to load a declared
// texture (the builder's own path, with its error messages), the images' memory budget and
// the images decoded ahead (with the threads to decode them on).
struct TextureRegistry {
  Scene& scene;
  std::map<std::string, int>& index;
  TextureMemory& memory;
  std::function<int(const TextureDecl&)> addDeclared;  // loads, registers, returns the index
  tex::FilterOptions defaultFilter;                    // prepared (weight maps built)
  ImagePrefetch& prefetch;
  int threads = 1;
};

// Converts mesh-file materials, appending them to the scene's materials.
class MaterialImporter {
 public:
  MaterialImporter(TextureRegistry textures, std::string sceneFile)
      : textures_(std::move(textures)), sceneFile_(std::move(sceneFile)) {}

  // Appends the scene material for `im` (used by the shape at JSON path `shapePath`); returns
  // its index.
  int importMaterial(const ImportedMaterial& im, const std::string& shapePath);
  // The occlusion map of `im` as a scene texture input (absent when it has none); for `ao`
  // masks reading the mesh file's occlusion under a scene material.
  OcclusionInput importOcclusion(const ImportedMaterial& im, const std::string& shapePath);
  // Decodes, several at a time, the images that importMaterial() of each of `materials` will
  // load (and that are not loaded yet), so that it then finds them decoded.
  void prefetchImages(const std::vector<const ImportedMaterial*>& materials,
                      const std::string& shapePath);

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;
  TextureRef addLoadedTexture(const std::string& name, const std::string& source,
                              std::shared_ptr<const tex::Texture> image);
  // The scene texture of `t`'s image (loaded once), with `t`'s UV set and UV transform.
  TextureRef importTexture(const ImportedTexture& t, tex::ColorSpace colorSpace,
                           const std::string& jsonPath);
  TextureRef imageTexture(const ImportedTexture& t, tex::ColorSpace colorSpace,
                          const std::string& jsonPath);
  Material principledMaterial(const ImportedMaterial& im, const std::string& where);
  void importDielectric(const ImportedDielectric& d, SurfaceInputs& s, const std::string& where);

  TextureRegistry textures_;
  std::string sceneFile_;
  // While prefetchImages() runs importMaterial() to learn which images it loads: where
  // imageTexture() records them instead of loading (and importMaterial() adds no material).
  std::vector<ImageRequest>* collecting_ = nullptr;
};

}  // namespace tessera::scene_detail
