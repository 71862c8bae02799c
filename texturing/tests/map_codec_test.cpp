// Map codecs (map_codec.h): round trips within bounds derived from each codec's quantisation
// step, exact packing, odd sizes, files with their parameters, the textures a renderer loads,
// and refused input.
#include "tessera/texturing/map_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "tessera/texturing/map_quality.h"

namespace tessera::tex {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "tessera_map_codec_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

MapImage blank(int w, int h, int channels) {
  MapImage m;
  m.width = w;
  m.height = h;
  m.channels = channels;
  m.values.assign(static_cast<std::size_t>(w) * h * channels, 0.0f);
  return m;
}

// Unit normals with z >= zMin, stored as float RGB (n + 1) / 2 (no source quantisation).
MapImage randomNormals(int w, int h, float zMin, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  MapImage m = blank(w, h, 3);
  for (std::size_t i = 0; i < m.values.size(); i += 3) {
    const float z = zMin + (1.0f - zMin) * u(rng), phi = 2.0f * static_cast<float>(kPi) * u(rng);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    m.values[i] = 0.5f * (r * std::cos(phi) + 1.0f);
    m.values[i + 1] = 0.5f * (r * std::sin(phi) + 1.0f);
    m.values[i + 2] = 0.5f * (z + 1.0f);
  }
  return m;
}

// The angle bound of normal-xy from its quantisation step: each stored component x' = 2c/M - 1
// is within d = 1/M of x (M = 2^bits - 1), and z' = sqrt(1 - x'^2 - y'^2) differs from z by
// |x'^2 - x^2 + y'^2 - y^2| / (z + z') <= d (2|x| + 2|y| + 2d) / z; the chord |n - n'| is at most
// D = sqrt(2 d^2 + dz^2) and the angle 2 asin(D / 2) (plus float rounding, 1e-5 rad).
double normalXyBoundDeg(double x, double y, double z, int bits) {
  const double d = 1.0 / ((1 << bits) - 1);
  const double dz = d * (2.0 * std::abs(x) + 2.0 * std::abs(y) + 2.0 * d) / z;
  const double chord = std::sqrt(2.0 * d * d + dz * dz);
  return (2.0 * std::asin(std::min(1.0, chord / 2.0)) + 1e-5) * 180.0 / kPi;
}

TEST(MapCodec, TableNamesParseBack) {
  for (const MapCodecInfo& info : kMapCodecTable) {
    EXPECT_EQ(parseMapCodec(info.name), info.codec);
    EXPECT_EQ(&mapCodecInfo(info.codec), &info);
  }
  EXPECT_FALSE(parseMapCodec("jpeg"));
  EXPECT_EQ(mapCodecNames(), "normal-xy, ycbcr420, pack44, orm");
}

TEST(MapCodec, NormalXyAngleWithinTheQuantisationBound) {
  for (const int bits : {8, 16}) {
    const MapImage source = randomNormals(61, 37, 0.1f, 7u + bits);
    MapCodecParams p;
    p.bits = bits;
    const EncodedMap e = encodeMaps(MapCodec::NormalXy, p, {source});
    EXPECT_EQ(e.fileChannels, 2);
    const MapImage back = decodeMaps(e)[0];
    double worst = 0;
    for (std::size_t i = 0; i < source.values.size(); i += 3) {
      const double n[3] = {2.0 * source.values[i] - 1, 2.0 * source.values[i + 1] - 1,
                           2.0 * source.values[i + 2] - 1};
      const double m[3] = {2.0 * back.values[i] - 1, 2.0 * back.values[i + 1] - 1,
                           2.0 * back.values[i + 2] - 1};
      // atan2(|n x m|, n . m): well conditioned at small angles (acos is not).
      const double cx = n[1] * m[2] - n[2] * m[1], cy = n[2] * m[0] - n[0] * m[2];
      const double cz = n[0] * m[1] - n[1] * m[0];
      const double angle = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz),
                                      n[0] * m[0] + n[1] * m[1] + n[2] * m[2]) *
                           180.0 / kPi;
      ASSERT_LE(angle, normalXyBoundDeg(n[0], n[1], n[2], bits))
          << bits << " bits, texel " << i / 3;
      worst = std::max(worst, angle);
    }
    const MapQuality q = compareDecodedMaps(MapCodec::NormalXy, {source}, {back});
    EXPECT_NEAR(*q.maxAngleDeg, worst, 1e-2);
    EXPECT_LE(*q.meanAngleDeg, *q.maxAngleDeg);
    // At 16 bits the bound near the horizon (z = 0.1) is still below 0.05 degrees.
    if (bits == 16) {
      EXPECT_LT(worst, 0.05);
    }
  }
}

TEST(MapCodec, NormalXyDecodeIsTheUnitNormal) {
  const TangentNormal flat = decodeNormalXy(0.5f, 0.5f);
  EXPECT_FLOAT_EQ(flat.z, 1.0f);
  const TangentNormal t = decodeNormalXy(0.5f * (0.6f + 1.0f), 0.5f * (-0.48f + 1.0f));
  EXPECT_NEAR(t.x, 0.6f, 1e-6f);
  EXPECT_NEAR(t.y, -0.48f, 1e-6f);
  EXPECT_NEAR(t.z, 0.64f, 1e-5f);
  const TangentNormal outside = decodeNormalXy(1.0f, 1.0f);  // outside the unit disc: z = 0
  EXPECT_NEAR(outside.x * outside.x + outside.y * outside.y, 1.0f, 1e-6f);
  EXPECT_EQ(outside.z, 0.0f);
}

// A colour field linear in x and y: box means of its chroma are the values at the block centres
// and linear interpolation between centres reproduces it, so inside the border texels only the
// quantisation is left: Y' within dy = 0.5 / (Ly - 1), chroma within dc = 0.5 / (Lc - 1), and
// R' = Y' + 2 (1 - Kr) Cr, B' = Y' + 2 (1 - Kb) Cb, G' = (Y' - Kr R' - Kb B') / Kg propagate them
// (Poynton, "Digital Video and HD", 2nd ed., ch. 29-30).
MapImage linearField(int w, int h) {
  MapImage m = blank(w, h, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = &m.values[(static_cast<std::size_t>(y) * w + x) * 3];
      p[0] = 0.1f + 0.8f * static_cast<float>(x) / static_cast<float>(w);
      p[1] = 0.2f + 0.6f * static_cast<float>(y) / static_cast<float>(h);
      p[2] = 0.9f - 0.4f * static_cast<float>(x + y) / static_cast<float>(w + h);
    }
  }
  return m;
}

TEST(MapCodec, YCbCr420WithinTheQuantisationBoundOnALinearField) {
  struct Case {
    YCbCrMatrix matrix;
    YCbCrRange range;
    int bits, luma, chroma;
    double kr, kb, yLevels, cLevels;
  };
  const Case cases[] = {
      {YCbCrMatrix::Bt709, YCbCrRange::Full, 8, 0, 0, 0.2126, 0.0722, 256, 256},
      {YCbCrMatrix::Bt601, YCbCrRange::Full, 8, 0, 0, 0.299, 0.114, 256, 256},
      {YCbCrMatrix::Bt709, YCbCrRange::Limited, 8, 0, 0, 0.2126, 0.0722, 220, 225},
      {YCbCrMatrix::Bt601, YCbCrRange::Full, 8, 64, 32, 0.299, 0.114, 64, 32},
      {YCbCrMatrix::Bt709, YCbCrRange::Full, 16, 0, 0, 0.2126, 0.0722, 65536, 65536},
  };
  for (const Case& c : cases) {
    for (const auto& [w, h] : {std::pair{64, 48}, std::pair{33, 17}}) {
      MapCodecParams p;
      p.matrix = c.matrix;
      p.range = c.range;
      p.bits = c.bits;
      p.lumaLevels = c.luma;
      p.chromaLevels = c.chroma;
      const MapImage source = linearField(w, h);
      const MapImage back = decodeMaps(encodeMaps(MapCodec::YCbCr420, p, {source}))[0];
      const double dy = 0.5 / (c.yLevels - 1), dc = 0.5 / (c.cLevels - 1);
      const double kg = 1.0 - c.kr - c.kb;
      // ... plus the decoded R'G'B' rounded to the file's codes: half a code.
      const double out = 0.5 / ((1 << c.bits) - 1);
      const double bound[3] = {dy + 2 * (1 - c.kr) * dc + out,
                               dy + (2 * c.kr * (1 - c.kr) + 2 * c.kb * (1 - c.kb)) / kg * dc + out,
                               dy + 2 * (1 - c.kb) * dc + out};
      double sumSquares = 0;
      int count = 0;
      for (int y = 1; y < h - 1; ++y) {
        for (int x = 1; x < w - 1; ++x) {
          for (int k = 0; k < 3; ++k) {
            const double d = back.at(x, y, k) - source.at(x, y, k);
            ASSERT_LE(std::abs(d), bound[k] + 1e-5) << w << "x" << h << " at " << x << "," << y;
            sumSquares += d * d;
            ++count;
          }
        }
      }
      // PSNR >= -20 log10(max error): 42.4 dB at 8 bits full range, BT.709.
      const double psnr = 10.0 * std::log10(count / sumSquares);
      EXPECT_GE(psnr, -20.0 * std::log10(bound[2] + 1e-5));
    }
  }
}

TEST(MapCodec, YCbCr420NeutralGreyIsExactAndOddSizesDecode) {
  for (const auto& [w, h] :
       {std::pair{1, 1}, std::pair{1, 2}, std::pair{3, 1}, std::pair{5, 3}, std::pair{7, 7}}) {
    MapImage grey = blank(w, h, 3);
    for (float& v : grey.values) v = 128.0f / 255.0f;
    const EncodedMap e = encodeMaps(MapCodec::YCbCr420, MapCodecParams{}, {grey});
    EXPECT_EQ(e.fileWidth, 2 * ((w + 1) / 2));
    EXPECT_EQ(e.fileHeight, h + (h + 1) / 2);
    const std::string path =
        tempPath("grey" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    writeEncodedMap(path, e);
    const MapImage back = decodeMaps(readEncodedMap(path, std::nullopt))[0];
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    for (const float v : back.values) EXPECT_NEAR(v, 128.0f / 255.0f, 1e-6f);
  }
}

TEST(MapCodec, YCbCr420OddSizeChromaIsSitedOnItsTexels) {
  // A 3 x 1 image whose last column is a pure colour: its chroma block is that column alone,
  // so it decodes as that colour within the quantisation, not blended with its neighbours.
  MapImage m = blank(3, 1, 3);
  for (int x = 0; x < 2; ++x) m.values[x * 3] = m.values[x * 3 + 1] = m.values[x * 3 + 2] = 0.5f;
  m.values[6] = 0.9f, m.values[7] = 0.1f, m.values[8] = 0.2f;
  const MapImage back = decodeMaps(encodeMaps(MapCodec::YCbCr420, MapCodecParams{}, {m}))[0];
  EXPECT_NEAR(back.at(2, 0, 0), 0.9f, 0.012f);
  EXPECT_NEAR(back.at(2, 0, 1), 0.1f, 0.012f);
  EXPECT_NEAR(back.at(2, 0, 2), 0.2f, 0.012f);
}

TEST(MapCodec, Pack44IsExactOnFourBitData) {
  MapImage a = blank(7, 5, 1), b = blank(7, 5, 3);
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    // 4-bit data in 8-bit files: codes 17 n, read as 17 n * (1 / 255).
    a.values[i] = static_cast<float>(17 * (i % 16)) * (1.0f / 255.0f);
    b.values[i * 3] = static_cast<float>(17 * ((i * 7 + 3) % 16)) * (1.0f / 255.0f);
  }
  const EncodedMap e = encodeMaps(MapCodec::Pack44, MapCodecParams{}, {a, b});
  EXPECT_EQ(e.codes[1], (1u << 4) | 10u);  // C = (a << 4) | b
  const std::string path = tempPath("pack44.png");
  writeEncodedMap(path, e);
  const std::vector<MapImage> back = decodeMaps(readEncodedMap(path, MapCodec::Pack44));
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    EXPECT_EQ(back[0].values[i], a.values[i]);
    EXPECT_EQ(back[1].values[i], b.values[i * 3]);
  }
  const MapQuality q = compareDecodedMaps(MapCodec::Pack44, {a, b}, back);
  EXPECT_EQ(q.maxError, 0.0);
  EXPECT_TRUE(std::isinf(q.psnrDb));
  // 8-bit data is rounded to the nearest of 16 levels: within half a step, 1/30.
  MapImage fine = blank(256, 1, 1);
  for (int i = 0; i < 256; ++i) fine.values[i] = static_cast<float>(i) / 255.0f;
  const auto rounded = decodeMaps(encodeMaps(MapCodec::Pack44, MapCodecParams{}, {fine, fine}));
  EXPECT_LE(compareDecodedMaps(MapCodec::Pack44, {fine, fine}, rounded).maxError, 1.0 / 30 + 1e-6);
}

TEST(MapCodec, OrmIsExactAtTheSourcePrecision) {
  for (const int bits : {8, 16}) {
    const float m = static_cast<float>((1 << bits) - 1);
    std::vector<MapImage> maps(3, blank(5, 3, 1));
    for (int c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < maps[c].values.size(); ++i)
        maps[c].values[i] = static_cast<float>((i * 37 + c * 101) % (1 << bits)) * (1.0f / m);
    MapCodecParams p;
    p.bits = bits;
    const std::string path = tempPath("orm" + std::to_string(bits) + ".png");
    writeEncodedMap(path, encodeMaps(MapCodec::Orm, p, maps));
    const std::vector<MapImage> back = decodeMaps(readEncodedMap(path, std::nullopt));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back[c].values, maps[c].values) << bits << " bits";
  }
}

TEST(MapCodec, LoadedTexturesAreWhatTheRendererSamples) {
  // normal-xy: two channels, X grey and Y alpha, in the file's precision.
  const MapImage normals = randomNormals(5, 3, 0.3f, 3);
  const std::string nxy = tempPath("nxy.png");
  const EncodedMap e = encodeMaps(MapCodec::NormalXy, MapCodecParams{}, {normals});
  writeEncodedMap(nxy, e);
  TextureDesc desc;
  desc.colorSpace = ColorSpace::Srgb;  // ignored: encoded normals are data
  const auto t = loadEncodedTexture(nxy, {MapCodec::NormalXy, -1}, desc);
  EXPECT_EQ(t->channels(), 2);
  EXPECT_EQ(t->texelType(), TexelType::Uint8);
  const Rgba c = t->texel(0, 4, 2);
  EXPECT_FLOAT_EQ(c.r, e.codes[(2 * 5 + 4) * 2] / 255.0f);
  EXPECT_FLOAT_EQ(c.a, e.codes[(2 * 5 + 4) * 2 + 1] / 255.0f);
  // pack44: one nibble as 8-bit n * 17, exactly n / 15.
  MapImage a = blank(3, 3, 1), b = blank(3, 3, 1);
  for (int i = 0; i < 9; ++i) a.values[i] = i / 15.0f, b.values[i] = (15 - i) / 15.0f;  // rounded
  const std::string p44 = tempPath("p44.png");
  writeEncodedMap(p44, encodeMaps(MapCodec::Pack44, MapCodecParams{}, {a, b}));
  const auto low = loadEncodedTexture(p44, {MapCodec::Pack44, 1}, TextureDesc{});
  EXPECT_EQ(low->channels(), 1);
  EXPECT_FLOAT_EQ(low->texel(0, 2, 1).r, (15 - 5) / 15.0f);
  EXPECT_THROW(loadEncodedTexture(p44, {MapCodec::Pack44, -1}, TextureDesc{}), TextureError);
  EXPECT_THROW(loadEncodedTexture(p44, {MapCodec::Orm, -1}, TextureDesc{}), TextureError);
}

TEST(MapCodec, BadInputIsRefusedWithAReason) {
  const MapImage rgb = linearField(4, 4), small = linearField(2, 2);
  const auto message = [](const auto& f) {
    try {
      f();
    } catch (const TextureError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              encodeMaps(MapCodec::Orm, {}, {rgb, rgb});
            }).find("takes 3"),
            std::string::npos);
  EXPECT_NE(message([&] {
              encodeMaps(MapCodec::Pack44, {}, {rgb, small});
            }).find("one size"),
            std::string::npos);
  EXPECT_NE(message([&] { encodeMaps(MapCodec::NormalXy, {}, {blank(2, 2, 1)}); }).find("channel"),
            std::string::npos);
  MapCodecParams p;
  p.range = YCbCrRange::Limited;
  p.lumaLevels = 256;
  EXPECT_NE(message([&] { encodeMaps(MapCodec::YCbCr420, p, {rgb}); }).find("2..220"),
            std::string::npos);
  p = {};
  p.bits = 16;
  EXPECT_NE(message([&] {
              encodeMaps(MapCodec::Pack44, p, {rgb, rgb});
            }).find("8 bits"),
            std::string::npos);
  // A plain image is not a ycbcr420 file: its size and parameters are missing.
  const std::string plain = tempPath("plain.png");
  writeMapImage(plain, rgb, 8);
  EXPECT_NE(message([&] { readEncodedMap(plain, MapCodec::YCbCr420); }).find("TesseraCodec"),
            std::string::npos);
  EXPECT_NE(message([&] { readEncodedMap(plain, std::nullopt); }).find("name the codec"),
            std::string::npos);
  EXPECT_NE(
      message([&] { readEncodedMap(tempPath("missing.png"), MapCodec::Orm); }).find("missing"),
      std::string::npos);
}

}  // namespace
}  // namespace tessera::tex
