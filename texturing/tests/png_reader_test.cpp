// The library's PNG reader (libpng, src/png_reader.cpp) against the OpenImageIO path it
// replaces: a generated set of small PNGs (gray, gray + alpha, RGB, RGBA, palette with and
// without tRNS, 1-16 bits, Adam7, sRGB and gAMA chunks, odd sizes) gives bit-identical textures
// (every MIP level, both colour spaces) from files and from bytes in memory; images with
// translucent alpha are left to OpenImageIO; corrupt and truncated PNGs give a TextureError
// naming the file.
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <random>
#include <vector>

#include "png_reader.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

using testing::TempDir;

// One generated image: its IHDR fields and what its ancillary chunks say.
struct PngCase {
  const char* name;
  int colorType, bitDepth, width, height;
  bool interlaced = false;
  enum Trns { None, Opaque, Translucent } trns = None;  // tRNS chunk (gray, RGB, palette)
  enum Alpha { NoAlpha, OpaqueAlpha, TranslucentAlpha } alpha = NoAlpha;
  enum Chunk { NoChunk, Srgb, Gamma22, Gamma1 } chunk = NoChunk;
  // Whether the library's reader decodes it (else it is left to OpenImageIO).
  bool decodedHere() const { return trns != Translucent && alpha != TranslucentAlpha; }
};

int samplesPerPixel(int colorType) {
  switch (colorType) {
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return 2;
    case PNG_COLOR_TYPE_RGB:
      return 3;
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return 4;
    default:
      return 1;  // gray, palette index
  }
}

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

// The samples of one image (seeded): the key colour of a tRNS chunk is 0 (its maximum never
// occurs in the data, so an "opaque" tRNS names a colour the image does not have).
std::vector<unsigned> samples(const PngCase& c, int paletteSize, std::mt19937& rng) {
  const int n = samplesPerPixel(c.colorType);
  const unsigned max = (1u << c.bitDepth) - 1;
  std::vector<unsigned> s(std::size_t(c.width) * c.height * n);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool alpha = (n == 2 || n == 4) && i % n == std::size_t(n - 1);
    if (c.colorType == PNG_COLOR_TYPE_PALETTE) {
      s[i] = rng() % paletteSize;
    } else if (alpha) {
      s[i] = c.alpha == PngCase::TranslucentAlpha ? rng() % (max + 1) : max;
    } else {
      s[i] = c.trns == PngCase::Opaque ? 1 + rng() % max : rng() % (max + 1);
    }
  }
  // A translucent key colour occurs: the first pixel has it.
  if (c.trns == PngCase::Translucent && c.colorType != PNG_COLOR_TYPE_PALETTE)
    std::fill(s.begin(), s.begin() + n, 0u);
  return s;
}

// The encoded PNG (libpng's writer), every pixel seeded.
std::vector<unsigned char> encode(const PngCase& c) {
  std::mt19937 rng(1234u + c.width * 31u + c.colorType * 7u + c.bitDepth);
  std::vector<unsigned char> bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng could not write " << c.name;
    return {};
  }
  png_set_write_fn(png, &bytes, appendBytes, nullptr);
  png_set_IHDR(png, info, c.width, c.height, c.bitDepth, c.colorType,
               c.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  const int paletteSize = std::min(1 << c.bitDepth, 200);
  std::vector<png_color> palette(paletteSize);
  std::vector<png_byte> paletteAlpha(paletteSize, 255);
  for (png_color& p : palette) p = {png_byte(rng()), png_byte(rng()), png_byte(rng())};
  if (c.colorType == PNG_COLOR_TYPE_PALETTE) {
    png_set_PLTE(png, info, palette.data(), paletteSize);
    if (c.trns == PngCase::Translucent)
      for (png_byte& a : paletteAlpha) a = png_byte(rng());
    if (c.trns != PngCase::None) png_set_tRNS(png, info, paletteAlpha.data(), paletteSize, nullptr);
  } else if (c.trns != PngCase::None) {
    png_color_16 key{};  // 0: present in a translucent case's data, absent from an opaque one's
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  if (c.chunk == PngCase::Srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (c.chunk == PngCase::Gamma22) png_set_gAMA(png, info, 1.0 / 2.2);
  if (c.chunk == PngCase::Gamma1) png_set_gAMA(png, info, 1.0);
  png_write_info(png, info);

  const std::vector<unsigned> s = samples(c, paletteSize, rng);
  const int n = samplesPerPixel(c.colorType);
  const std::size_t rowBytes = (std::size_t(c.width) * n * c.bitDepth + 7) / 8;
  std::vector<unsigned char> image(rowBytes * c.height, 0);
  std::vector<png_bytep> rows(c.height);
  for (int y = 0; y < c.height; ++y) {
    rows[y] = image.data() + y * rowBytes;
    for (int i = 0; i < c.width * n; ++i) {
      const unsigned v = s[std::size_t(y) * c.width * n + i];
      if (c.bitDepth == 16) {
        rows[y][2 * i] = png_byte(v >> 8);  // big-endian, as PNG stores them
        rows[y][2 * i + 1] = png_byte(v);
      } else {
        const int bit = i * c.bitDepth;  // packed from the most significant bit
        rows[y][bit / 8] |= png_byte(v << (8 - c.bitDepth - bit % 8));
      }
    }
  }
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

void writeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// Every level, its size and bytes (padding included), the type and the channel count.
void expectIdentical(const Texture& a, const Texture& b, const std::string& what) {
  ASSERT_EQ(a.levelCount(), b.levelCount()) << what;
  EXPECT_EQ(a.channels(), b.channels()) << what;
  EXPECT_EQ(a.texelType(), b.texelType()) << what;
  for (int i = 0; i < a.levelCount(); ++i) {
    EXPECT_EQ(a.level(i).width, b.level(i).width) << what << " level " << i;
    EXPECT_EQ(a.level(i).height, b.level(i).height) << what << " level " << i;
    EXPECT_TRUE(a.level(i).data == b.level(i).data) << what << " level " << i;
    EXPECT_EQ(a.levelRgba(i), b.levelRgba(i)) << what << " level " << i;
  }
}

std::vector<PngCase> cases() {
  using C = PngCase;
  const int gray = PNG_COLOR_TYPE_GRAY, ga = PNG_COLOR_TYPE_GRAY_ALPHA, rgb = PNG_COLOR_TYPE_RGB,
            rgba = PNG_COLOR_TYPE_RGB_ALPHA, pal = PNG_COLOR_TYPE_PALETTE;
  return {
      {"gray1", gray, 1, 13, 7},
      {"gray2", gray, 2, 9, 5},
      {"gray4", gray, 4, 7, 6},
      {"gray8", gray, 8, 17, 9},
      {"gray16", gray, 16, 11, 13},
      {"gray8-trns-opaque", gray, 8, 6, 6, false, C::Opaque},
      {"gray8-trns", gray, 8, 6, 6, false, C::Translucent},
      {"gray16-trns-opaque", gray, 16, 5, 7, false, C::Opaque},
      {"ga8-opaque", ga, 8, 10, 3, false, C::None, C::OpaqueAlpha},
      {"ga8", ga, 8, 10, 3, false, C::None, C::TranslucentAlpha},
      {"ga16-opaque", ga, 16, 4, 9, false, C::None, C::OpaqueAlpha},
      {"rgb8", rgb, 8, 19, 11},
      {"rgb16", rgb, 16, 8, 8},
      {"rgb8-srgb", rgb, 8, 8, 8, false, C::None, C::NoAlpha, C::Srgb},
      {"rgb8-gamma22", rgb, 8, 8, 8, false, C::None, C::NoAlpha, C::Gamma22},
      {"rgb16-gamma1", rgb, 16, 8, 8, false, C::None, C::NoAlpha, C::Gamma1},
      {"rgb8-trns-opaque", rgb, 8, 6, 5, false, C::Opaque},
      {"rgb8-trns", rgb, 8, 6, 5, false, C::Translucent},
      {"rgba8-opaque", rgba, 8, 12, 7, false, C::None, C::OpaqueAlpha},
      {"rgba8-opaque-srgb", rgba, 8, 12, 7, false, C::None, C::OpaqueAlpha, C::Srgb},
      {"rgba8-opaque-gamma22", rgba, 8, 12, 7, false, C::None, C::OpaqueAlpha, C::Gamma22},
      {"rgba16-opaque", rgba, 16, 7, 12, false, C::None, C::OpaqueAlpha},
      {"rgba8", rgba, 8, 12, 7, false, C::None, C::TranslucentAlpha},
      {"rgba16", rgba, 16, 7, 12, false, C::None, C::TranslucentAlpha, C::Gamma22},
      {"palette1", pal, 1, 15, 4},
      {"palette2", pal, 2, 9, 9},
      {"palette4", pal, 4, 10, 10},
      {"palette8", pal, 8, 21, 13},
      {"palette8-trns-opaque", pal, 8, 9, 9, false, C::Opaque},
      {"palette4-trns", pal, 4, 9, 9, false, C::Translucent},
      {"gray8-adam7", gray, 8, 23, 19, true},
      {"gray2-adam7", gray, 2, 9, 10, true},
      {"rgb16-adam7", rgb, 16, 13, 17, true},
      {"rgba8-opaque-adam7", rgba, 8, 11, 9, true, C::None, C::OpaqueAlpha},
      {"palette4-adam7", pal, 4, 5, 3, true},
      {"rgb8-1x1", rgb, 8, 1, 1},
      {"gray8-1x9", gray, 8, 1, 9},
  };
}

TEST(PngReader, LevelsAreBitIdenticalToOpenImageIo) {
  const TempDir dir("tessera-png-reader");
  for (const PngCase& c : cases()) {
    const std::vector<unsigned char> bytes = encode(c);
    ASSERT_FALSE(bytes.empty()) << c.name;
    const std::string path = dir.file(std::string(c.name) + ".png");
    writeFile(path, bytes);
    EXPECT_EQ(detail::readPngFile(path, {}).has_value(), c.decodedHere()) << c.name;
    EXPECT_EQ(detail::readPngMemory(bytes.data(), bytes.size(), {}, c.name).has_value(),
              c.decodedHere())
        << c.name;
    for (const ColorSpace space : {ColorSpace::Linear, ColorSpace::Srgb}) {
      TextureDesc desc;
      desc.colorSpace = space;
      const std::string what = std::string(c.name) + (space == ColorSpace::Srgb ? " srgb" : "");
      expectIdentical(*loadTexture(path, desc), *detail::loadTextureWithImageIo(path, desc),
                      what + " (file)");
      expectIdentical(
          *loadTextureFromMemory(bytes.data(), bytes.size(), c.name, desc),
          *detail::loadTextureFromMemoryWithImageIo(bytes.data(), bytes.size(), c.name, desc),
          what + " (memory)");
    }
  }
}

// The PNG CRC (ISO 3309, as the PNG specification defines it) of a chunk's type and data.
std::uint32_t chunkCrc(const unsigned char* typeAndData, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= typeAndData[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

// The offset of the first chunk of `type` (its length field).
std::size_t findChunk(const std::vector<unsigned char>& png, const char* type) {
  for (std::size_t offset = 8; offset + 8 <= png.size();) {
    const std::size_t length = (std::size_t(png[offset]) << 24) | (png[offset + 1] << 16) |
                               (png[offset + 2] << 8) | png[offset + 3];
    if (std::equal(type, type + 4, png.begin() + offset + 4)) return offset;
    offset += length + 12;
  }
  return png.size();
}

void expectRefused(const std::vector<unsigned char>& bytes, const std::string& path,
                   const std::string& what) {
  writeFile(path, bytes);
  try {
    loadTexture(path, {});
    ADD_FAILURE() << what << ": loaded";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  try {
    loadTextureFromMemory(bytes.data(), bytes.size(), "bytes.png", {});
    ADD_FAILURE() << what << ": loaded from memory";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find("bytes.png"), std::string::npos) << e.what();
  }
}

TEST(PngReader, CorruptAndTruncatedPngsAreTextureErrors) {
  const TempDir dir("tessera-png-corrupt");
  const std::vector<unsigned char> good = encode({"rgb8", PNG_COLOR_TYPE_RGB, 8, 64, 64});
  const std::size_t idat = findChunk(good, "IDAT");
  ASSERT_LT(idat, good.size());

  // Cut before the image data: every chunk fits (the chunk check passes), the read ends early.
  expectRefused(std::vector<unsigned char>(good.begin(), good.begin() + idat),
                dir.file("no-idat.png"), "no IDAT");
  // Damaged compressed data under a valid CRC: zlib's error through libpng.
  std::vector<unsigned char> damaged = good;
  const std::size_t length = (std::size_t(good[idat]) << 24) | (good[idat + 1] << 16) |
                             (good[idat + 2] << 8) | good[idat + 3];
  for (std::size_t i = idat + 8; i < idat + 8 + std::min<std::size_t>(length, 16); ++i)
    damaged[i] = 0xFF;
  const std::uint32_t crc = chunkCrc(damaged.data() + idat + 4, length + 4);
  for (int k = 0; k < 4; ++k) damaged[idat + 8 + length + k] = (crc >> (24 - 8 * k)) & 0xFF;
  expectRefused(damaged, dir.file("damaged.png"), "damaged IDAT");
  // The same bytes under their old CRC: libpng's CRC check.
  std::vector<unsigned char> badCrc = damaged;
  for (int k = 0; k < 4; ++k) badCrc[idat + 8 + length + k] = good[idat + 8 + length + k];
  expectRefused(badCrc, dir.file("bad-crc.png"), "IDAT CRC");
  // A zero width in IHDR (with its CRC fixed).
  std::vector<unsigned char> zeroWidth = good;
  for (int k = 0; k < 4; ++k) zeroWidth[16 + k] = 0;
  const std::uint32_t ihdrCrc = chunkCrc(zeroWidth.data() + 12, 17);
  for (int k = 0; k < 4; ++k) zeroWidth[29 + k] = (ihdrCrc >> (24 - 8 * k)) & 0xFF;
  expectRefused(zeroWidth, dir.file("zero-width.png"), "zero width");
  // Only the signature and half of the header.
  expectRefused(std::vector<unsigned char>(good.begin(), good.begin() + 20), dir.file("header.png"),
                "cut header");
}

// The memory budget applies to PNGs read here as it did through OpenImageIO.
TEST(PngReader, MemoryBudgetIsChecked) {
  const std::vector<unsigned char> png = encode({"rgb8", PNG_COLOR_TYPE_RGB, 8, 64, 64});
  TextureDesc desc;
  desc.maxBytes = 1000;
  EXPECT_THROW(loadTextureFromMemory(png.data(), png.size(), "budget.png", desc),
               TextureMemoryError);
}

}  // namespace
}  // namespace tessera::tex
