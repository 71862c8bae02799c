// Texel storage in the source's precision: the type and channel count each file type gets,
// level 0 reading exactly what a float conversion of the file gives, the bound MIP-level
// rounding keeps to, the memory of a pyramid, and every filter on every storage format against
// the same texels stored as float.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "footprint_set.h"
#include "oiio_test_images.h"
#include "tessera/texturing/color_space.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::noisePixels8;
using testing::TempDir;

using testing::writeImage;

// The file's pixels as OpenImageIO converts them to float (what textures held before).
std::vector<float> readAsFloat(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  return px;
}

// RGBA of a float pixel of `channels` values, expanded as textures do (grey, grey + alpha).
Rgba expand(const float* p, int channels) {
  switch (channels) {
    case 1:
      return {p[0], p[0], p[0], 1.0f};
    case 2:
      return {p[0], p[0], p[0], p[1]};
    case 3:
      return {p[0], p[1], p[2], 1.0f};
    default:
      return {p[0], p[1], p[2], p[3]};
  }
}

std::size_t pyramidTexels(const Texture& t) {
  std::size_t n = 0;
  for (int l = 0; l < t.levelCount(); ++l)
    n += static_cast<std::size_t>(t.level(l).width) * t.level(l).height;
  return n;
}

struct FileCase {
  const char* file;
  int channels;
  OIIO::TypeDesc format;
  ColorSpace colorSpace;
  TexelType expected;
};

const FileCase kFiles[] = {
    {"grey8.png", 1, OIIO::TypeDesc::UINT8, ColorSpace::Linear, TexelType::Uint8},
    {"rgba8.png", 4, OIIO::TypeDesc::UINT8, ColorSpace::Srgb, TexelType::Uint8},
    {"rgb16.png", 3, OIIO::TypeDesc::UINT16, ColorSpace::Linear, TexelType::Uint16},
    {"rgba16.png", 4, OIIO::TypeDesc::UINT16, ColorSpace::Srgb, TexelType::Uint16},
    {"rgb_half.exr", 3, OIIO::TypeDesc::HALF, ColorSpace::Linear, TexelType::Half},
    {"ga_float.exr", 2, OIIO::TypeDesc::FLOAT, ColorSpace::Linear, TexelType::Float},
};

TEST(TexelStorage, KeepsTheFilesTypeAndChannels) {
  TempDir dir("tessera-texel-storage");
  for (const FileCase& c : kFiles) {
    const std::vector<float> px = noisePixels8(37, 21, c.channels, 3);
    writeImage(dir.file(c.file), 37, 21, c.channels, c.format, px);
    TextureDesc desc;
    desc.colorSpace = c.colorSpace;
    const auto t = loadTexture(dir.file(c.file), desc);
    EXPECT_EQ(t->texelType(), c.expected) << c.file;
    EXPECT_EQ(t->channels(), c.channels) << c.file;
    const std::size_t texelBytes =
        c.channels * static_cast<std::size_t>(texelTypeBytes(c.expected));
    EXPECT_GE(t->level(0).data.size(), 37 * 21 * texelBytes) << c.file;
    EXPECT_LE(t->level(0).data.size(), 37 * 21 * texelBytes + 16) << c.file;  // padding
    // Every level in the same type: the pyramid is the source's bytes times about 4/3.
    EXPECT_EQ(t->texelBytes(), pyramidTexels(*t) * texelBytes) << c.file;
    EXPECT_GE(t->memoryBytes(), t->texelBytes());
    EXPECT_LT(t->memoryBytes(), t->texelBytes() + 1024) << c.file;
  }
  EXPECT_STREQ(texelTypeName(TexelType::Uint8), "uint8");
  EXPECT_STREQ(texelTypeName(TexelType::Half), "half");
}

TEST(TexelStorage, LevelZeroReadsExactlyTheFloatConversionOfTheFile) {
  // What a texture held before it kept the file's type: OpenImageIO's float conversion, sRGB
  // colour decoded by srgbToLinear. The stored texels must read back bit for bit the same.
  TempDir dir("tessera-texel-exact");
  for (const FileCase& c : kFiles) {
    std::vector<float> px = noisePixels8(16, 9, c.channels, 7);
    for (std::size_t i = 0; i < px.size(); i += 5) px[i] = std::fmod(px[i] * 7.31f, 1.0f);
    writeImage(dir.file(c.file), 16, 9, c.channels, c.format, px);
    TextureDesc desc;
    desc.colorSpace = c.colorSpace;
    const auto t = loadTexture(dir.file(c.file), desc);
    const std::vector<float> file = readAsFloat(dir.file(c.file));
    const bool srgb = c.colorSpace == ColorSpace::Srgb;
    for (int i = 0; i < 16 * 9; ++i) {
      Rgba e = expand(file.data() + i * c.channels, c.channels);
      if (srgb) e = {srgbToLinear(e.r), srgbToLinear(e.g), srgbToLinear(e.b), e.a};
      const Rgba got = t->texel(0, i % 16, i / 16);
      ASSERT_EQ(got.r, e.r) << c.file << " texel " << i;
      ASSERT_EQ(got.g, e.g) << c.file << " texel " << i;
      ASSERT_EQ(got.b, e.b) << c.file << " texel " << i;
      ASSERT_EQ(got.a, e.a) << c.file << " texel " << i;
    }
  }
}

// The largest difference a stored MIP texel may have from the float value it rounds, per the
// texture's type: half a code step (8-bit sRGB: the step between the two codes around the
// value, in linear terms), half's rounding, plus float rounding of the decode.
float roundingBound(TexelType type, bool srgbColour, float value) {
  const float decode = 0x1p-23f;
  switch (type) {
    case TexelType::Uint8: {
      if (!srgbColour) return 0.5f / 255.0f + decode;
      int k = 0;
      while (k < 254 && srgbToLinear((k + 1) * (1.0f / 255.0f)) < value) ++k;
      const float step = srgbToLinear((k + 1) * (1.0f / 255.0f)) - srgbToLinear(k / 255.0f);
      return 0.5f * step + decode;
    }
    case TexelType::Uint16:
      // sRGB: the linear step is at most 2.4 / 1.055 codes' worth (the curve's steepest slope).
      return (srgbColour ? 1.2f : 0.5f) / 65535.0f + decode;
    case TexelType::Half:
      return std::max(std::fabs(value) * 0x1p-11f, 0x1p-25f);
    case TexelType::Float:
      break;
  }
  return 0.0f;
}

TEST(TexelStorage, MipLevelsAreTheFloatPyramidRoundedToTheStoredType) {
  // Reference: the same level 0 stored as float, whose levels are the unrounded pyramid.
  TempDir dir("tessera-texel-mip");
  for (const FileCase& c : kFiles) {
    const std::vector<float> px = noisePixels8(45, 30, c.channels, 11);
    writeImage(dir.file(c.file), 45, 30, c.channels, c.format, px);
    TextureDesc desc;
    desc.colorSpace = c.colorSpace;
    const auto t = loadTexture(dir.file(c.file), desc);
    std::vector<float> base;
    const std::vector<float> rgba = t->levelRgba(0);
    const int from[4][4] = {{0}, {0, 3}, {0, 1, 2}, {0, 1, 2, 3}};
    for (std::size_t i = 0; i < rgba.size(); i += 4)
      for (int k = 0; k < c.channels; ++k) base.push_back(rgba[i + from[c.channels - 1][k]]);
    const auto reference = Texture::fromPixels(45, 30, c.channels, base.data(), TextureDesc{});
    ASSERT_EQ(reference->levelCount(), t->levelCount());
    const bool srgb = c.colorSpace == ColorSpace::Srgb;
    const bool alpha = c.channels == 2 || c.channels == 4;
    for (int l = 1; l < t->levelCount(); ++l) {
      const std::vector<float> got = t->levelRgba(l), want = reference->levelRgba(l);
      for (std::size_t i = 0; i < got.size(); ++i) {
        const bool isAlpha = i % 4 == 3;
        if (isAlpha && !alpha) {
          EXPECT_EQ(got[i], 1.0f);
          continue;
        }
        const float bound = roundingBound(t->texelType(), srgb && !isAlpha, want[i]);
        ASSERT_LE(std::fabs(got[i] - want[i]), bound)
            << c.file << " level " << l << " value " << i << ": " << got[i] << " vs " << want[i];
      }
    }
  }
}

TEST(TexelStorage, MemoryIsTheSourcesBytesTimesThePyramid) {
  // A 2048^2 8-bit RGBA texture: 4 bytes a texel over (4^12 - 1) / 3 texels, 21.3 MiB (it was
  // 16 bytes a texel, 85.3 MiB); a 1-channel map a quarter of that.
  const std::vector<std::uint8_t> rgba(std::size_t{2048} * 2048 * 4, 128);
  TextureDesc srgb;
  srgb.colorSpace = ColorSpace::Srgb;
  const auto t = Texture::fromPixels(2048, 2048, 4, TexelType::Uint8, rgba.data(), srgb);
  EXPECT_EQ(t->texelBytes(), std::size_t{4} * 5592405);
  EXPECT_LT(t->memoryBytes() - t->texelBytes(), 1024u);
  const auto grey = Texture::fromPixels(2048, 2048, 1, TexelType::Uint8, rgba.data(), {});
  EXPECT_EQ(grey->texelBytes(), std::size_t{5592405});
  // Non-power-of-two: the sum over the actual level sizes.
  const auto odd = Texture::fromPixels(37, 10, 3, TexelType::Uint16, rgba.data(), {});
  const std::size_t texels = 37 * 10 + 18 * 5 + 9 * 2 + 4 * 1 + 2 * 1 + 1;
  EXPECT_EQ(odd->texelBytes(), texels * 3 * 2);
}

// The same 8-bit-valued image in `type`: integer codes, half bits or floats.
std::vector<std::uint8_t> pixelsAs(TexelType type, const std::vector<float>& values) {
  std::vector<std::uint8_t> bytes(values.size() * static_cast<std::size_t>(texelTypeBytes(type)));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto code = static_cast<long>(std::lround(values[i] * 255.0f));
    switch (type) {
      case TexelType::Uint8:
        bytes[i] = static_cast<std::uint8_t>(code);
        break;
      case TexelType::Uint16: {
        const auto v = static_cast<std::uint16_t>(code * 257);
        std::memcpy(&bytes[i * 2], &v, 2);
        break;
      }
      case TexelType::Half: {
        const std::uint16_t v = Imath::half(values[i]).bits();
        std::memcpy(&bytes[i * 2], &v, 2);
        break;
      }
      case TexelType::Float:
        std::memcpy(&bytes[i * 4], &values[i], 4);
        break;
    }
  }
  return bytes;
}

TEST(TexelStorage, EveryFilterOnEveryFormatMatchesTheFloatCopy) {
  // Each storage format (type x channels x colour space) against its level 0 stored as float:
  // point and bilinear read level 0 only and agree exactly; the MIP-mapped filters differ by
  // the rounding of the levels, at most the largest step of the type.
  const int size = 64;
  FootprintSetOptions fo;
  fo.count = 150;
  fo.seed = 5;
  fo.textureWidth = fo.textureHeight = size;
  std::vector<Footprint> fps = makeFootprints(fo);
  fps[0].u = 0.001f, fps[1].u = 0.999f, fps[2].v = -0.3f;  // across the edges: wrapped texels
  for (TexelType type : {TexelType::Uint8, TexelType::Uint16, TexelType::Half, TexelType::Float}) {
    for (int channels = 1; channels <= 4; ++channels) {
      for (ColorSpace cs : {ColorSpace::Linear, ColorSpace::Srgb}) {
        const std::vector<float> values = noisePixels8(size, size, channels, 21 + channels);
        const std::vector<std::uint8_t> stored = pixelsAs(type, values);
        TextureDesc desc;
        desc.colorSpace = cs;
        desc.wrapV = WrapMode::Mirror;
        const auto t = Texture::fromPixels(size, size, channels, type, stored.data(), desc);
        const std::vector<float> rgba = t->levelRgba(0);
        std::vector<float> base;
        const int from[4][4] = {{0}, {0, 3}, {0, 1, 2}, {0, 1, 2, 3}};
        for (std::size_t i = 0; i < rgba.size(); i += 4)
          for (int k = 0; k < channels; ++k) base.push_back(rgba[i + from[channels - 1][k]]);
        TextureDesc linear = desc;
        linear.colorSpace = ColorSpace::Linear;
        const auto reference = Texture::fromPixels(size, size, channels, base.data(), linear);
        const float bound = type == TexelType::Uint8    ? 0.0046f
                            : type == TexelType::Uint16 ? 2e-5f
                            : type == TexelType::Half   ? 5e-4f
                                                        : 0.0f;
        for (const FilterMode mode : testing::allModes()) {
          FilterOptions o;
          o.mode = mode;
          const bool levelZero = mode == FilterMode::Point || mode == FilterMode::Bilinear;
          for (const Footprint& fp : fps) {
            const Rgba a = sample(*t, fp, o), b = sample(*reference, fp, o);
            const float d = std::max({std::fabs(a.r - b.r), std::fabs(a.g - b.g),
                                      std::fabs(a.b - b.b), std::fabs(a.a - b.a)});
            ASSERT_LE(d, levelZero ? 0.0f : bound + 1e-6f)
                << texelTypeName(type) << " " << channels << " channels, "
                << (cs == ColorSpace::Srgb ? "sRGB " : "linear ") << filterModeName(mode);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace tessera::tex
