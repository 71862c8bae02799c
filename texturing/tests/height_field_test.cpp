// Height fields: the max-MIP pyramid against a brute-force maximum, the three tracing methods
// against the dense-sampling reference on random rays over bricks, noise, a spike and a flat
// field, thin walls, self-shadowing, side exits and degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "height_field_support.h"
#include "tessera/texturing/height_field.h"

namespace tessera::tex {
namespace {

using testing::randomRays;
using testing::referenceHit;
using testing::viewRay;

constexpr int kSize = 64;

struct NamedField {
  std::string name;
  HeightField field;
};

std::vector<NamedField> fields() {
  const auto make = [](const std::vector<float>& h) {
    return HeightField::fromHeights(kSize, kSize, h.data(), WrapMode::Repeat, WrapMode::Repeat);
  };
  return {{"bricks", make(testing::brickHeights(kSize, kSize))},
          {"noise", make(testing::noiseHeights(kSize, kSize))},
          {"spike", make(testing::spikeHeights(kSize, kSize))},
          {"flat", make(testing::flatHeights(kSize, kSize))},
          {"thin-walls", make(testing::thinWallHeights(kSize, kSize))}};
}

TEST(HeightField, PyramidIsTheMaximumOverEachCell) {
  for (const auto& [w, h] : {std::pair{37, 23}, std::pair{64, 64}, std::pair{1, 9}}) {
    for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp, WrapMode::Mirror, WrapMode::Black}) {
      const std::vector<float> heights = testing::noiseHeights(w, h, 3);
      const HeightField f = HeightField::fromHeights(w, h, heights.data(), wrap, wrap);
      ASSERT_EQ(f.levelWidth(f.levelCount() - 1), 1);
      ASSERT_EQ(f.levelHeight(f.levelCount() - 1), 1);
      for (int k = 0; k < f.levelCount(); ++k) {
        for (int y = 0; y < f.levelHeight(k); ++y) {
          for (int x = 0; x < f.levelWidth(k); ++x) {
            float expected = 0;
            for (int ty = y << k; ty < std::min((y + 1) << k, h); ++ty)
              for (int tx = x << k; tx < std::min((x + 1) << k, w); ++tx)
                expected = std::max(expected, heights[static_cast<std::size_t>(ty) * w + tx]);
            ASSERT_EQ(f.texel(k, x, y), expected) << w << "x" << h << " level " << k;
          }
        }
      }
    }
  }
}

TEST(HeightField, FromTextureReadsTheChannelAndWrap) {
  const std::vector<float> rgba = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
  TextureDesc desc;
  desc.wrapU = WrapMode::Clamp;
  const auto tex = Texture::fromPixels(2, 1, 4, rgba.data(), desc);
  const HeightField f = HeightField::fromTexture(*tex, 2);
  EXPECT_FLOAT_EQ(f.texel(0, 0, 0), 0.3f);
  EXPECT_FLOAT_EQ(f.texel(0, 1, 0), 0.7f);
  EXPECT_FLOAT_EQ(f.texel(1, 0, 0), 0.7f);
  EXPECT_EQ(f.wrapU(), WrapMode::Clamp);
  EXPECT_EQ(f.wrapV(), WrapMode::Repeat);
  EXPECT_THROW(HeightField::fromTexture(*tex, 4), TextureError);
}

TEST(HeightField, UpsamplingFollowsTheBilinearHeight) {
  const std::vector<float> heights = {0.0f, 1.0f, 0.5f, 0.25f};
  const auto tex = Texture::fromPixels(2, 2, 1, heights.data(), {});
  const HeightField coarse = HeightField::fromTexture(*tex, 0);
  const HeightField fine = HeightField::fromTexture(*tex, 0, 4);
  ASSERT_EQ(fine.width(), 8);
  ASSERT_EQ(fine.height(), 8);
  // Fine texel centres at ((x + 0.5) / 4) coarse texels: the bilinear height of the repeated
  // 2 x 2 field; the fine texel (1, 1) sits at coarse (0.375, 0.375), a quarter of the way from
  // the centre of texel (0, 0) towards the wrapped texel (-1, -1) = (1, 1).
  const double w = 0.125;  // weight of the neighbour
  EXPECT_NEAR(fine.texel(0, 1, 1),
              (1 - w) * (1 - w) * 0.0 + w * (1 - w) * (1.0 + 0.5) + w * w * 0.25, 1e-6);
  // (0.625, 0.625): as far from texel (0, 0)'s centre towards texel (1, 1), the same mix.
  EXPECT_NEAR(fine.texel(0, 2, 2), fine.texel(0, 1, 1), 1e-6);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_LE(fine.texel(0, x, y), coarse.texel(coarse.levelCount() - 1, 0, 0));
  EXPECT_THROW(HeightField::fromTexture(*tex, 0, 0), TextureError);
  EXPECT_THROW(HeightField::fromTexture(*tex, 0, 17), TextureError);
}

// The max-MIP traversal is exact on the piecewise-constant surface: it never hits later than
// the reference (it never misses what the reference finds, thin walls included), its hit is a
// genuine point of the surface, and it is earlier only on the few rays where the reference's
// sampling steps over a corner or the edge of a column's top.
TEST(HeightField, MaxMipMatchesTheReferenceAndNeverMisses) {
  for (const NamedField& nf : fields()) {
    int earlier = 0;
    for (const HeightRay& ray : randomRays(400, 5)) {
      double step = 0;
      const double tRef = referenceHit(nf.field, ray, false, step);
      const HeightHit hit = traceHeightField(nf.field, ray, {HeightTraceMethod::MaxMip});
      ASSERT_EQ(hit.outcome, HeightOutcome::Hit) << nf.name;
      ASSERT_LE(hit.t, tRef + 1e-9 * (1 + tRef)) << nf.name;
      ASSERT_TRUE(testing::insideAt(nf.field, ray, hit.t, false)) << nf.name;
      earlier += hit.t < tRef - 1e-9 * (1 + tRef);
    }
    EXPECT_LE(earlier, 4) << nf.name << ": corner clips the reference steps over";
  }
}

// Linear search and relief mapping with 256 steps over the depth range and 16 refinements:
// their hit is a genuine point inside the field, and, on at
// least 95% of the rays (99% on the flat field), within 0.01 texel laterally of it (the misses
// are features stepped over between two samples).
TEST(HeightField, LinearAndReliefAgreeWithTheReference) {
  for (HeightTraceMethod method : {HeightTraceMethod::Linear, HeightTraceMethod::Relief}) {
    for (const NamedField& nf : fields()) {
      int close = 0, count = 0;
      for (const HeightRay& ray : randomRays(400, 9)) {
        double step = 0;
        const double tRef = referenceHit(nf.field, ray, false, step);
        const HeightHit hit = traceHeightField(nf.field, ray, {method, 256, 16});
        ASSERT_EQ(hit.outcome, HeightOutcome::Hit);
        ASSERT_TRUE(testing::insideAt(nf.field, ray, hit.t, false)) << nf.name;
        const double lateral = std::max(std::abs(ray.du), std::abs(ray.dv)) * kSize;
        close += (hit.t - tRef) * lateral <= 0.01;
        ++count;
      }
      EXPECT_GE(close, (nf.name == "flat" ? 0.99 : 0.95) * count)
          << heightTraceMethodName(method) << " on " << nf.name;
    }
  }
}

TEST(HeightField, MaxMipReadsFewerTexelsThanLinearOnBricks) {
  const NamedField bricks = fields()[0];
  long long mip = 0, linear = 0;
  for (const HeightRay& ray : randomRays(200, 13)) {
    mip += traceHeightField(bricks.field, ray, {HeightTraceMethod::MaxMip}).fetches;
    linear += traceHeightField(bricks.field, ray, {HeightTraceMethod::Linear, 256, 16}).fetches;
  }
  EXPECT_LT(mip, linear);
}

// Shadow rays from hit points towards random lights 5..85 degrees above the plane: max-MIP
// agrees with the reference on all but rays that graze within a reference step of a corner;
// linear search with 256 steps on at least 95%.
TEST(HeightField, SelfShadowAgreesWithTheReference) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const NamedField& nf : fields()) {
    int mipAgree = 0, linearAgree = 0, shadowed = 0, count = 0;
    for (const HeightRay& view : randomRays(300, 21)) {
      const HeightHit hit = traceHeightField(nf.field, view, {HeightTraceMethod::MaxMip});
      const HeightRay light = viewRay(0, 0, 5.0 + 80.0 * unit(rng), 6.2831853 * unit(rng), 0.1);
      HeightRay shadowRay{hit.u, hit.v, hit.depth, light.du, light.dv, -light.ddepth};
      // The reference starts where heightFieldShadow does: 1e-6 texel along the light.
      const double lateral = std::max(std::abs(light.du), std::abs(light.dv)) * kSize;
      const double nudge = 1e-6 / lateral;
      shadowRay.u += shadowRay.du * nudge;
      shadowRay.v += shadowRay.dv * nudge;
      shadowRay.depth += shadowRay.ddepth * nudge;
      double step = 0;
      const bool refShadowed = referenceHit(nf.field, shadowRay, true, step) >= 0;
      const auto query = [&](HeightTraceOptions o) {
        return heightFieldShadow(nf.field, hit.u, hit.v, hit.depth, light.du, light.dv,
                                 -light.ddepth, o)
            .shadowed;
      };
      mipAgree += query({HeightTraceMethod::MaxMip}) == refShadowed;
      linearAgree += query({HeightTraceMethod::Linear, 256, 16}) == refShadowed;
      shadowed += refShadowed;
      ++count;
    }
    EXPECT_GE(mipAgree, count - 3) << nf.name;
    EXPECT_GE(linearAgree, 0.95 * count) << nf.name;
    if (nf.name == "flat") {
      EXPECT_EQ(shadowed, 0);
    }
    if (nf.name == "bricks" || nf.name == "noise") {
      EXPECT_GT(shadowed, count / 20) << nf.name;
    }
  }
}

TEST(HeightField, ClampEndsInASideExit) {
  const std::vector<float> heights = testing::flatHeights(16, 16);
  const HeightField f =
      HeightField::fromHeights(16, 16, heights.data(), WrapMode::Clamp, WrapMode::Clamp);
  for (HeightTraceMethod m :
       {HeightTraceMethod::Linear, HeightTraceMethod::Relief, HeightTraceMethod::MaxMip}) {
    // From u = 0.9 going right by 1 per unit depth: the field ends at u = 1 above depth 0.5.
    const HeightHit hit = traceHeightField(f, {0.9, 0.5, 0.0, 1.0, 0.0, 1.0}, {m, 64, 8});
    EXPECT_EQ(hit.outcome, HeightOutcome::SideExit) << heightTraceMethodName(m);
    EXPECT_NEAR(hit.u, 1.0, m == HeightTraceMethod::MaxMip ? 1e-6 : 1.0 / 64);
    const HeightHit inside = traceHeightField(f, {0.1, 0.5, 0.0, 0.2, 0.0, 1.0}, {m, 64, 8});
    EXPECT_EQ(inside.outcome, HeightOutcome::Hit);
    EXPECT_NEAR(inside.depth, 0.5, m == HeightTraceMethod::MaxMip ? 1e-9 : 1.0 / 64);
  }
}

TEST(HeightField, MirrorAgreesWithTheReference) {
  const std::vector<float> heights = testing::noiseHeights(13, 7, 5);
  const HeightField f =
      HeightField::fromHeights(13, 7, heights.data(), WrapMode::Mirror, WrapMode::Mirror);
  for (const HeightRay& ray : randomRays(200, 31)) {
    double step = 0;
    const double tRef = referenceHit(f, ray, false, step);
    const HeightHit hit = traceHeightField(f, ray, {HeightTraceMethod::MaxMip});
    ASSERT_EQ(hit.outcome, HeightOutcome::Hit);
    ASSERT_LE(hit.t, tRef + 1e-9 * (1 + tRef));
    ASSERT_TRUE(testing::insideAt(f, ray, hit.t, false));
  }
}

TEST(HeightField, DegenerateInput) {
  const std::vector<float> heights = testing::flatHeights(4, 4);
  EXPECT_THROW(HeightField::fromHeights(0, 4, heights.data(), WrapMode::Repeat, WrapMode::Repeat),
               TextureError);
  EXPECT_THROW(HeightField::fromHeights(4, 4, nullptr, WrapMode::Repeat, WrapMode::Repeat),
               TextureError);
  std::vector<float> bad = heights;
  bad[3] = std::nanf("");
  EXPECT_THROW(HeightField::fromHeights(4, 4, bad.data(), WrapMode::Repeat, WrapMode::Repeat),
               TextureError);
  const HeightField f =
      HeightField::fromHeights(4, 4, heights.data(), WrapMode::Repeat, WrapMode::Repeat);
  for (HeightTraceMethod m :
       {HeightTraceMethod::Linear, HeightTraceMethod::Relief, HeightTraceMethod::MaxMip}) {
    const HeightHit nan = traceHeightField(f, {std::nan(""), 0, 0, 0, 0, 1}, {m});
    EXPECT_EQ(nan.outcome, HeightOutcome::Miss);
    EXPECT_EQ(nan.fetches, 0);
    EXPECT_EQ(traceHeightField(f, {0.5, 0.5, 0, 1, 0, -1}, {m}).outcome, HeightOutcome::Miss);
    const HeightHit inside = traceHeightField(f, {0.5, 0.5, 0.8, 1, 0, 1}, {m});
    EXPECT_EQ(inside.outcome, HeightOutcome::Hit);
    EXPECT_DOUBLE_EQ(inside.t, 0.0);
    const HeightHit vertical = traceHeightField(f, {0.3, 0.3, 0, 0, 0, 2}, {m});
    EXPECT_EQ(vertical.outcome, HeightOutcome::Hit);
    EXPECT_NEAR(vertical.depth, 0.5, m == HeightTraceMethod::MaxMip ? 1e-12 : 1.0 / 32);
    EXPECT_TRUE(heightFieldShadow(f, 0.5, 0.5, 0.5, 0, 0, 1, {m}).shadowed);
    EXPECT_FALSE(heightFieldShadow(f, 0.5, 0.5, 0.5, 0.3, 0, -1, {m}).shadowed);
  }
  HeightTraceMethod parsed = HeightTraceMethod::Linear;
  EXPECT_TRUE(heightTraceMethodFromName("maxmip", parsed));
  EXPECT_EQ(parsed, HeightTraceMethod::MaxMip);
  EXPECT_FALSE(heightTraceMethodFromName("bogus", parsed));
  EXPECT_FALSE(heightTraceMethodFromName(nullptr, parsed));
}

}  // namespace
}  // namespace tessera::tex
