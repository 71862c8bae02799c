// The images a scene file names, loaded for the scene builder (see scene_textures.h): image
// files through the texturing library, procedural checkers rasterised, each timed and counted
// against the images' memory budget.
#include "scene_textures.h"

#include <chrono>
#include <cstdio>

#include "environment_map.h"
#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/kind_table.h"

namespace tessera::scene_detail {

namespace {

[[noreturn]] void fail(const ImageLoadContext& context, const std::string& path,
                       const std::string& message) {
  throw InputError(context.sceneFile + ": " + pathForMessage(path) + ": " + message);
}

// For a declared image too large for the budget: how a tile cache would render it.
std::string streamingHint(const ImageTexture* declared, const ImageLoadContext& context) {
  if (declared == nullptr || declared->encoding || context.textureCache) return "";
  if (tex::isStreamable(declared->file))
    return "; the file is tiled and MIP-mapped: --texture-cache SIZE (render.texture_cache_mb) "
           "streams it instead of loading it";
  return "; `tessera texture make-tx` writes a tiled, MIP-mapped copy that --texture-cache SIZE "
         "streams";
}

// The image `load(budget)` returns, timed into the context's load seconds and added to its
// memory. A texturing error becomes an InputError at `filePath`, or at `budgetPath` (with where
// the budget came from) when the image would exceed the budget.
// An image the context's prefetch decoded under `prefetchKey` (when not empty) is taken
// instead of loaded. `declared`: the scene's image texture being loaded, whose budget error
// then says how streaming would avoid it.
template <class Load>
std::shared_ptr<const tex::Texture> loadImage(const Load& load, const std::string& filePath,
                                              const std::string& budgetPath,
                                              const ImageLoadContext& context,
                                              const std::string& prefetchKey = {},
                                              const ImageTexture* declared = nullptr) {
  std::shared_ptr<const tex::Texture> image;
  if (context.prefetch && !prefetchKey.empty())
    image = context.prefetch->take(prefetchKey, context.memory.budget());
  const auto start = std::chrono::steady_clock::now();
  try {
    if (!image) image = load(context.memory.budget());
  } catch (const tex::TextureMemoryError& e) {
    fail(context, budgetPath,
         e.what() + context.memory.explanation() + streamingHint(declared, context));
  } catch (const tex::TextureError& e) {
    fail(context, filePath, e.what());
  }
  context.loadSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.memory.add(*image);
  return image;
}

// A streamed texture of sRGB-encoded integers is filtered before it is decoded
// (texture_cache.h): darker wherever a footprint spans contrasting texels.
void warnIfEncoded(const tex::Texture& t, const std::string& where) {
  if (t.desc().colorSpace != tex::ColorSpace::Srgb || t.texelType() == tex::TexelType::Half ||
      t.texelType() == tex::TexelType::Float)
    return;
  std::fprintf(stderr,
               "warning: %s: streamed sRGB texels are filtered before they are decoded (darker "
               "where a pixel spans contrasting texels); write a linear texture with `tessera "
               "texture make-tx` and declare \"color_space\": \"linear\"\n",
               where.c_str());
}

// Rasterises a procedural checkerboard into a texture (type "checker").
std::shared_ptr<const tex::Texture> makeChecker(const CheckerTexture& t, tex::TextureDesc desc) {
  const int n = t.resolution;
  tex::checkImageSize(n, n, 3, 0, desc, "the checker");  // before its pixels are allocated
  std::vector<float> pixels(static_cast<std::size_t>(n) * n * 3);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const int cx = x * t.checks / n, cy = y * t.checks / n;
      const glm::vec3 c = ((cx + cy) & 1) ? t.color1 : t.color0;
      float* p = &pixels[(static_cast<std::size_t>(y) * n + x) * 3];
      p[0] = c.x;
      p[1] = c.y;
      p[2] = c.z;
    }
  }
  desc.colorSpace = tex::ColorSpace::Linear;
  return tex::Texture::fromPixels(n, n, 3, pixels.data(), desc);
}

}  // namespace

std::shared_ptr<tex::TextureCache> createTextureCache(const SceneDesc& desc,
                                                      TextureMemory& memory) {
  const std::uint64_t bytes = desc.render.textureCacheBytes;
  if (bytes == 0) return nullptr;
  if (bytes > memory.budget()) {
    throw InputError(desc.fileName + ": render.texture_cache_mb: a texture cache of " +
                     formatBytes(bytes) + " does not fit" + memory.explanation());
  }
  memory.loaded += bytes;
  try {
    return tex::TextureCache::create(static_cast<std::size_t>(bytes));
  } catch (const tex::TextureError& e) {
    throw InputError(desc.fileName + ": render.texture_cache_mb: " + e.what());
  }
}

namespace {

// A declared image file within `budget`: decoded by its codec, streamed through the context's
// cache when the file is tiled and MIP-mapped, or loaded.
std::shared_ptr<const tex::Texture> loadImageFile(const TextureDecl& t, const ImageTexture& i,
                                                  std::size_t budget,
                                                  const ImageLoadContext& context) {
  tex::TextureDesc desc = t.desc;
  desc.colorSpace = i.colorSpace;
  if (context.textureCache && !i.encoding) {
    // Null for a file that is not tiled and MIP-mapped. The texture keeps the cache alive.
    if (auto s = tex::openStreamedTexture(i.file, desc, context.textureCache->shared_from_this())) {
      warnIfEncoded(*s, context.sceneFile + ": " + pathForMessage(t.jsonPath));
      return s;
    }
  }
  desc.maxBytes = budget;
  return i.encoding ? tex::loadEncodedTexture(i.file, *i.encoding, desc)
                    : tex::loadTexture(i.file, desc);
}

}  // namespace

bool declaredImageRequest(const TextureDecl& t, const tex::TextureCache* cache, ImageRequest& out) {
  const auto* image = std::get_if<ImageTexture>(&t.source);
  if (!image || image->encoding) return false;  // encoded files are decoded by their codec
  if (cache && tex::isStreamable(image->file)) return false;  // read through the cache instead
  out.desc = t.desc;
  out.desc.colorSpace = image->colorSpace;
  out.file = image->file;
  out.key = imageKey("file:" + image->file, out.desc);
  return true;
}

SceneTexture loadDeclaredTexture(const TextureDecl& t, tex::FilterOptions filter,
                                 const ImageLoadContext& context) {
  SceneTexture st;
  st.name = t.name;
  st.filter = filter;
  tex::prepareFilter(st.filter);
  const bool checker = std::holds_alternative<CheckerTexture>(t.source);
  st.source = checker ? "checker" : std::get<ImageTexture>(t.source).file;
  if (!checker && std::get<ImageTexture>(t.source).encoding)
    st.encoding = std::get<ImageTexture>(t.source).encoding->codec;
  // An image file is loaded as its prefetch request describes it (same file, same desc); a
  // streamed file was not decoded ahead, so its key finds nothing.
  ImageRequest request;
  const std::string key = declaredImageRequest(t, nullptr, request) ? request.key : std::string();
  const auto load = [&](std::size_t budget) {
    return std::visit(
        Overloaded{[&](const ImageTexture& i) { return loadImageFile(t, i, budget, context); },
                   [&](const CheckerTexture& c) {
                     tex::TextureDesc desc = t.desc;
                     desc.maxBytes = budget;
                     return makeChecker(c, desc);
                   }},
        t.source);
  };
  st.image = loadImage(load, t.jsonPath + ".file", t.jsonPath + (checker ? ".resolution" : ".file"),
                       context, key, std::get_if<ImageTexture>(&t.source));
  return st;
}

std::shared_ptr<const tex::Texture> loadEnvironmentMap(const std::string& file,
                                                       const std::string& jsonPath,
                                                       const ImageLoadContext& context) {
  const auto load = [&](std::size_t budget) {
    tex::TextureDesc d;
    d.colorSpace = tex::ColorSpace::Linear;
    d.wrapU = tex::WrapMode::Repeat;
    d.wrapV = tex::WrapMode::Clamp;
    d.maxBytes = budget;
    return withoutNegativeRadiance(tex::loadTexture(file, d), file);
  };
  return loadImage(load, jsonPath + ".file", jsonPath + ".file", context);
}

}  // namespace tessera::scene_detail
