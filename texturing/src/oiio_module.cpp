// libtessera_oiio.so: the texturing library's image reading and writing through OpenImageIO,
// behind the C table of image_io_abi.h. Every entry catches every exception: only return codes
// and the thread's last error message cross back.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "image_io_abi.h"

namespace {

namespace OIIO = OIIO_NAMESPACE;

thread_local std::string lastErrorMessage;

int fail(const std::string& message) {
  lastErrorMessage = message;
  return 0;
}

// Runs `body`, turning any exception into a failure with its message.
template <class Body>
auto guarded(Body body, decltype(body()) failed) noexcept -> decltype(body()) {
  try {
    return body();
  } catch (const std::exception& e) {
    lastErrorMessage = e.what();
  } catch (...) {
    lastErrorMessage = "unknown exception in the OpenImageIO module";
  }
  return failed;
}

OIIO::TypeDesc oiioType(int format) {
  switch (format) {
    case TESSERA_PIXEL_UINT8:
      return OIIO::TypeDesc::UINT8;
    case TESSERA_PIXEL_UINT16:
      return OIIO::TypeDesc::UINT16;
    case TESSERA_PIXEL_HALF:
      return OIIO::TypeDesc::HALF;
    default:
      return OIIO::TypeDesc::FLOAT;
  }
}

int pixelType(const OIIO::TypeDesc& type) {
  switch (type.basetype) {
    case OIIO::TypeDesc::UINT8:
      return TESSERA_PIXEL_UINT8;
    case OIIO::TypeDesc::UINT16:
      return TESSERA_PIXEL_UINT16;
    case OIIO::TypeDesc::HALF:
      return TESSERA_PIXEL_HALF;
    case OIIO::TypeDesc::FLOAT:
      return TESSERA_PIXEL_FLOAT;
    default:
      return TESSERA_PIXEL_OTHER;
  }
}

}  // namespace

struct TesseraImageReader {
  // Declared before the input, so that it outlives it.
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
  std::unique_ptr<OIIO::ImageInput> input;
  std::string attribute;  // the last stringAttribute() result
};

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

struct TesseraTextureSystem {
  std::shared_ptr<OIIO::TextureSystem> system;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
  OIIO::TextureSystem::Perthread* thread = nullptr;
  OIIO::TextureOpt options;
};

namespace {

const char* lastError() {
  return lastErrorMessage.c_str();
}

const char* libraryVersion() {
  return OIIO_VERSION_STRING;
}

TesseraImageReader* openFile(const char* path, int unassociatedAlpha) {
  return guarded(
      [&]() -> TesseraImageReader* {
        auto reader = std::make_unique<TesseraImageReader>();
        OIIO::ImageSpec config;
        if (unassociatedAlpha) config.attribute("oiio:UnassociatedAlpha", 1);
        reader->input = OIIO::ImageInput::open(path, unassociatedAlpha ? &config : nullptr);
        if (!reader->input) {
          fail(OIIO::geterror());
          return nullptr;
        }
        return reader.release();
      },
      nullptr);
}

TesseraImageReader* openMemory(const void* bytes, size_t size, const char* formatName) {
  return guarded(
      [&]() -> TesseraImageReader* {
        auto reader = std::make_unique<TesseraImageReader>();
        reader->memory = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes, size);
        reader->input = OIIO::ImageInput::open(formatName, nullptr, reader->memory.get());
        if (!reader->input) {
          fail(OIIO::geterror());
          return nullptr;
        }
        return reader.release();
      },
      nullptr);
}

void closeReader(TesseraImageReader* reader) {
  guarded(
      [&] {
        if (reader && reader->input) reader->input->close();
        delete reader;
        return 0;
      },
      0);
}

void spec(const TesseraImageReader* reader, TesseraImageSpec* out) {
  const OIIO::ImageSpec& s = reader->input->spec();
  out->width = s.width;
  out->height = s.height;
  out->depth = s.depth;
  out->channels = s.nchannels;
  out->format = pixelType(s.format);
  out->uniformFormat = 1;
  for (int c = 0; c < std::min(s.nchannels, 4); ++c)
    if (s.channelformat(c) != s.format) out->uniformFormat = 0;
  out->pixelBytes = s.pixel_bytes();
}

int seekLevel(TesseraImageReader* reader, int miplevel) {
  return guarded([&] { return reader->input->seek_subimage(0, miplevel) ? 1 : 0; }, 0);
}

int channelIndex(const TesseraImageReader* reader, const char* name) {
  return guarded([&] { return reader->input->spec().channelindex(name); }, -1);
}

const char* stringAttribute(TesseraImageReader* reader, const char* name) {
  return guarded(
      [&] {
        reader->attribute = reader->input->spec().get_string_attribute(name);
        return reader->attribute.c_str();
      },
      "");
}

int intAttribute(const TesseraImageReader* reader, const char* name, int fallback) {
  return guarded([&] { return reader->input->spec().get_int_attribute(name, fallback); }, fallback);
}

int readLevel(TesseraImageReader* reader, int miplevel, int channels, int format, void* pixels) {
  return guarded(
      [&] {
        if (!reader->input->read_image(0, miplevel, 0, channels, oiioType(format), pixels))
          return fail(reader->input->geterror());
        return 1;
      },
      0);
}

OIIO::ImageSpec specOf(const TesseraImageDesc& desc) {
  OIIO::ImageSpec spec(desc.width, desc.height, desc.channels, oiioType(desc.format));
  if (desc.channelNames)
    spec.channelnames.assign(desc.channelNames, desc.channelNames + desc.channels);
  for (int i = 0; i < desc.attributeCount; ++i) {
    const TesseraAttribute& a = desc.attributes[i];
    if (a.stringValue) {
      spec.attribute(a.name, a.stringValue);
    } else {
      spec.attribute(a.name, a.intValue);
    }
  }
  return spec;
}

int hasWriter(const char* path) {
  return guarded([&] { return OIIO::ImageOutput::create(path) ? 1 : 0; }, 0);
}

int encode(const char* path, const TesseraImageDesc* desc, const void* pixels, TesseraBytes* out) {
  return guarded(
      [&] {
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput memory(bytes);
        auto output = OIIO::ImageOutput::create(path, &memory);
        if (!output) return static_cast<int>(TESSERA_ENCODE_NO_WRITER);
        if (!output->supports("ioproxy")) return static_cast<int>(TESSERA_ENCODE_NO_MEMORY);
        if (!output->open(path, specOf(*desc)) ||
            !output->write_image(oiioType(desc->format), pixels) || !output->close())
          return fail(output->geterror());
        out->size = bytes.size();
        out->data = static_cast<unsigned char*>(std::malloc(bytes.empty() ? 1 : bytes.size()));
        if (!out->data) return fail("out of memory for the encoded image");
        std::memcpy(out->data, bytes.data(), bytes.size());
        return static_cast<int>(TESSERA_ENCODE_OK);
      },
      static_cast<int>(TESSERA_ENCODE_FAILED));
}

void freeBytes(TesseraBytes* bytes) {
  std::free(bytes->data);
  bytes->data = nullptr;
  bytes->size = 0;
}

int writeFile(const char* path, const TesseraImageDesc* desc, const void* pixels) {
  return guarded(
      [&] {
        auto output = OIIO::ImageOutput::create(path);
        if (!output || !output->open(path, specOf(*desc)) ||
            !output->write_image(oiioType(desc->format), pixels) || !output->close())
          return fail(output ? output->geterror() : OIIO::geterror());
        return 1;
      },
      0);
}

int writeTiledTexture(const char* path, int width, int height, int channels, const float* pixels) {
  return guarded(
      [&] {
        OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
        OIIO::ImageBuf source(spec);
        source.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels);
        OIIO::ImageSpec config;
        config.attribute("maketx:filtername", "box");
        config.tile_width = config.tile_height = 64;
        if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, source, path,
                                              config))
          return fail(OIIO::geterror());
        return 1;
      },
      0);
}

TesseraTextureSystem* openTextureSystem(const char* path) {
  return guarded(
      [&]() -> TesseraTextureSystem* {
        auto state = std::make_unique<TesseraTextureSystem>();
        OIIO::TextureSystem* ts = OIIO::TextureSystem::create(/*shared=*/false);
        state->system.reset(ts, [](OIIO::TextureSystem* p) { OIIO::TextureSystem::destroy(p); });
        ts->attribute("max_memory_MB", 1024.0f);  // the whole pyramid stays cached (warm caches)
        state->handle = ts->get_texture_handle(OIIO::ustring(path));
        if (state->handle == nullptr || !ts->good(state->handle)) {
          fail(ts->geterror());
          return nullptr;
        }
        state->thread = ts->get_perthread_info();
        // Default TextureOpt: MipModeDefault (anisotropic), InterpSmartBicubic, width 1, no blur.
        state->options.swrap = OIIO::TextureOpt::WrapPeriodic;
        state->options.twrap = OIIO::TextureOpt::WrapPeriodic;
        return state.release();
      },
      nullptr);
}

void textureLookup(TesseraTextureSystem* s, const float fp[6], float rgb[3]) {
  rgb[0] = rgb[1] = rgb[2] = 0.0f;
  s->system->texture(s->handle, s->thread, s->options, fp[0], fp[1], fp[2], fp[3], fp[4], fp[5], 3,
                     rgb);
}

void closeTextureSystem(TesseraTextureSystem* system) {
  guarded(
      [&] {
        delete system;
        return 0;
      },
      0);
}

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
        *out = TesseraStreamedInfo{
            spec.width, spec.height,     spec.nchannels,  pixelType(spec.format),
            levels,     spec.tile_width, spec.tile_height};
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

constexpr TesseraImageIoTable kTable = {
    TESSERA_IMAGE_IO_ABI_VERSION,
    sizeof(TesseraImageIoTable),
    lastError,
    libraryVersion,
    openFile,
    openMemory,
    closeReader,
    spec,
    seekLevel,
    channelIndex,
    stringAttribute,
    intAttribute,
    readLevel,
    hasWriter,
    encode,
    freeBytes,
    writeFile,
    writeTiledTexture,
    openTextureSystem,
    textureLookup,
    closeTextureSystem,
    openTextureCache,
    closeTextureCache,
    textureCacheStats,
    openStreamedTexture,
    closeStreamedTexture,
    streamedLevelSize,
    streamedLookup,
    streamedTexels,
    writeTiledLevels,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const TesseraImageIoTable* tessera_image_io_table(
    uint32_t abiVersion) {
  return abiVersion == TESSERA_IMAGE_IO_ABI_VERSION ? &kTable : nullptr;
}
