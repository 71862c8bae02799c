// Texture construction: channel expansion, validation, NPOT MIP pyramids, memory, texel wrap.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

using testing::makeTexture;
using testing::noisePixels8;

TEST(Texture, ExpandsGreyAndGreyAlphaToRgba) {
  const std::vector<float> grey = {0.25f, 0.75f};
  auto t1 = makeTexture(2, 1, 1, grey);
  EXPECT_EQ(t1->channels(), 1);
  const Rgba a = t1->texel(0, 1, 0);
  EXPECT_FLOAT_EQ(a.r, 0.75f);
  EXPECT_FLOAT_EQ(a.g, 0.75f);
  EXPECT_FLOAT_EQ(a.b, 0.75f);
  EXPECT_FLOAT_EQ(a.a, 1.0f);
  const std::vector<float> greyAlpha = {0.5f, 0.2f};
  const Rgba b = makeTexture(1, 1, 2, greyAlpha)->texel(0, 0, 0);
  EXPECT_FLOAT_EQ(b.r, 0.5f);
  EXPECT_FLOAT_EQ(b.a, 0.2f);
  const std::vector<float> rgb = {0.1f, 0.2f, 0.3f};
  const Rgba c = makeTexture(1, 1, 3, rgb)->texel(0, 0, 0);
  EXPECT_FLOAT_EQ(c.b, 0.3f);
  EXPECT_FLOAT_EQ(c.a, 1.0f);
}

TEST(Texture, RejectsBadInput) {
  const std::vector<float> px(16, 0.5f);
  EXPECT_THROW(Texture::fromPixels(0, 4, 1, px.data(), {}), TextureError);
  EXPECT_THROW(Texture::fromPixels(4, 4, 5, px.data(), {}), TextureError);
  EXPECT_THROW(Texture::fromPixels(4, 4, 1, nullptr, {}), TextureError);
  std::vector<float> nan = px;
  nan[7] = std::nanf("");
  EXPECT_THROW(Texture::fromPixels(4, 4, 1, nan.data(), {}), TextureError);
  nan[7] = INFINITY;
  EXPECT_THROW(Texture::fromPixels(4, 4, 1, nan.data(), {}), TextureError);
}

TEST(MipPyramid, NonPowerOfTwoSizesHalveDownToOneByOne) {
  const std::vector<float> px = noisePixels8(37, 10, 3, 3);
  auto t = makeTexture(37, 10, 3, px);
  const int expected[][2] = {{37, 10}, {18, 5}, {9, 2}, {4, 1}, {2, 1}, {1, 1}};
  ASSERT_EQ(t->levelCount(), 6);
  for (int l = 0; l < 6; ++l) {
    EXPECT_EQ(t->level(l).width, expected[l][0]) << "level " << l;
    EXPECT_EQ(t->level(l).height, expected[l][1]) << "level " << l;
    // RGB float as given (and a few bytes of padding after the last texel).
    const std::size_t bytes = std::size_t(expected[l][0]) * expected[l][1] * 3 * sizeof(float);
    EXPECT_GE(t->level(l).data.size(), bytes);
    EXPECT_LE(t->level(l).data.size(), bytes + 16);
  }
}

// Mean of the RGBA texels of one level.
std::array<double, 4> levelMean(const Texture& t, int l) {
  std::array<double, 4> m{};
  const std::vector<float> texels = t.levelRgba(l);
  for (std::size_t i = 0; i < texels.size(); ++i) m[i % 4] += texels[i];
  for (double& v : m) v /= static_cast<double>(t.level(l).width) * t.level(l).height;
  return m;
}

TEST(MipPyramid, EveryLevelPreservesTheMeanExactly) {
  // Odd sizes would shift or lose texels if levels were made by dropping or by blind resizing.
  for (auto [w, h] : {std::pair{37, 23}, std::pair{64, 64}, std::pair{5, 129}, std::pair{1, 7}}) {
    const std::vector<float> px = noisePixels8(w, h, 4, 11);
    auto t = makeTexture(w, h, 4, px);
    const auto mean0 = levelMean(*t, 0);
    for (int l = 1; l < t->levelCount(); ++l) {
      const auto mean = levelMean(*t, l);
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(mean[c], mean0[c], 2e-6) << w << "x" << h << " l" << l;
    }
    EXPECT_EQ(t->level(t->levelCount() - 1).width, 1);
    EXPECT_EQ(t->level(t->levelCount() - 1).height, 1);
  }
}

TEST(MipPyramid, OddLevelIsTheExactAreaAverage) {
  // 3x1 -> 1x1 covers all three texels equally.
  const std::vector<float> px = {0.0f, 0.3f, 0.9f};
  auto t = makeTexture(3, 1, 1, px);
  EXPECT_NEAR(t->levelRgba(1)[0], 0.4f, 1e-6);
  // 5x1 -> 2x1: texel 0 covers [0, 2.5): 0, 1 fully and half of 2.
  const std::vector<float> five = {1, 2, 3, 4, 5};
  auto t5 = makeTexture(5, 1, 1, five);
  EXPECT_NEAR(t5->levelRgba(1)[0], (1 + 2 + 1.5) / 2.5, 1e-5);
  EXPECT_NEAR(t5->levelRgba(1)[4], (1.5 + 4 + 5) / 2.5, 1e-5);
}

TEST(Texture, ReportsPyramidMemory) {
  const std::vector<float> px = noisePixels8(64, 64, 1, 1);
  auto t = makeTexture(64, 64, 1, px);
  // One float channel, as given: 4 bytes a texel over the whole pyramid.
  const std::size_t bytes = sizeof(float) * (4096 + 1024 + 256 + 64 + 16 + 4 + 1);
  EXPECT_EQ(t->texelType(), TexelType::Float);
  EXPECT_EQ(t->texelBytes(), bytes);
  EXPECT_GE(t->memoryBytes(), bytes);
  EXPECT_LT(t->memoryBytes(), bytes + 1024);
}

TEST(WrapModes, TexelAddressingPerAxis) {
  // 4x3 texture, value = x + 10 y.
  std::vector<float> px;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) px.push_back(static_cast<float>(x + 10 * y));
  auto value = [&](WrapMode wu, WrapMode wv, int x, int y) {
    TextureDesc d;
    d.wrapU = wu;
    d.wrapV = wv;
    return makeTexture(4, 3, 1, px, d)->texel(0, x, y);
  };
  EXPECT_FLOAT_EQ(value(WrapMode::Repeat, WrapMode::Repeat, 5, -1).r, 1 + 20);
  EXPECT_FLOAT_EQ(value(WrapMode::Repeat, WrapMode::Repeat, -9, 7).r, 3 + 10);
  EXPECT_FLOAT_EQ(value(WrapMode::Clamp, WrapMode::Clamp, -3, 9).r, 0 + 20);
  EXPECT_FLOAT_EQ(value(WrapMode::Mirror, WrapMode::Mirror, 4, -1).r, 3 + 0);
  EXPECT_FLOAT_EQ(value(WrapMode::Mirror, WrapMode::Mirror, 9, 3).r, 1 + 20);  // 0123 3210 0123
  const Rgba black = value(WrapMode::Black, WrapMode::Black, 4, 0);
  EXPECT_FLOAT_EQ(black.r, 0.0f);
  EXPECT_FLOAT_EQ(black.a, 0.0f);
  // Per axis: u clamps while v repeats.
  EXPECT_FLOAT_EQ(value(WrapMode::Clamp, WrapMode::Repeat, 7, 4).r, 3 + 10);
  EXPECT_FLOAT_EQ(value(WrapMode::Black, WrapMode::Repeat, 1, 3).r, 1);
}

}  // namespace
}  // namespace tessera::tex
