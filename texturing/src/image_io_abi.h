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

#define TESSERA_IMAGE_IO_ABI_VERSION 2u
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

// How a streamed texture's lookups treat coordinates outside [0, 1].
enum {
  TESSERA_WRAP_REPEAT = 0,
  TESSERA_WRAP_CLAMP = 1,
  TESSERA_WRAP_MIRROR = 2,
  TESSERA_WRAP_BLACK = 3
};

// What a streamed texture's file holds (subimage 0).
typedef struct TesseraStreamedInfo {
  int32_t width, height, channels;  // level 0; channels as stored (all of them)
  int32_t format;                   // TESSERA_PIXEL_*: the file's pixel type
  int32_t levels;                   // MIP levels stored in the file
} TesseraStreamedInfo;

// A texture cache's counters since it was opened.
typedef struct TesseraCacheStats {
  int64_t memoryBytes;   // tile memory held now
  int64_t bytesRead;     // bytes read from files (decompressed)
  int64_t tilesCreated;  // tiles read (a tile evicted and read again counts twice)
  int64_t tilesPeak;     // most tiles held at once
  int32_t files;         // files opened
} TesseraCacheStats;

typedef struct TesseraImageReader TesseraImageReader;
typedef struct TesseraTextureSystem TesseraTextureSystem;
typedef struct TesseraTextureCache TesseraTextureCache;
typedef struct TesseraStreamedTexture TesseraStreamedTexture;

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

  // Streaming: textures whose tiles are read from their files on demand into a cache of at most
  // maxMemoryBytes (OpenImageIO's TextureSystem with a private ImageCache), evicting the least
  // recently used. Lookups and texel reads may run on any number of threads at once. A cache is
  // closed after all of its textures.
  TesseraTextureCache* (*openTextureCache)(uint64_t maxMemoryBytes);
  void (*closeTextureCache)(TesseraTextureCache* cache);
  void (*textureCacheStats)(const TesseraTextureCache* cache, TesseraCacheStats* out);
  // The file's texture (its header is read now, its pixels only by lookups); wrapU, wrapV:
  // TESSERA_WRAP_*.
  TesseraStreamedTexture* (*openStreamedTexture)(TesseraTextureCache* cache, const char* path,
                                                 int wrapU, int wrapV, TesseraStreamedInfo* out);
  void (*closeStreamedTexture)(TesseraStreamedTexture* texture);
  // The size of MIP level `level` (0 <= level < levels).
  int (*streamedLevelSize)(const TesseraStreamedTexture* texture, int level, int32_t* width,
                           int32_t* height);
  // The filtered value of the file's first min(channels, 4) channels (the rest of out is 0) over
  // the footprint u, v, dudx, dvdx, dudy, dvdy (OpenImageIO's default anisotropic filter).
  int (*streamedLookup)(const TesseraStreamedTexture* texture, const float footprint[6],
                        float out[4]);
  // Texels [x0, x1) x [y0, y1) of MIP level `level` (inside the level), the first
  // min(channels, 4) channels as float, interleaved, into out.
  int (*streamedTexels)(const TesseraStreamedTexture* texture, int level, int x0, int x1, int y0,
                        int y1, float* out);
  // Writes a tiled (64 x 64), MIP-mapped file of `levels` levels, widths[i] x heights[i]
  // (level 0 is desc's size), desc->channels stored as desc->format, for streaming. The pixels
  // come a band of tile rows at a time: rows(context, level, y0, y1, out) writes rows
  // [y0, y1) of the level, widths[level] * desc->channels interleaved floats a row, into out
  // and returns 1 (0 to abandon the file). Fails when the path's format cannot hold tiled MIP
  // levels.
  int (*writeTiledLevels)(const char* path, const TesseraImageDesc* desc, int levels,
                          const int32_t* widths, const int32_t* heights,
                          int (*rows)(void* context, int level, int y0, int y1, float* out),
                          void* context);
} TesseraImageIoTable;

// The entry point's type: the table for abiVersion, or NULL when the module does not have it.
typedef const TesseraImageIoTable* (*TesseraImageIoEntry)(uint32_t abiVersion);

#ifdef __cplusplus
}
#endif
