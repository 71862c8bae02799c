// loadTexture() / loadTextureFromMemory(): read a PNG with the library's own reader
// (png_reader.h) and any other image OpenImageIO can open (through the module of image_io.h),
// from a file or from encoded bytes in memory, including the stored MIP levels of tiled .tx
// files made by maketx / ImageBufAlgo::make_texture.
#include <algorithm>
#include <optional>

#include "exr_header.h"
#include "gif_header.h"
#include "pixel_formats.h"
#include "png_chunks.h"
#include "png_reader.h"
#include "tessera/texturing/image_io.h"
#include "texture_builder.h"
#include "texture_impl.h"

namespace tessera::tex {
namespace {

// The stored type of a file's texels: its own for 8/16-bit, half and float data whose channels
// (the first four) all share it, float for everything else (OpenImageIO converts).
TexelType storedType(const ImageInfo& info) {
  return info.uniformFormat ? detail::texelTypeOf(info.format) : TexelType::Float;
}

// Reads MIP level `miplevel` of subimage 0 (its first `channels` channels) as `type`.
MipLevel readLevel(ImageReader& in, const ImageInfo& info, int miplevel, int channels,
                   TexelType type, const std::string& path) {
  MipLevel level;
  level.width = info.width;
  level.height = info.height;
  detail::resizeLevel(level, static_cast<std::size_t>(info.width) * info.height * channels *
                                 static_cast<std::size_t>(texelTypeBytes(type)));
  std::string error;
  if (!in.readLevel(miplevel, channels, detail::pixelFormatOf(type), level.data.data(), error))
    throw TextureError(path + ": cannot read MIP level " + std::to_string(miplevel) + ": " + error);
  return level;
}

// Reads every level of an opened image; `path` names it in messages.
std::shared_ptr<const Texture> readOpened(ImageReader& in, const std::string& path,
                                          const TextureDesc& desc) {
  ImageInfo info = in.info();
  if (info.depth > 1) throw TextureError(path + ": not a 2D image");
  const int channels = std::min(info.channels, 4);
  if (channels < 1) throw TextureError(path + ": image has no channels");
  // The size from the header, before any pixel is allocated: the limits and desc.maxBytes.
  const TexelType type = storedType(info);
  checkImageSize(info.width, info.height, channels, static_cast<int>(info.pixelBytes), desc, path,
                 type);

  // Level 0, then every stored MIP level that halves the one before (a maketx pyramid): at most
  // half its size, rounded up, on each side, and smaller on one. These fit in the third of the
  // pyramid's memory that checkImageSize() counted.
  std::vector<MipLevel> levels;
  levels.push_back(readLevel(in, info, 0, channels, type, path));
  for (int m = 1; in.seekLevel(m); ++m) {
    info = in.info();
    const MipLevel& previous = levels.back();
    const bool halves = info.width <= std::max(1, (previous.width + 1) / 2) &&
                        info.height <= std::max(1, (previous.height + 1) / 2) &&
                        (info.width < previous.width || info.height < previous.height) &&
                        info.width >= 1 && info.height >= 1;
    if (!halves || std::min(info.channels, 4) != channels) break;
    levels.push_back(readLevel(in, info, m, channels, type, path));
  }
  in.close();
  return detail::buildTexture(std::move(levels), type, channels, desc, path);
}

// A file name whose extension picks OpenImageIO's reader for encoded bytes: from the bytes'
// signature (PNG, JPEG, ...), else the name given for messages.
std::string readerName(const unsigned char* b, std::size_t size, std::string_view name) {
  const auto starts = [&](std::string_view magic) {
    return size >= magic.size() &&
           std::equal(magic.begin(), magic.end(), b,
                      [](char m, unsigned char c) { return static_cast<unsigned char>(m) == c; });
  };
  if (starts("\x89PNG")) return "memory.png";
  if (starts("\xFF\xD8\xFF")) return "memory.jpg";
  if (starts("RIFF") && size >= 12 && std::equal(b + 8, b + 12, "WEBP")) return "memory.webp";
  if (starts("GIF8")) return "memory.gif";
  if (starts("BM")) return "memory.bmp";
  if (starts("\x76\x2F\x31\x01")) return "memory.exr";
  if (starts("#?")) return "memory.hdr";
  return std::string(name);
}

// An opened file through the OpenImageIO module (after the header checks).
std::shared_ptr<const Texture> readFileWithImageIo(const std::string& path,
                                                   const TextureDesc& desc) {
  std::string error;
  const std::unique_ptr<ImageReader> in = ImageReader::openFile(path, error);
  if (!in) throw TextureError(path + ": cannot open image: " + error);
  return readOpened(*in, path, desc);
}

// Encoded bytes through the OpenImageIO module (after the header checks).
std::shared_ptr<const Texture> readMemoryWithImageIo(const unsigned char* b, std::size_t size,
                                                     const std::string& name,
                                                     const TextureDesc& desc) {
  // The reader sees the bytes through a proxy; they are neither copied nor written to disk.
  std::string error;
  const std::unique_ptr<ImageReader> in =
      ImageReader::openMemory(b, size, readerName(b, size, name), error);
  if (!in) throw TextureError(name + ": cannot decode image: " + error);
  return readOpened(*in, name, desc);
}

std::shared_ptr<const Texture> fromPng(detail::PngLevel png, const TextureDesc& desc,
                                       const std::string& name) {
  std::vector<MipLevel> levels;
  levels.push_back(std::move(png.level));
  return detail::buildTexture(std::move(levels), png.type, png.channels, desc, name);
}

// A file: the header checks, then the PNG reader (when `pngReader`; it leaves other formats and
// translucent PNGs alone) or else the OpenImageIO module.
std::shared_ptr<const Texture> loadFile(const std::string& path, const TextureDesc& desc,
                                        bool pngReader) {
  detail::checkPngFileChunks(path);
  if (pngReader) {
    if (std::optional<detail::PngLevel> png = detail::readPngFile(path, desc))
      return fromPng(std::move(*png), desc, path);
  }
  detail::checkExrFileHeader(path);
  detail::checkGifFileHeader(path, desc);
  return readFileWithImageIo(path, desc);
}

// The same for encoded bytes in memory.
std::shared_ptr<const Texture> loadMemory(const void* bytes, std::size_t size,
                                          const std::string& name, const TextureDesc& desc,
                                          bool pngReader) {
  if (bytes == nullptr || size == 0) throw TextureError(name + ": image has no bytes");
  const auto* b = static_cast<const unsigned char*>(bytes);
  detail::checkPngChunks(b, size, name);
  if (pngReader) {
    if (std::optional<detail::PngLevel> png = detail::readPngMemory(b, size, desc, name))
      return fromPng(std::move(*png), desc, name);
  }
  detail::checkExrHeader(b, size, name);
  detail::checkGifHeader(b, size, name, desc);
  return readMemoryWithImageIo(b, size, name, desc);
}

}  // namespace

std::shared_ptr<const Texture> loadTexture(const std::string& path, const TextureDesc& desc) {
  return loadFile(path, desc, /*pngReader=*/true);
}

std::shared_ptr<const Texture> loadTextureFromMemory(const void* bytes, std::size_t size,
                                                     std::string_view nameForMessages,
                                                     const TextureDesc& desc) {
  return loadMemory(bytes, size, std::string(nameForMessages), desc, /*pngReader=*/true);
}

namespace detail {

std::shared_ptr<const Texture> loadTextureWithImageIo(const std::string& path,
                                                      const TextureDesc& desc) {
  return loadFile(path, desc, /*pngReader=*/false);
}

std::shared_ptr<const Texture> loadTextureFromMemoryWithImageIo(const void* bytes, std::size_t size,
                                                                const std::string& name,
                                                                const TextureDesc& desc) {
  return loadMemory(bytes, size, name, desc, /*pngReader=*/false);
}

}  // namespace detail

}  // namespace tessera::tex
