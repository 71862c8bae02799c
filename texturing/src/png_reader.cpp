// readPngFile / readPngMemory: libpng's progressive reader set up with the same transformations
// as OpenImageIO's PNG reader (png_set_expand, png_set_swap on little-endian machines), its rows
// pointed straight into level 0. libpng reports errors by longjmp to the setjmp of the function
// that called it; those functions hold no C++ object, so nothing is skipped over.
#include "png_reader.h"

#include <png.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "png_chunks.h"
#include "texture_impl.h"

namespace tessera::tex::detail {
namespace {

// Where libpng's reads come from: an open file, or bytes in memory (read from `offset`).
struct Source {
  std::FILE* file = nullptr;
  const unsigned char* bytes = nullptr;
  std::size_t size = 0, offset = 0;
};

// libpng's state for one image, and the message of its last error.
struct Decoder {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;
  Decoder() = default;
  ~Decoder() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
  }
};

// The image's shape after the transformations.
struct Header {
  png_uint_32 width = 0, height = 0;
  int bitDepth = 0, channels = 0;
  std::size_t rowBytes = 0;
};

void onError(png_structp png, png_const_charp message) {
  auto* decoder = static_cast<Decoder*>(png_get_error_ptr(png));
  std::snprintf(decoder->message, sizeof decoder->message, "%s",
                message != nullptr ? message : "libpng error");
  png_longjmp(png, 1);
}

// Warnings (a damaged ancillary chunk, which libpng then ignores) are not errors; libpng's
// default would print them.
void onWarning(png_structp, png_const_charp) {}

void readBytes(png_structp png, png_bytep out, png_size_t length) {
  auto* source = static_cast<Source*>(png_get_io_ptr(png));
  if (source->file != nullptr) {
    if (std::fread(out, 1, length, source->file) != length)
      png_error(png, "the file ends inside the image (truncated PNG)");
    return;
  }
  if (length > source->size - source->offset)
    png_error(png, "the data ends inside the image (truncated PNG)");
  std::memcpy(out, source->bytes + source->offset, length);
  source->offset += length;
}

// Reads the chunks before the image data and sets the transformations; false on a libpng error.
bool readHeader(Decoder& d, Header& header) {
  if (setjmp(png_jmpbuf(d.png))) return false;
  png_read_info(d.png, d.info);
  // 1-, 2- and 4-bit samples to 8 bits, palette to RGB, tRNS to an alpha channel.
  png_set_expand(d.png);
  // PNG stores 16-bit samples big-endian; the texel is the machine's uint16.
  if constexpr (std::endian::native == std::endian::little) png_set_swap(d.png);
  png_set_interlace_handling(d.png);  // Adam7 images come out whole
  png_read_update_info(d.png, d.info);
  header.width = png_get_image_width(d.png, d.info);
  header.height = png_get_image_height(d.png, d.info);
  header.bitDepth = png_get_bit_depth(d.png, d.info);
  header.channels = png_get_channels(d.png, d.info);
  header.rowBytes = png_get_rowbytes(d.png, d.info);
  return true;
}

// Decodes every row (every pass of an interlaced image) into `rows`; false on a libpng error.
bool readRows(Decoder& d, png_bytepp rows) {
  if (setjmp(png_jmpbuf(d.png))) return false;
  png_read_image(d.png, rows);
  return true;
}

[[noreturn]] void fail(const std::string& name, const Decoder& d) {
  throw TextureError(name + ": cannot read PNG: " + d.message);
}

// Whether some alpha sample (the last of 2 or 4 channels) is below its maximum.
template <class T>
bool translucent(const std::byte* data, std::size_t pixels, int channels) {
  constexpr T opaque = T(~T(0));
  for (std::size_t i = 0; i < pixels; ++i) {
    T alpha;
    std::memcpy(&alpha, data + (i * channels + channels - 1) * sizeof(T), sizeof(T));
    if (alpha != opaque) return true;
  }
  return false;
}

std::optional<PngLevel> decode(Source& source, const TextureDesc& desc, const std::string& name) {
  Decoder d;
  d.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d, onError, onWarning);
  if (d.png == nullptr) throw std::bad_alloc();
  d.info = png_create_info_struct(d.png);
  if (d.info == nullptr) throw std::bad_alloc();
  png_set_read_fn(d.png, &source, readBytes);
  png_set_sig_bytes(d.png, kPngSignatureBytes);  // the caller has checked (and skipped) them

  Header h;
  if (!readHeader(d, h)) fail(name, d);
  const bool wide = h.bitDepth == 16;
  PngLevel out;
  out.type = wide ? TexelType::Uint16 : TexelType::Uint8;
  out.channels = h.channels;
  const int sampleBytes = wide ? 2 : 1;
  if (h.channels < 1 || h.channels > 4 || (h.bitDepth != 8 && !wide))
    throw TextureError(name + ": cannot read PNG: unexpected layout after expansion");
  // The size from the header, before any pixel is allocated: the limits and desc.maxBytes.
  checkImageSize(h.width, h.height, h.channels, h.channels * sampleBytes, desc, name, out.type);
  const std::size_t rowBytes = std::size_t{h.width} * h.channels * sampleBytes;
  if (h.rowBytes != rowBytes)
    throw TextureError(name + ": cannot read PNG: rows of " + std::to_string(h.rowBytes) +
                       " bytes, expected " + std::to_string(rowBytes));

  out.level.width = static_cast<int>(h.width);
  out.level.height = static_cast<int>(h.height);
  resizeLevel(out.level, rowBytes * h.height);
  std::vector<png_bytep> rows(h.height);
  auto* base = reinterpret_cast<png_bytep>(out.level.data.data());
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = base + std::size_t{y} * rowBytes;
  if (!readRows(d, rows.data())) fail(name, d);

  const std::size_t pixels = std::size_t{h.width} * h.height;
  if (h.channels == 2 || h.channels == 4) {
    const bool premultiplied =
        wide ? translucent<std::uint16_t>(out.level.data.data(), pixels, h.channels)
             : translucent<std::uint8_t>(out.level.data.data(), pixels, h.channels);
    if (premultiplied) return std::nullopt;
  }
  return out;
}

}  // namespace

std::optional<PngLevel> readPngFile(const std::string& path, const TextureDesc& desc) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) return std::nullopt;
  unsigned char signature[kPngSignatureBytes];
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      !hasPngSignature(signature, sizeof signature))
    return std::nullopt;
  Source source;
  source.file = file.get();
  return decode(source, desc, path);
}

std::optional<PngLevel> readPngMemory(const unsigned char* bytes, std::size_t size,
                                      const TextureDesc& desc, const std::string& name) {
  if (!hasPngSignature(bytes, size)) return std::nullopt;
  Source source;
  source.bytes = bytes;
  source.size = size;
  source.offset = kPngSignatureBytes;
  return decode(source, desc, name);
}

}  // namespace tessera::tex::detail
