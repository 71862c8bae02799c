// Internal to libtessera_oiio.so: what its two sources share — the calling thread's last error,
// the exception guard every entry runs in, the pixel-type mapping — and the streaming entries
// (oiio_streaming.cpp) that the table in oiio_module.cpp lists.
#pragma once

#include <OpenImageIO/typedesc.h>

#include <cstdint>
#include <exception>
#include <string>

#include "image_io_abi.h"

namespace tessera_oiio {
namespace OIIO = OIIO_NAMESPACE;

inline thread_local std::string lastErrorMessage;

inline int fail(const std::string& message) {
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

inline OIIO::TypeDesc oiioType(int format) {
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

inline int pixelType(const OIIO::TypeDesc& type) {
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

// Streaming (oiio_streaming.cpp): the entries of image_io_abi.h's streaming block.
TesseraTextureCache* openTextureCache(uint64_t maxMemoryBytes);
void closeTextureCache(TesseraTextureCache* cache);
void textureCacheStats(const TesseraTextureCache* cache, TesseraCacheStats* out);
TesseraStreamedTexture* openStreamedTexture(TesseraTextureCache* cache, const char* path, int wrapU,
                                            int wrapV, TesseraStreamedInfo* out);
void closeStreamedTexture(TesseraStreamedTexture* texture);
int streamedLevelSize(const TesseraStreamedTexture* texture, int level, int32_t* width,
                      int32_t* height);
int streamedLookup(const TesseraStreamedTexture* texture, const float footprint[6], float out[4]);
int streamedTexels(const TesseraStreamedTexture* texture, int level, int x0, int x1, int y0, int y1,
                   float* out);
int writeTiledLevels(const char* path, const TesseraImageDesc* desc, int levels,
                     const int32_t* widths, const int32_t* heights,
                     int (*rows)(void* context, int level, int y0, int y1, float* out),
                     void* context);

}  // namespace tessera_oiio
