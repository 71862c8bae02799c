// Blended height fields (height_blend.h): a blend whose weights pick one layer everywhere traces
// like that layer's field; half/half, stepped and ramped blends against the dense-sampling
// reference of the blended height; self-shadowing on the blend; layers without a field; the
// gradient; invalid blends.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "height_field_support.h"
#include "tessera/texturing/height_blend.h"

namespace tessera::tex {
namespace {

using testing::randomRays;
using testing::viewRay;

constexpr int kSize = 64;

HeightField make(const std::vector<float>& h, int size = kSize) {
  return HeightField::fromHeights(size, size, h.data(), WrapMode::Repeat, WrapMode::Repeat);
}

// Two layers, bottom and top, the top's coverage a function of (u, v): the over weights
// (1 - m, m).
class TwoLayerWeights final : public HeightWeights {
 public:
  enum class Mask { Zero, One, Half, Step, Ramp };
  explicit TwoLayerWeights(Mask mask) : mask_(mask) {}
  void weights(double u, double v, float* w) const override {
    const double fu = u - std::floor(u);
    float m = 0.0f;
    switch (mask_) {
      case Mask::Zero:
        m = 0.0f;
        break;
      case Mask::One:
        m = 1.0f;
        break;
      case Mask::Half:
        m = 0.5f;
        break;
      case Mask::Step:
        m = fu < 0.5 ? 1.0f : 0.0f;
        break;  // the top layer on the left half
      case Mask::Ramp:
        m = static_cast<float>(0.5 * (fu + (v - std::floor(v))));
        break;
    }
    w[0] = 1.0f - m;
    w[1] = m;
  }

 private:
  Mask mask_;
};

HeightBlend blendOf(const HeightField* bottom, const HeightField* top, const HeightWeights& w) {
  HeightBlend b;
  b.fields = {bottom, top};
  b.count = 2;
  b.weights = &w;
  return b;
}

// The blended column at unwrapped texel coordinates (x, y), computed here from the definition:
// the weights at the column's centre times each layer's texel.
auto blendedColumn(const HeightBlend& b) {
  return [&b](double x, double y) {
    const double cx = std::floor(x) + 0.5, cy = std::floor(y) + 0.5;
    float w[kMaxHeightLayers] = {};
    b.weights->weights(cx / kSize, cy / kSize, w);
    float h = 0;  // summed in float, as the library does
    for (int i = 0; i < b.count; ++i) {
      const HeightField* f = b.fields[static_cast<std::size_t>(i)];
      h += w[i] * (f ? testing::heightAtTexel(*f, x, y) : 1.0f);
    }
    return static_cast<double>(std::clamp(h, 0.0f, 1.0f));
  };
}

// Mask 0 (1) everywhere: the bottom (top) layer's field, every method, the same outcome and
// the same hit to within 1e-9 texel (linear and relief take the very same samples; max-MIP's
// looser bounds change only the rounding of its cell-crossing parameters). Shadows alike.
TEST(HeightBlend, AWeightOfOneTracesThatLayersField) {
  const HeightField bricks = make(testing::brickHeights(kSize, kSize));
  const HeightField noise = make(testing::noiseHeights(kSize, kSize));
  for (auto mask : {TwoLayerWeights::Mask::Zero, TwoLayerWeights::Mask::One}) {
    const TwoLayerWeights w(mask);
    const HeightBlend blend = blendOf(&bricks, &noise, w);
    const HeightField& alone = mask == TwoLayerWeights::Mask::Zero ? bricks : noise;
    for (HeightTraceMethod method :
         {HeightTraceMethod::MaxMip, HeightTraceMethod::Linear, HeightTraceMethod::Relief}) {
      const HeightTraceOptions o{method, 64, 8};
      for (const HeightRay& ray : randomRays(300, 3)) {
        const HeightHit a = traceHeightField(alone, ray, o);
        const HeightHit b = traceBlendedHeightField(blend, ray, o);
        ASSERT_EQ(a.outcome, b.outcome);
        EXPECT_NEAR(a.u * kSize, b.u * kSize, 1e-9);
        EXPECT_NEAR(a.v * kSize, b.v * kSize, 1e-9);
        EXPECT_NEAR(a.depth, b.depth, 1e-9);
        if (method != HeightTraceMethod::MaxMip) {
          EXPECT_EQ(a.t, b.t);
          EXPECT_EQ(2 * a.fetches, b.fetches);  // two fields read per sample
        }
        const HeightRay light = viewRay(0, 0, 20, 1.0 + ray.u, 0.1);
        EXPECT_EQ(
            heightFieldShadow(alone, a.u, a.v, a.depth, light.du, light.dv, -1, o).shadowed,
            blendedHeightFieldShadow(blend, a.u, a.v, a.depth, light.du, light.dv, -1, o).shadowed);
      }
    }
    float gx = 0, gy = 0, bx = 0, by = 0;
    alone.gradient(0.3f, 0.6f, gx, gy);
    blendedGradient(blend, 0.3f, 0.6f, bx, by);
    EXPECT_EQ(gx, bx);
    EXPECT_EQ(gy, by);
  }
}

// Half/half, stepped and ramped blends of bricks and noise: max-MIP never hits later than the
// dense reference of the blended height (it never misses a hit the reference finds), its hit is
// a genuine point of the blended surface, and it is earlier on at most 4 of 400 rays (corners
// the reference's sampling steps over); linear search with 256 steps within 0.01 texel of the
// reference on >= 95 % of the rays.
TEST(HeightBlend, BlendsAgreeWithTheDenseReference) {
  const HeightField bricks = make(testing::brickHeights(kSize, kSize));
  const HeightField noise = make(testing::noiseHeights(kSize, kSize));
  for (auto mask :
       {TwoLayerWeights::Mask::Half, TwoLayerWeights::Mask::Step, TwoLayerWeights::Mask::Ramp}) {
    const TwoLayerWeights w(mask);
    const HeightBlend blend = blendOf(&bricks, &noise, w);
    const auto height = blendedColumn(blend);
    int earlier = 0, close = 0, count = 0;
    for (const HeightRay& ray : randomRays(400, 5)) {
      double step = 0;
      const double tRef = testing::referenceHitOf(height, kSize, kSize, ray, false, step);
      const HeightHit hit = traceBlendedHeightField(blend, ray, {HeightTraceMethod::MaxMip});
      ASSERT_EQ(hit.outcome, HeightOutcome::Hit);
      ASSERT_LE(hit.t, tRef + 1e-9 * (1 + tRef));
      ASSERT_TRUE(testing::insideAtOf(height, kSize, kSize, ray, hit.t, false));
      earlier += hit.t < tRef - 1e-9 * (1 + tRef);
      const HeightHit lin =
          traceBlendedHeightField(blend, ray, {HeightTraceMethod::Linear, 256, 16});
      ASSERT_EQ(lin.outcome, HeightOutcome::Hit);
      ASSERT_TRUE(testing::insideAtOf(height, kSize, kSize, ray, lin.t, false));
      const double lateral = std::max(std::abs(ray.du), std::abs(ray.dv)) * kSize;
      close += (lin.t - tRef) * lateral <= 0.01;
      ++count;
    }
    EXPECT_LE(earlier, 4);
    EXPECT_GE(close, 0.95 * count);
  }
}

// Self-shadowing on the half/half blend: max-MIP agrees with the reference of the blended
// height on all but 3 of 300 queries, and some are shadowed.
TEST(HeightBlend, SelfShadowAgreesWithTheReference) {
  const HeightField bricks = make(testing::brickHeights(kSize, kSize));
  const HeightField noise = make(testing::noiseHeights(kSize, kSize));
  const TwoLayerWeights w(TwoLayerWeights::Mask::Ramp);
  const HeightBlend blend = blendOf(&bricks, &noise, w);
  const auto height = blendedColumn(blend);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int agree = 0, shadowed = 0, count = 0;
  for (const HeightRay& view : randomRays(300, 21)) {
    const HeightHit hit = traceBlendedHeightField(blend, view, {HeightTraceMethod::MaxMip});
    const HeightRay light = viewRay(0, 0, 5.0 + 80.0 * unit(rng), 6.2831853 * unit(rng), 0.1);
    HeightRay shadowRay{hit.u, hit.v, hit.depth, light.du, light.dv, -light.ddepth};
    const double nudge = 1e-6 / (std::max(std::abs(light.du), std::abs(light.dv)) * kSize);
    shadowRay.u += shadowRay.du * nudge;
    shadowRay.v += shadowRay.dv * nudge;
    shadowRay.depth += shadowRay.ddepth * nudge;
    double step = 0;
    const bool reference =
        testing::referenceHitOf(height, kSize, kSize, shadowRay, true, step) >= 0;
    agree += blendedHeightFieldShadow(blend, hit.u, hit.v, hit.depth, light.du, light.dv,
                                      -light.ddepth, {HeightTraceMethod::MaxMip})
                 .shadowed == reference;
    shadowed += reference;
    ++count;
  }
  EXPECT_GE(agree, count - 3);
  EXPECT_GT(shadowed, count / 20);
}

// A layer without a field lies at the surface (height 1): half of it over a flat 0.5 field is
// a flat 0.75 surface, hit a quarter of the way down.
TEST(HeightBlend, ALayerWithoutAFieldIsAtTheSurface) {
  const HeightField flat = make(testing::flatHeights(kSize, kSize));
  const TwoLayerWeights w(TwoLayerWeights::Mask::Half);
  const HeightBlend blend = blendOf(&flat, nullptr, w);
  for (HeightTraceMethod method : {HeightTraceMethod::MaxMip, HeightTraceMethod::Linear}) {
    const HeightHit hit =
        traceBlendedHeightField(blend, viewRay(0.5, 0.5, 30, 0.4, 0.1), {method, 256, 16});
    ASSERT_EQ(hit.outcome, HeightOutcome::Hit);
    EXPECT_NEAR(hit.depth, 0.25, 1e-3);
  }
  EXPECT_FLOAT_EQ(blendedHeightAt(blend, 0.3, 0.7), 0.75f);
  float dx = 1, dy = 1;
  blendedGradient(blend, 0.3, 0.7, dx, dy);
  EXPECT_EQ(dx, 0.0f);
  EXPECT_EQ(dy, 0.0f);
}

TEST(HeightBlend, InvalidBlendsMiss) {
  const HeightField a = make(testing::flatHeights(kSize, kSize));
  const HeightField b = make(testing::flatHeights(32, 32), 32);
  const TwoLayerWeights w(TwoLayerWeights::Mask::Half);
  const HeightRay ray = viewRay(0.5, 0.5, 30, 0.4, 0.1);
  EXPECT_FALSE(validHeightBlend(blendOf(&a, &b, w)));  // different sizes
  EXPECT_FALSE(validHeightBlend(blendOf(nullptr, nullptr, w)));
  HeightBlend noWeights = blendOf(&a, &a, w);
  noWeights.weights = nullptr;
  EXPECT_FALSE(validHeightBlend(noWeights));
  EXPECT_EQ(traceBlendedHeightField(blendOf(&a, &b, w), ray, {}).outcome, HeightOutcome::Miss);
  EXPECT_FALSE(
      blendedHeightFieldShadow(blendOf(&a, &b, w), 0.5, 0.5, 0.5, 0.1, 0, -1, {}).shadowed);
  EXPECT_TRUE(validHeightBlend(blendOf(&a, &a, w)));
}

}  // namespace
}  // namespace tessera::tex
