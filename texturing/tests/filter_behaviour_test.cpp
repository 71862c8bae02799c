// Filter behaviour: wrap modes through sample(), trilinear/EWA level blending (including between
// levels 0 and 1), the anisotropy clamp, and the degenerate-footprint rules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tessera/texturing/texture.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

using testing::finite;
using testing::makeTexture;
using testing::noisePixels8;

const std::vector<FilterMode> kModes = testing::allModes();
const std::vector<FilterMode> kEwaModes = testing::ewaModes();

FilterOptions withMode(FilterMode m) {
  FilterOptions o;
  o.mode = m;
  return o;
}

void expectNear(const Rgba& a, const Rgba& b, float tol, const std::string& what) {
  EXPECT_NEAR(a.r, b.r, tol) << what;
  EXPECT_NEAR(a.g, b.g, tol) << what;
  EXPECT_NEAR(a.b, b.b, tol) << what;
  EXPECT_NEAR(a.a, b.a, tol) << what;
}

std::shared_ptr<const Texture> noiseTexture(WrapMode wu, WrapMode wv, int w = 64, int h = 48) {
  TextureDesc d;
  d.wrapU = wu;
  d.wrapV = wv;
  return makeTexture(w, h, 4, noisePixels8(w, h, 4, 21), d);
}

TEST(WrapModes, RepeatIsPeriodicForEveryFilter) {
  auto t = noiseTexture(WrapMode::Repeat, WrapMode::Repeat);
  const Footprint fp{0.02f, 0.97f, 0.06f, 0.01f, -0.004f, 0.02f};  // straddles two edges
  for (FilterMode m : kModes) {
    const Rgba a = sample(*t, fp, withMode(m));
    Footprint shifted = fp;
    shifted.u += 3.0f;
    shifted.v -= 2.0f;
    expectNear(sample(*t, shifted, withMode(m)), a, 2e-4f, filterModeName(m));
  }
}

TEST(WrapModes, MirrorReflectsTheTexture) {
  auto t = noiseTexture(WrapMode::Mirror, WrapMode::Mirror);
  const Footprint fp{0.3f, 0.6f, 0.05f, 0.02f, -0.01f, 0.03f};
  for (FilterMode m : kModes) {
    if (m == FilterMode::Point) continue;  // floor() is not mirror-symmetric at texel edges
    Footprint mirrored = fp;
    mirrored.u = -fp.u;  // reflection about u = 0 ...
    mirrored.dudx = -fp.dudx;
    mirrored.dudy = -fp.dudy;
    expectNear(sample(*t, mirrored, withMode(m)), sample(*t, fp, withMode(m)), 2e-4f,
               filterModeName(m));
    Footprint reflected = fp;
    reflected.v = 2.0f - fp.v;  // ... and about v = 1
    reflected.dvdx = -fp.dvdx;
    reflected.dvdy = -fp.dvdy;
    expectNear(sample(*t, reflected, withMode(m)), sample(*t, fp, withMode(m)), 2e-4f,
               filterModeName(m));
  }
}

TEST(WrapModes, ClampExtendsEdgesAndBlackFadesToZero) {
  auto clamp = noiseTexture(WrapMode::Clamp, WrapMode::Clamp);
  auto black = noiseTexture(WrapMode::Black, WrapMode::Black);
  for (FilterMode m : kModes) {
    // Far outside: clamp gives the corner texel, black gives transparent black.
    const Footprint outside{-3.0f, 5.0f, 0.001f, 0.0f, 0.0f, 0.001f};
    const Rgba corner = clamp->texel(0, 0, 47);
    if (m == FilterMode::Point || m == FilterMode::Bilinear)
      expectNear(sample(*clamp, outside, withMode(m)), corner, 1e-5f, filterModeName(m));
    const Rgba b = sample(*black, outside, withMode(m));
    expectNear(b, Rgba{0, 0, 0, 0}, 1e-6f, filterModeName(m));
  }
  // On the u = 0 edge of an opaque texture, black wrap halves alpha (EWA/bilinear).
  std::vector<float> opaque(16 * 16, 1.0f);
  TextureDesc d;
  d.wrapU = d.wrapV = WrapMode::Black;
  auto white = makeTexture(16, 16, 1, opaque, d);
  for (FilterMode m : kEwaModes)
    EXPECT_NEAR(sample(*white, {0.0f, 0.5f, 0.1f, 0.0f, 0.0f, 0.1f}, withMode(m)).a, 0.5f, 0.05f);
  EXPECT_NEAR(sample(*white, {0.0f, 0.5f, 0, 0, 0, 0}, withMode(FilterMode::Bilinear)).a, 0.5f,
              1e-6f);
  // Per axis: clamp in u, repeat in v.
  auto mixed = noiseTexture(WrapMode::Clamp, WrapMode::Repeat);
  const Footprint a{-2.0f, 0.25f, 0, 0, 0, 0}, b{-5.0f, 3.25f, 0, 0, 0, 0};
  expectNear(sample(*mixed, a, withMode(FilterMode::Bilinear)),
             sample(*mixed, b, withMode(FilterMode::Bilinear)), 1e-5f, "clamp u, repeat v");
}

TEST(Trilinear, BlendsBetweenLevelZeroAndOne) {
  // 8x8 noise; at (0.5, 0.5) both level 0 and level 1 bilinear reduce to 2x2 averages.
  auto t = makeTexture(8, 8, 1, noisePixels8(8, 8, 1, 5));
  auto average = [&](int level, int x, int y) {
    return 0.25f * (t->texel(level, x, y).r + t->texel(level, x + 1, y).r +
                    t->texel(level, x, y + 1).r + t->texel(level, x + 1, y + 1).r);
  };
  const float level0 = average(0, 3, 3), level1 = average(1, 1, 1);
  ASSERT_GT(std::fabs(level0 - level1), 0.01f) << "test texture must distinguish the levels";
  auto at = [&](float texels) {  // derivative length in level-0 texels -> lod = log2(texels)
    return sample(*t, {0.5f, 0.5f, texels / 8.0f, 0.0f, 0.0f, texels / 8.0f},
                  withMode(FilterMode::Trilinear))
        .r;
  };
  EXPECT_NEAR(at(0.5f), level0, 1e-6f);  // magnification: level 0
  EXPECT_NEAR(at(1.0f), level0, 1e-6f);
  EXPECT_NEAR(at(std::sqrt(2.0f)), 0.5f * (level0 + level1), 1e-5f);  // lod 0.5
  EXPECT_NEAR(at(std::pow(2.0f, 0.25f)), 0.75f * level0 + 0.25f * level1, 1e-5f);
  EXPECT_NEAR(at(2.0f), level1, 1e-5f);
}

TEST(Ewa, LevelBlendIsContinuousAcrossLevels) {
  // Just below and just above the minor-axis lengths 1, 2 and 4 texels (lod 0, 1, 2) the
  // footprint is the same to 1e-4, so the result must be too: level switches are blended.
  // (Without the blend the jump between two levels' results on noise is ~0.05.)
  auto t = makeTexture(128, 128, 1, noisePixels8(128, 128, 1, 6));
  for (FilterMode m : kEwaModes) {
    for (float texels : {1.0f, 2.0f, 4.0f}) {
      for (float u : {0.31f, 0.52f, 0.77f}) {
        auto at = [&](float minor) {
          const Footprint fp{u, 0.55f, 3.0f * minor / 128.0f, 0.0f, 0.0f, minor / 128.0f};
          return sample(*t, fp, withMode(m)).r;
        };
        EXPECT_NEAR(at(texels * 0.99995f), at(texels * 1.00005f), 2e-3f)
            << filterModeName(m) << " at " << texels;
      }
    }
  }
}

TEST(Ewa, ExcessAnisotropyWidensTheMinorAxis) {
  // Horizontal stripes 1 texel tall: a footprint long in u and thin in v sees them unblurred
  // until the clamp widens it; maxAnisotropy = 1 must blur them towards the mean 0.5.
  std::vector<float> stripes(256 * 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) stripes[y * 256 + x] = (y % 8 < 4) ? 1.0f : 0.0f;
  auto t = makeTexture(256, 256, 1, stripes);
  const Footprint fp{0.5f, (2.0f + 0.5f) / 256.0f, 64.0f / 256.0f, 0.0f, 0.0f, 0.5f / 256.0f};
  FilterOptions o = withMode(FilterMode::Ewa);
  o.maxAnisotropy = 256.0f;  // capped at 64 internally: minor stays ~1 texel
  const float sharp = sample(*t, fp, o).r;
  o.maxAnisotropy = 1.0f;  // isotropic: minor = major = 64 texels
  const float blurred = sample(*t, fp, o).r;
  EXPECT_GT(sharp, 0.9f);
  EXPECT_NEAR(blurred, 0.5f, 0.05f);
  o.maxAnisotropy = 16.0f;  // minor = 4 texels: the 8-texel stripes are partly blurred
  const float partial = sample(*t, fp, o).r;
  EXPECT_LT(partial, sharp);
  EXPECT_GT(partial, blurred);
}

TEST(DegenerateFootprints, ZeroDerivativesMagnify) {
  auto t = noiseTexture(WrapMode::Repeat, WrapMode::Repeat);
  const Footprint zero{0.3f, 0.7f, 0, 0, 0, 0};
  expectNear(sample(*t, zero, withMode(FilterMode::Trilinear)),
             sample(*t, zero, withMode(FilterMode::Bilinear)), 1e-6f, "trilinear");
  for (FilterMode m : kEwaModes) {
    const Rgba c = sample(*t, zero, withMode(m));
    EXPECT_TRUE(finite(c));
    // The +1 reconstruction filter: a ~1-texel Gaussian around the point, not a single texel.
    EXPECT_NEAR(c.r, sample(*t, zero, withMode(FilterMode::Bilinear)).r, 0.25f);
  }
}

TEST(DegenerateFootprints, DocumentedFallbacks) {
  auto t = noiseTexture(WrapMode::Repeat, WrapMode::Repeat);
  const Rgba mean = t->texel(t->levelCount() - 1, 0, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (FilterMode m : kModes) {
    const std::string name = filterModeName(m);
    // Non-finite centre: the mean colour, whatever the filter.
    expectNear(sample(*t, {nan, 0.5f, 0.01f, 0, 0, 0.01f}, withMode(m)), mean, 1e-6f, name);
    expectNear(sample(*t, {0.5f, -inf, 0.01f, 0, 0, 0.01f}, withMode(m)), mean, 1e-6f, name);
    if (m == FilterMode::Point) continue;
    // NaN derivatives: bilinear on level 0.
    const Footprint nanFp{0.3f, 0.4f, nan, 0.01f, 0.0f, 0.01f};
    expectNear(sample(*t, nanFp, withMode(m)), sample(*t, nanFp, withMode(FilterMode::Bilinear)),
               1e-6f, name);
    if (m == FilterMode::Bilinear) continue;
    // Infinite or huge derivatives: the mean colour.
    expectNear(sample(*t, {0.3f, 0.4f, inf, 0, 0, 0.01f}, withMode(m)), mean, 1e-6f, name);
    expectNear(sample(*t, {0.3f, 0.4f, 1e30f, 0, 0, -1e30f}, withMode(m)), mean, 1e-6f, name);
    expectNear(sample(*t, {0.3f, 0.4f, 5.0f, 0, 0, 5.0f}, withMode(m)), mean, 1e-6f, name);
  }
}

TEST(DegenerateFootprints, RandomBitPatternsNeverCrashOrReturnNaN) {
  // Seeded garbage: denormals, huge values, NaN payloads, infinities, negative zero...
  auto t = noiseTexture(WrapMode::Mirror, WrapMode::Black, 37, 19);
  std::mt19937 rng(1234);
  auto garbage = [&] { return testing::garbageFloat(rng); };

  FilterOptions o;
  for (int i = 0; i < 3000; ++i) {
    const Footprint fp{garbage(), garbage(), garbage(), garbage(), garbage(), garbage()};
    o.mode = kModes[i % kModes.size()];
    o.maxAnisotropy = (i % 11 == 0) ? garbage() : 16.0f;
    o.gaussianAlpha = (i % 13 == 0) ? garbage() : 2.0f;
    const int resolutions[] = {-5, 0, 7, 9, 100000, 128};
    o.weightMapResolution = resolutions[i % 6];
    const Rgba c = sample(*t, fp, o);
    ASSERT_TRUE(finite(c)) << i << " " << filterModeName(o.mode);
    ASSERT_GE(c.a, -1e-6f);
    ASSERT_LE(c.a, 1.0f + 1e-5f);
  }
}

}  // namespace
}  // namespace tessera::tex
