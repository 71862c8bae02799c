// libtessera_oiio.so, streaming (image_io_abi.h): tile caches — OpenImageIO's TextureSystem
// over a private ImageCache each — the streamed textures they open, and the writer of tiled,
// MIP-mapped files for them.
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "oiio_module_common.h"

struct TesseraTextureCache {
  OIIO::ImageCache* cache = nullptr;
  OIIO::TextureSystem* system = nullptr;
  ~TesseraTextureCache() {
    if (system) OIIO::TextureSystem::destroy(system);
    if (cache) OIIO::ImageCache::destroy(cache);
  }
};

struct TesseraStreamedTexture {
  OIIO::ImageCache* cache = nullptr;
  OIIO::TextureSystem* system = nullptr;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
  OIIO::ustring path;
  OIIO::TextureOpt options;  // the wraps; otherwise OpenImageIO's defaults
  int channels = 0;          // looked up: min(channels in the file, 4)
};

namespace tessera_oiio {

// Streaming (image_io_abi.h). The texture system is private to the cache, so its memory bound and
// statistics are this cache's alone.
TesseraTextureCache* openTextureCache(uint64_t maxMemoryBytes) {
  return guarded(
      [&]() -> TesseraTextureCache* {
        auto state = std::make_unique<TesseraTextureCache>();
        state->cache = OIIO::ImageCache::create(/*shared=*/false);
        state->cache->attribute(
            "max_memory_MB", static_cast<float>(static_cast<double>(maxMemoryBytes) / 1048576.0));
        state->system = OIIO::TextureSystem::create(/*shared=*/false, state->cache);
        return state.release();
      },
      nullptr);
}

void closeTextureCache(TesseraTextureCache* cache) {
  guarded(
      [&] {
        delete cache;
        return 0;
      },
      0);
}

void textureCacheStats(const TesseraTextureCache* c, TesseraCacheStats* out) {
  *out = TesseraCacheStats{};
  guarded(
      [&] {
        long long bytes = 0, read = 0;
        int created = 0, peak = 0, files = 0;
        c->cache->getattribute("stat:cache_memory_used", OIIO::TypeInt64, &bytes);
        c->cache->getattribute("stat:bytes_read", OIIO::TypeInt64, &read);
        c->cache->getattribute("stat:tiles_created", created);
        c->cache->getattribute("stat:tiles_peak", peak);
        c->cache->getattribute("stat:unique_files", files);
        *out = TesseraCacheStats{bytes, read, created, peak, files};
        return 0;
      },
      0);
}

namespace {

OIIO::TextureOpt::Wrap oiioWrap(int wrap) {
  switch (wrap) {
    case TESSERA_WRAP_CLAMP:
      return OIIO::TextureOpt::WrapClamp;
    case TESSERA_WRAP_MIRROR:
      return OIIO::TextureOpt::WrapMirror;
    case TESSERA_WRAP_BLACK:
      return OIIO::TextureOpt::WrapBlack;
    default:
      return OIIO::TextureOpt::WrapPeriodic;
  }
}

}  // namespace

TesseraStreamedTexture* openStreamedTexture(TesseraTextureCache* cache, const char* path, int wrapU,
                                            int wrapV, TesseraStreamedInfo* out) {
  return guarded(
      [&]() -> TesseraStreamedTexture* {
        OIIO::TextureSystem* ts = cache->system;
        auto texture = std::make_unique<TesseraStreamedTexture>();
        texture->cache = cache->cache;
        texture->system = ts;
        texture->path = OIIO::ustring(path);
        texture->handle = ts->get_texture_handle(texture->path);
        OIIO::ImageSpec spec;
        if (texture->handle == nullptr || !ts->good(texture->handle) ||
            !ts->get_imagespec(texture->handle, nullptr, 0, spec)) {
          fail(ts->geterror());
          return nullptr;
        }
        int levels = 1;
        ts->get_texture_info(texture->handle, nullptr, 0, OIIO::ustring("miplevels"), OIIO::TypeInt,
                             &levels);
        *out = TesseraStreamedInfo{spec.width, spec.height, spec.nchannels, pixelType(spec.format),
                                   levels};
        texture->channels = std::min(spec.nchannels, 4);
        texture->options.swrap = oiioWrap(wrapU);
        texture->options.twrap = oiioWrap(wrapV);
        return texture.release();
      },
      nullptr);
}

void closeStreamedTexture(TesseraStreamedTexture* texture) {
  delete texture;
}

int streamedLevelSize(const TesseraStreamedTexture* t, int level, int32_t* width, int32_t* height) {
  return guarded(
      [&] {
        OIIO::ImageSpec spec;
        if (!t->cache->get_imagespec(t->path, spec, 0, level)) return fail(t->cache->geterror());
        *width = spec.width;
        *height = spec.height;
        return 1;
      },
      0);
}

int streamedLookup(const TesseraStreamedTexture* t, const float fp[6], float out[4]) {
  out[0] = out[1] = out[2] = out[3] = 0.0f;
  return guarded(
      [&] {
        OIIO::TextureOpt options = t->options;  // the lookup may write to its options
        OIIO::TextureSystem::Perthread* thread = t->system->get_perthread_info();
        if (!t->system->texture(t->handle, thread, options, fp[0], fp[1], fp[2], fp[3], fp[4],
                                fp[5], t->channels, out))
          return fail(t->system->geterror());
        return 1;
      },
      0);
}

int streamedTexels(const TesseraStreamedTexture* t, int level, int x0, int x1, int y0, int y1,
                   float* out) {
  return guarded(
      [&] {
        OIIO::TextureOpt options = t->options;
        OIIO::TextureSystem::Perthread* thread = t->system->get_perthread_info();
        if (!t->system->get_texels(t->handle, thread, options, level, x0, x1, y0, y1, 0, 1, 0,
                                   t->channels, OIIO::TypeFloat, out))
          return fail(t->system->geterror());
        return 1;
      },
      0);
}

int writeTiledLevels(const char* path, const TesseraImageDesc* desc, int levels,
                     const int32_t* widths, const int32_t* heights,
                     int (*rows)(void* context, int level, int y0, int y1, float* out),
                     void* context) {
  return guarded(
      [&] {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
        if (!out) return fail(OIIO::geterror());
        if (!out->supports("tiles") || !(out->supports("mipmap") || out->supports("multiimage")))
          return fail(std::string(out->format_name()) + " files cannot hold tiled MIP levels");
        // A TIFF texture's levels are its further directories, recognised by "textureformat".
        const bool viaSubimages = !out->supports("mipmap");
        OIIO::ImageSpec spec(desc->width, desc->height, desc->channels, oiioType(desc->format));
        spec.tile_width = spec.tile_height = 64;
        spec.tile_depth = 1;
        spec.attribute("compression", "zip");
        spec.attribute("textureformat", "Plain Texture");
        std::vector<float> band;  // one row of tiles
        for (int level = 0; level < levels; ++level) {
          const int w = widths[level], h = heights[level];
          spec.width = spec.full_width = w;
          spec.height = spec.full_height = h;
          const auto mode = level == 0     ? OIIO::ImageOutput::Create
                            : viaSubimages ? OIIO::ImageOutput::AppendSubimage
                                           : OIIO::ImageOutput::AppendMIPLevel;
          if (!out->open(path, spec, mode)) return fail(out->geterror());
          for (int y0 = 0; y0 < h; y0 += spec.tile_height) {
            const int y1 = std::min(h, y0 + spec.tile_height);
            band.resize(static_cast<std::size_t>(w) * (y1 - y0) * desc->channels);
            if (!rows(context, level, y0, y1, band.data()))
              return fail("the texels could not be read");
            if (!out->write_tiles(0, w, y0, y1, 0, 1, OIIO::TypeDesc::FLOAT, band.data()))
              return fail(out->geterror());
          }
        }
        if (!out->close()) return fail(out->geterror());
        return 1;
      },
      0);
}
}  // namespace tessera_oiio
