// The three names of a pixel type and the one-to-one maps between them: the module ABI's
// TESSERA_PIXEL_* code (image_io_abi.h), image_io.h's PixelFormat (what a file holds) and
// texture.h's TexelType (how a texture stores it). Pure, inline, thread-safe.
#pragma once

#include "image_io_abi.h"
#include "tessera/texturing/image_io.h"
#include "tessera/texturing/texture.h"

namespace tessera::tex::detail {

// PixelFormat::Other has no code of its own: OpenImageIO converts it to float.
inline int modulePixelFormat(PixelFormat format) {
  switch (format) {
    case PixelFormat::Uint8:
      return TESSERA_PIXEL_UINT8;
    case PixelFormat::Uint16:
      return TESSERA_PIXEL_UINT16;
    case PixelFormat::Half:
      return TESSERA_PIXEL_HALF;
    case PixelFormat::Float:
    case PixelFormat::Other:
      break;
  }
  return TESSERA_PIXEL_FLOAT;
}

inline PixelFormat pixelFormatOfModule(int code) {
  switch (code) {
    case TESSERA_PIXEL_UINT8:
      return PixelFormat::Uint8;
    case TESSERA_PIXEL_UINT16:
      return PixelFormat::Uint16;
    case TESSERA_PIXEL_HALF:
      return PixelFormat::Half;
    case TESSERA_PIXEL_FLOAT:
      return PixelFormat::Float;
    default:
      return PixelFormat::Other;
  }
}

inline PixelFormat pixelFormatOf(TexelType type) {
  switch (type) {
    case TexelType::Uint8:
      return PixelFormat::Uint8;
    case TexelType::Uint16:
      return PixelFormat::Uint16;
    case TexelType::Half:
      return PixelFormat::Half;
    case TexelType::Float:
      break;
  }
  return PixelFormat::Float;
}

// A file's format as a texture stores it: its own type, float for any other format.
inline TexelType texelTypeOf(PixelFormat format) {
  switch (format) {
    case PixelFormat::Uint8:
      return TexelType::Uint8;
    case PixelFormat::Uint16:
      return TexelType::Uint16;
    case PixelFormat::Half:
      return TexelType::Half;
    case PixelFormat::Float:
    case PixelFormat::Other:
      break;
  }
  return TexelType::Float;
}

}  // namespace tessera::tex::detail
