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

#include "oiio_module_common.h"

using namespace tessera_oiio;

struct TesseraImageReader {
  // Declared before the input, so that it outlives it.
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
  std::unique_ptr<OIIO::ImageInput> input;
  std::string attribute;  // the last stringAttribute() result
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
