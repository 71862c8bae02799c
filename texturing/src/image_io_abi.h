// The C interface between the texturing library and its OpenImageIO module
// (libtessera_oiio.so, src/oiio_module.cpp), which the library opens with dlopen on the first
// image it reads or writes: programs that touch no image file never load OpenImageIO and the
// few hundred shared libraries it needs.
//
// Only plain C data crosses the boundary: no C++ class, no exception. The module's entry point
// TESSERA_IMAGE_IO_ENTRY returns a table of function pointers for the ABI version asked for (or
// NULL); a caller compares abiVersion and tableSize before using it.
//
// Errors: a function that fails returns 0 (or NULL) and leaves the reason in lastError(), a
// string owned by the module and local to the calling thread, valid until that thread's next
// call into the module. Thread-safety: every function may be called from any thread; one reader
// or texture system is used by one thread at a time. Allocation: readers, texture systems and
// encoded bytes are allocated by the module and released only by its matching close/free
// function.
#pragma once

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TESSERA_IMAGE_IO_ABI_VERSION 1u
#define TESSERA_IMAGE_IO_ENTRY "tessera_image_io_table"

// Pixel types: how pixels are stored in a file or asked for. OTHER: any type not listed
// (int32, double, ...), only ever reported, never asked for.
enum {
  TESSERA_PIXEL_UINT8 = 0,
  TESSERA_PIXEL_UINT16 = 1,
  TESSERA_PIXEL_HALF = 2,
  TESSERA_PIXEL_FLOAT = 3,
  TESSERA_PIXEL_OTHER = 4
};

// The header of one MIP level of subimage 0 of an opened image.
typedef struct TesseraImageSpec {
  int32_t width, height, depth, channels;
  int32_t format;         // TESSERA_PIXEL_*: the image's pixel type
  int32_t uniformFormat;  // 1: its first min(channels, 4) channels are all stored as `format`
  uint64_t pixelBytes;    // bytes of one pixel of all channels, as stored
} TesseraImageSpec;

// A metadata entry written with an image: a string when stringValue is not NULL, else an int.
typedef struct TesseraAttribute {
  const char* name;
  const char* stringValue;
  int32_t intValue;
} TesseraAttribute;

// An image to write: width x height pixels of `channels` interleaved values of `format`.
typedef struct TesseraImageDesc {
  int32_t width, height, channels, format;
  const char* const* channelNames;  // NULL (the format's defaults) or `channels` names
  const TesseraAttribute* attributes;
  int32_t attributeCount;
} TesseraImageDesc;

// Encoded bytes allocated by the module; released with freeBytes().
typedef struct TesseraBytes {
  unsigned char* data;
  size_t size;
} TesseraBytes;

// encode()'s results.
enum {
  TESSERA_ENCODE_OK = 1,
  TESSERA_ENCODE_FAILED = 0,     // lastError() says why
  TESSERA_ENCODE_NO_WRITER = 2,  // no writer for the path's extension
  TESSERA_ENCODE_NO_MEMORY = 3   // the writer cannot write to memory
};

typedef struct TesseraImageReader TesseraImageReader;
typedef struct TesseraTextureSystem TesseraTextureSystem;

typedef struct TesseraImageIoTable {
  uint32_t abiVersion;  // TESSERA_IMAGE_IO_ABI_VERSION the module was built with
  uint32_t tableSize;   // sizeof(TesseraImageIoTable) the module was built with
  const char* (*lastError)(void);
  const char* (*libraryVersion)(void);  // OpenImageIO's version, e.g. "2.4.7"

  // Reading. openFile: a file (unassociatedAlpha: never (un)premultiply its alpha);
  // openMemory: encoded bytes, read in place (they must outlive the reader), the reader chosen by
  // formatName's extension. Both open subimage 0, MIP level 0.
  TesseraImageReader* (*openFile)(const char* path, int unassociatedAlpha);
  TesseraImageReader* (*openMemory)(const void* bytes, size_t size, const char* formatName);
  void (*closeReader)(TesseraImageReader* reader);
  void (*spec)(const TesseraImageReader* reader, TesseraImageSpec* out);  // the current level
  int (*seekLevel)(TesseraImageReader* reader, int miplevel);  // 0: there is no such level
  int (*channelIndex)(const TesseraImageReader* reader, const char* name);  // -1: none
  // A metadata string ("" when absent), valid until the reader's next call.
  const char* (*stringAttribute)(TesseraImageReader* reader, const char* name);
  int (*intAttribute)(const TesseraImageReader* reader, const char* name, int fallback);
  // The first `channels` channels of MIP level `miplevel`, converted to `format`, into pixels
  // (width * height * channels values of that level).
  int (*readLevel)(TesseraImageReader* reader, int miplevel, int channels, int format,
                   void* pixels);

  // Writing. hasWriter: 1 when the path's extension names a format that can be written.
  int (*hasWriter)(const char* path);
  // The image encoded in memory in the format of path's extension: TESSERA_ENCODE_*.
  int (*encode)(const char* path, const TesseraImageDesc* desc, const void* pixels,
                TesseraBytes* out);
  void (*freeBytes)(TesseraBytes* bytes);
  int (*writeFile)(const char* path, const TesseraImageDesc* desc, const void* pixels);

  // OpenImageIO's TextureSystem, for comparisons. writeTiledTexture: a tiled (64 x 64),
  // MIP-mapped 8-bit texture file with box-filtered levels, from interleaved float pixels.
  int (*writeTiledTexture)(const char* path, int width, int height, int channels,
                           const float* pixels);
  // A private texture system with the file open, periodic wrap, the whole pyramid cached,
  // looked up from the creating thread only.
  TesseraTextureSystem* (*openTextureSystem)(const char* path);
  // RGB of the default (anisotropic) lookup; footprint = u, v, dudx, dvdx, dudy, dvdy.
  void (*textureLookup)(TesseraTextureSystem* system, const float footprint[6], float rgb[3]);
  void (*closeTextureSystem)(TesseraTextureSystem* system);
} TesseraImageIoTable;

// The entry point's type: the table for abiVersion, or NULL when the module does not have it.
typedef const TesseraImageIoTable* (*TesseraImageIoEntry)(uint32_t abiVersion);

#ifdef __cplusplus
}
#endif
