// Internal to the scene builder: the images a scene file names — declared textures (image
// files, procedural checkers) and the environment map — loaded or rasterised within the
// images' memory budget.
#pragma once

#include <memory>
#include <string>

#include "image_prefetch.h"
#include "material_import.h"
#include "tessera/renderer/scene/scene.h"

namespace tessera::scene_detail {

// Where a scene's images are accounted: the scene file (error messages start with its name),
// the images' memory budget and the scene's texture-load seconds, both grown by every image
// loaded, and the images decoded ahead of their turn (null: none). Not thread-safe: one
// builder's loads run one after another.
struct ImageLoadContext {
  const std::string& sceneFile;
  TextureMemory& memory;
  double& loadSeconds;
  ImagePrefetch* prefetch = nullptr;
  tex::TextureCache* textureCache = nullptr;  // streams tiled, MIP-mapped files; null: none
};

// The tile cache of render.textureCacheBytes (null for 0), its size reserved in the images'
// budget. Throws InputError at render.texture_cache_mb when it does not fit the memory limit.
std::shared_ptr<tex::TextureCache> createTextureCache(const SceneDesc& desc, TextureMemory& memory);

// The request that decodes a declared image texture ahead (ImagePrefetch); false for a
// checker, which is made, not read, and for a file `cache` streams.
bool declaredImageRequest(const TextureDecl& t, const tex::TextureCache* cache, ImageRequest& out);

// The scene texture `t` declares, filtered with `filter` (prepared here: weight maps are built
// now, never while rendering): an image file loaded, or a checker rasterised, within the
// budget. Throws InputError "<scene file>: <t's JSON path>.file: <reason>" when the image
// cannot be read, and at ".resolution" instead for a checker over the budget.
SceneTexture loadDeclaredTexture(const TextureDecl& t, tex::FilterOptions filter,
                                 const ImageLoadContext& context);

// An "environment" light's map from `file` (linear, repeated in u, clamped in v, negative
// radiance clamped to 0), within the budget. Throws InputError at `<jsonPath>.file`.
std::shared_ptr<const tex::Texture> loadEnvironmentMap(const std::string& file,
                                                       const std::string& jsonPath,
                                                       const ImageLoadContext& context);

}  // namespace tessera::scene_detail
