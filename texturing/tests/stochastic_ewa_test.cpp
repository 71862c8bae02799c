// Stochastic EWA (ewa-stochastic): the mean of many lookups converges to the deterministic EWA
// of the same weight map (within 4 standard errors, estimated from the sample variance), the
// texel choices follow the normalised weights (chi-square), the MIP level is chosen with EWA's
// blend weight, and degenerate footprints behave as EWA's. All seeded.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>

#include "ewa_stochastic.h"
#include "tessera/texturing/texture.h"
#include "tessera/texturing/weight_map.h"
#include "test_support.h"

namespace tessera::tex {
namespace {

using testing::finite;
using testing::makeTexture;
using testing::noisePixels8;

FilterOptions withMode(FilterMode m) {
  FilterOptions o;
  o.mode = m;
  return o;
}

Footprint withRandom(Footprint fp, float u0, float u1) {
  fp.random = {u0, u1, true};
  return fp;
}

// Seeded footprints: J = R(theta) diag(major, minor) R(phi) in texels of a width x height
// texture, minor 0.1-12 texels (magnification to minification, across level switches),
// aspect log-uniform 1-32, centres anywhere (edges included).
std::vector<Footprint> randomFootprints(int count, int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<Footprint> fps;
  for (int n = 0; n < count; ++n) {
    const float minor = 0.1f * std::pow(120.0f, unit(rng));
    const float major = minor * std::pow(32.0f, unit(rng));
    const float theta = 6.2831853f * unit(rng), phi = 6.2831853f * unit(rng);
    const float ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
    // J = R(theta) diag(major, minor) R(phi): columns are d(u, v)/dx and d(u, v)/dy.
    const float j00 = ct * major * cp - st * minor * sp, j01 = -ct * major * sp - st * minor * cp;
    const float j10 = st * major * cp + ct * minor * sp, j11 = -st * major * sp + ct * minor * cp;
    Footprint fp;
    fp.u = unit(rng);
    fp.v = unit(rng);
    fp.dudx = j00 / width, fp.dvdx = j10 / width;
    fp.dudy = j01 / height, fp.dvdy = j11 / height;
    fps.push_back(fp);
  }
  return fps;
}

// Mean and standard error per channel of n stochastic lookups.
struct Estimate {
  double mean[4] = {0, 0, 0, 0}, standardError[4] = {0, 0, 0, 0};
};

Estimate stochasticMean(const Texture& t, const Footprint& fp, const FilterOptions& o, int n,
                        std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  double sum[4] = {0, 0, 0, 0}, sum2[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const float u0 = unit(rng), u1 = unit(rng);
    const Rgba c = sample(t, withRandom(fp, u0, u1), o);
    const double v[4] = {c.r, c.g, c.b, c.a};
    for (int ch = 0; ch < 4; ++ch) sum[ch] += v[ch], sum2[ch] += v[ch] * v[ch];
  }
  Estimate e;
  for (int ch = 0; ch < 4; ++ch) {
    e.mean[ch] = sum[ch] / n;
    const double variance = std::max(0.0, (sum2[ch] - n * e.mean[ch] * e.mean[ch]) / (n - 1));
    e.standardError[ch] = std::sqrt(variance / n);
  }
  return e;
}

void expectConverges(const Texture& t, const std::vector<Footprint>& fps, int n,
                     const std::string& what) {
  const FilterOptions stochastic = withMode(FilterMode::EwaStochastic);
  const FilterOptions oneD = withMode(FilterMode::EwaWeightMap1D);
  std::mt19937 rng(4242);
  int index = 0;
  for (const Footprint& fp : fps) {
    const Rgba ewa = sample(t, fp, oneD);
    const double expected[4] = {ewa.r, ewa.g, ewa.b, ewa.a};
    const Estimate e = stochasticMean(t, fp, stochastic, n, rng);
    for (int ch = 0; ch < 4; ++ch) {
      // 4 standard errors, and a floor for footprints whose texels are all equal.
      const double tolerance = 4.0 * e.standardError[ch] + 1e-6;
      EXPECT_NEAR(e.mean[ch], expected[ch], tolerance)
          << what << " footprint " << index << " channel " << ch;
    }
    ++index;
  }
}

TEST(StochasticEwa, MeanConvergesToEwaForRandomFootprints) {
  const int w = 96, h = 80;  // not a power of two: level sizes round
  auto t = makeTexture(w, h, 4, noisePixels8(w, h, 4, 31));
  expectConverges(*t, randomFootprints(60, w, h, 7), 4000, "repeat");
}

TEST(StochasticEwa, MeanConvergesToEwaWithEveryWrapMode) {
  const int w = 64, h = 64;
  for (WrapMode mode : {WrapMode::Clamp, WrapMode::Mirror, WrapMode::Black}) {
    TextureDesc d;
    d.wrapU = d.wrapV = mode;
    auto t = makeTexture(w, h, 4, noisePixels8(w, h, 4, 32), d);
    std::vector<Footprint> fps = randomFootprints(12, w, h, 8);
    for (std::size_t i = 0; i < fps.size(); ++i) {  // centres on and past the edges
      fps[i].u = (i % 3 == 0) ? -0.02f : fps[i].u;
      fps[i].v = (i % 4 == 1) ? 1.01f : fps[i].v;
    }
    expectConverges(*t, fps, 3000, std::to_string(static_cast<int>(mode)));
  }
}

// Upper quantile of the chi-square distribution with k degrees of freedom at tail probability
// 1e-4 (Wilson-Hilferty: chi2_k ~ k (1 - 2/9k + z sqrt(2/9k))^3, z = 3.719).
double chiSquareCritical(int k) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + 3.719 * std::sqrt(a), 3.0);
}

TEST(StochasticEwa, TexelChoicesFollowTheNormalisedWeights) {
  const int w = 128, h = 128;
  auto texture = makeTexture(w, h, 3, noisePixels8(w, h, 3, 5));
  const Texture::Impl& tex = texture->impl();
  const FilterOptions o = withMode(FilterMode::EwaStochastic);
  const WeightMap* map =
      cachedGaussianWeightMap(WeightMapKind::Radial1D, o.weightMapResolution, o.gaussianAlpha);
  ASSERT_NE(map, nullptr);
  std::vector<Footprint> fps = randomFootprints(16, w, h, 11);
  fps.push_back({0.5f, 0.5f, 0, 0, 0, 0});                  // zero area: magnification
  fps.push_back({0.0f, 0.99f, 40.0f / w, 0, 0, 0.5f / h});  // thin, across the edge
  const int draws = 40000;
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (std::size_t f = 0; f < fps.size(); ++f) {
    const Footprint& fp = fps[f];
    const float u = detail::canonicalCoordinate(fp.u, tex.desc.wrapU);
    const float v = detail::canonicalCoordinate(fp.v, tex.desc.wrapV);
    const detail::FootprintAxes axes =
        detail::footprintAxes(fp, tex.width, tex.height, o.maxAnisotropy);
    // Draws with u0 in [frac(lod), 1) choose the fine level (asserted below); the level
    // choice itself is tested on its own.
    const float blend = axes.lod > 0.0f ? axes.lod - std::floor(axes.lod) : 0.0f;
    const int level = detail::stochasticEwaLevel(tex, axes, 1.0f);
    ASSERT_GE(level, 0);
    const detail::EwaChordSet set(detail::stochasticEwaEllipse(tex, axes, level, u, v), *map);
    std::map<std::pair<int, int>, double> weight;
    double total = 0;
    set.forEachTexel([&](int k, int i, float wt) {
      int x, y;
      set.texel(k, i, x, y);
      weight[{x, y}] += wt;
      total += wt;
    });
    ASSERT_GT(total, 0.0);
    std::map<std::pair<int, int>, int> counts;
    for (int n = 0; n < draws; ++n) {
      const Footprint r = withRandom(fp, blend + (1.0f - blend) * unit(rng), unit(rng));
      const detail::StochasticTexel t = detail::chooseStochasticEwaTexel(tex, u, v, r, o, *map);
      ASSERT_EQ(t.level, level);
      ASSERT_FALSE(t.bilinear);
      ASSERT_TRUE(weight.count({t.x, t.y})) << "chose a texel outside the EWA set";
      ++counts[{t.x, t.y}];
    }
    // Pool texels expected fewer than 5 times into one bin.
    double chi2 = 0, pooledExpected = 0, pooledObserved = 0;
    int bins = 0;
    for (const auto& [texel, wt] : weight) {
      const double expected = draws * wt / total;
      const double observed = counts.count(texel) ? counts[texel] : 0;
      if (expected < 5.0) {
        pooledExpected += expected, pooledObserved += observed;
        continue;
      }
      chi2 += (observed - expected) * (observed - expected) / expected;
      ++bins;
    }
    if (pooledExpected > 0) {
      chi2 += (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) /
              std::max(pooledExpected, 1e-9);
      ++bins;
    }
    if (bins < 2) continue;  // one texel: nothing to test
    EXPECT_LT(chi2, chiSquareCritical(bins - 1))
        << "footprint " << f << ": " << bins << " bins, level " << level;
  }
}

TEST(StochasticEwa, LevelIsChosenWithEwasBlendWeight) {
  const int w = 256, h = 256;
  auto texture = makeTexture(w, h, 1, noisePixels8(w, h, 1, 3));
  const Texture::Impl& tex = texture->impl();
  const FilterOptions o = withMode(FilterMode::EwaStochastic);
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float minor : {1.3f, 2.9f, 5.5f, 11.0f}) {
    const Footprint fp{0.4f, 0.6f, 4.0f * minor / w, 0.0f, 0.0f, minor / h};
    const detail::FootprintAxes axes =
        detail::footprintAxes(fp, tex.width, tex.height, o.maxAnisotropy);
    const int fine = static_cast<int>(axes.lod);
    const double blend = axes.lod - fine;
    const int n = 20000;
    int coarse = 0;
    for (int i = 0; i < n; ++i) {
      const int level = detail::stochasticEwaLevel(tex, axes, unit(rng));
      ASSERT_TRUE(level == fine || level == fine + 1);
      coarse += level == fine + 1;
    }
    const double se = std::sqrt(blend * (1 - blend) / n);
    EXPECT_NEAR(static_cast<double>(coarse) / n, blend, 4 * se + 1e-9) << minor;
  }
}

TEST(StochasticEwa, WithoutRandomNumbersItIsTheDeterministicEwa) {
  auto t = makeTexture(64, 64, 3, noisePixels8(64, 64, 3, 2));
  for (const Footprint& fp : randomFootprints(50, 64, 64, 3)) {
    const Rgba a = sample(*t, fp, withMode(FilterMode::EwaStochastic));
    const Rgba b = sample(*t, fp, withMode(FilterMode::EwaWeightMap1D));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(a.r), std::bit_cast<std::uint32_t>(b.r));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(a.g), std::bit_cast<std::uint32_t>(b.g));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(a.b), std::bit_cast<std::uint32_t>(b.b));
  }
}

TEST(StochasticEwa, OtherModesIgnoreRandomNumbers) {
  auto t = makeTexture(64, 64, 4, noisePixels8(64, 64, 4, 4));
  for (const FilterModeInfo& row : allFilterModes()) {
    if (row.stochastic) continue;
    for (const Footprint& fp : randomFootprints(20, 64, 64, 5)) {
      const Rgba a = sample(*t, fp, withMode(row.mode));
      const Rgba b = sample(*t, withRandom(fp, 0.3f, 0.9f), withMode(row.mode));
      EXPECT_EQ(std::bit_cast<std::uint32_t>(a.r), std::bit_cast<std::uint32_t>(b.r)) << row.name;
      EXPECT_EQ(std::bit_cast<std::uint32_t>(a.a), std::bit_cast<std::uint32_t>(b.a)) << row.name;
    }
  }
}

TEST(StochasticEwa, ALookupIsAFunctionOfItsRandomNumbersAndReadsOneTexel) {
  const int w = 32, h = 32;
  // Every texel a distinct grey: a lookup returns exactly one texel's value.
  std::vector<float> pixels(w * h);
  for (int i = 0; i < w * h; ++i) pixels[i] = static_cast<float>(i) / (w * h);
  auto t = makeTexture(w, h, 1, pixels);
  const FilterOptions o = withMode(FilterMode::EwaStochastic);
  for (const Footprint& fp : randomFootprints(30, w, h, 6)) {
    const Footprint r = withRandom(fp, 0.123f, 0.456f);
    EXPECT_EQ(sample(*t, r, o).r, sample(*t, r, o).r);
    const detail::FootprintAxes axes = detail::footprintAxes(fp, w, h, o.maxAnisotropy);
    if (axes.lod > 0.0f) continue;  // level 0 only: texel values are distinct there
    const float value = sample(*t, r, o).r * (w * h);
    EXPECT_NEAR(value, std::round(value), 1e-3f);
  }
}

TEST(StochasticEwa, DegenerateFootprintsBehaveAsEwa) {
  TextureDesc d;
  d.wrapU = WrapMode::Mirror;
  d.wrapV = WrapMode::Black;
  auto t = makeTexture(37, 19, 4, noisePixels8(37, 19, 4, 8), d);
  const FilterOptions o = withMode(FilterMode::EwaStochastic);
  const FilterOptions ewa = withMode(FilterMode::EwaWeightMap1D);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Footprint cases[] = {
      {nan, 0.5f, 0.01f, 0, 0, 0.01f},        // non-finite centre: the mean
      {0.5f, -inf, 0.01f, 0, 0, 0.01f},       //
      {0.3f, 0.4f, nan, 0.01f, 0.0f, 0.01f},  // NaN derivative: bilinear
      {0.3f, 0.4f, inf, 0, 0, 0.01f},         // infinite: the mean
      {0.3f, 0.4f, 1e30f, 0, 0, -1e30f},      // huge: the mean
      {0.3f, 0.4f, 5.0f, 0, 0, 5.0f},         // wider than the texture: the mean
      {1e30f, -1e30f, 0.01f, 0, 0, 0.01f},    // huge centre
  };
  for (const Footprint& fp : cases) {
    for (float u0 : {0.0f, 0.5f, 0.999f}) {
      const Rgba a = sample(*t, withRandom(fp, u0, 0.25f), o), b = sample(*t, fp, ewa);
      EXPECT_EQ(a.r, b.r) << fp.u << " " << fp.dudx;
      EXPECT_EQ(a.a, b.a) << fp.u << " " << fp.dudx;
    }
  }
  // Zero area (all derivatives 0) and a zero-width line: EWA's +1 reconstruction ellipse, so
  // the mean converges to EWA's value (a ~1-texel Gaussian, not a single texel).
  expectConverges(*t, {{0.3f, 0.7f, 0, 0, 0, 0}, {0.6f, 0.2f, 0.2f, 0, 0, 0}}, 4000, "zero area");
}

TEST(StochasticEwa, GarbageInputsNeverReturnNaN) {
  auto t = makeTexture(37, 19, 4, noisePixels8(37, 19, 4, 9));
  std::mt19937 rng(77);
  auto garbage = [&] { return testing::garbageFloat(rng); };

  FilterOptions o = withMode(FilterMode::EwaStochastic);
  for (int i = 0; i < 3000; ++i) {
    Footprint fp{garbage(), garbage(), garbage(), garbage(), garbage(), garbage()};
    fp.random = {garbage(), garbage(), true};
    o.maxAnisotropy = (i % 11 == 0) ? garbage() : 16.0f;
    o.gaussianAlpha = (i % 13 == 0) ? garbage() : 2.0f;
    const Rgba c = sample(*t, fp, o);
    ASSERT_TRUE(finite(c)) << i;
  }
}

}  // namespace
}  // namespace tessera::tex
