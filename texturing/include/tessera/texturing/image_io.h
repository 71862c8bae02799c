// Image files through the texturing library's OpenImageIO module: reading an image's header and
// pixels (from a file or encoded bytes in memory) and writing images (PNG, EXR, ...), in plain
// data. loadTexture() and the weight maps use it; so may a program that wants to read or write
// images the way the library does.
//
// The module (libtessera_oiio.so) is opened on the first call that needs it, once per process:
// a program that reads and writes no image through here never loads OpenImageIO. It is looked
// for at $TESSERA_OIIO_MODULE when that is set (only there), else next to the program or shared
// library that contains the texturing library and in ../lib from it, then by the dynamic
// loader's search (RUNPATH, LD_LIBRARY_PATH, the system's directories) and in the install
// prefix's library directory. When it cannot be opened every call throws ImageIoModuleError
// naming each path tried and the loader's reason.
//
// Thread-safety: every function may be called from any thread; the first calls wait for one
// load. One ImageReader is used by one thread at a time. Allocation: a reader holds the
// decoder's state until destroyed; readLevel() writes into the caller's buffer.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace tessera::tex {

// The OpenImageIO module could not be loaded: the installation is broken, not the input.
struct ImageIoModuleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How pixels are stored or asked for. Other: any stored type not listed (never asked for).
enum class PixelFormat { Uint8, Uint16, Half, Float, Other };

// The header of one MIP level of an image (subimage 0).
struct ImageInfo {
  int width = 0, height = 0, depth = 1, channels = 0;
  PixelFormat format = PixelFormat::Other;
  bool uniformFormat = true;   // its first min(channels, 4) channels are all stored as `format`
  std::size_t pixelBytes = 0;  // bytes of one pixel of all channels, as stored
};

// An opened image, positioned at subimage 0, MIP level 0. The opening functions return null and
// set `error` (the decoder's message) when the image cannot be opened.
class ImageReader {
 public:
  // unassociatedAlpha: alpha is data, never (un)premultiplied.
  static std::unique_ptr<ImageReader> openFile(const std::string& path, std::string& error,
                                               bool unassociatedAlpha = false);
  // Encoded bytes, read in place (they must outlive the reader); formatName's extension picks
  // the decoder ("memory.png").
  static std::unique_ptr<ImageReader> openMemory(const void* bytes, std::size_t size,
                                                 const std::string& formatName, std::string& error);
  ~ImageReader();
  ImageReader(const ImageReader&) = delete;
  ImageReader& operator=(const ImageReader&) = delete;

  ImageInfo info() const;                                      // of the current MIP level
  bool seekLevel(int miplevel);                                // false: no such level
  int channelIndex(const std::string& name) const;             // -1: no such channel
  std::string stringAttribute(const std::string& name) const;  // "" when absent
  int intAttribute(const std::string& name, int fallback) const;
  // The first `channels` channels of MIP level `miplevel` as `format` (not Other) into `pixels`
  // (width * height * channels values of that level); false and `error` set on failure.
  bool readLevel(int miplevel, int channels, PixelFormat format, void* pixels, std::string& error);
  // Releases the decoder and its buffers now; nothing may be called afterwards.
  void close();

 private:
  struct Handle;
  explicit ImageReader(Handle* handle) : handle_(handle) {}
  Handle* handle_;
};

// A metadata entry written with an image (a PNG text chunk, an EXR attribute, ...).
struct ImageAttribute {
  std::string name;
  std::variant<int, std::string> value;
};

// An image to write: width x height pixels of `channels` interleaved values of `format`.
struct ImageLayout {
  int width = 0, height = 0, channels = 0;
  PixelFormat format = PixelFormat::Uint8;
  std::vector<std::string> channelNames;  // empty: the format's defaults
  std::vector<ImageAttribute> attributes;
};

// Whether `path`'s extension names an image format that can be written.
bool hasImageWriter(const std::string& path);

enum class EncodeResult { Ok, NoWriter, NoMemoryWriter, Failed };
// The image encoded in memory in the format of `path`'s extension (`error` set when Failed).
EncodeResult encodeImage(const std::string& path, const ImageLayout& layout, const void* pixels,
                         std::vector<unsigned char>& bytes, std::string& error);

// Writes the image to `path` directly; false and `error` set on failure.
bool writeImageFile(const std::string& path, const ImageLayout& layout, const void* pixels,
                    std::string& error);

// OpenImageIO's version string, loading the module (throws ImageIoModuleError).
std::string imageIoLibraryVersion();

}  // namespace tessera::tex
