// Every filter against the brute-force reference (the pixel's Gaussian integrated over level 0)
// on seeded footprints: magnification, minification, all rotations, anisotropy up to 32:1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "footprint_set.h"
#include "reference_filter.h"
#include "tessera/texturing/texture.h"
#include "test_support.h"
#include "test_texture.h"

namespace tessera::tex {
namespace {

const std::vector<FilterMode> kModes = testing::allModes();
const std::vector<FilterMode> kWeightMapModes = testing::weightMapModes();

double squaredError(const Rgba& a, const Rgba& b) {
  return (a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b);
}

class FilterAccuracy : public ::testing::Test {
 protected:
  static constexpr int kSize = 512;
  static void SetUpTestSuite() {
    const std::vector<float> px = highFrequencyPixels(kSize);
    texture_ = Texture::fromPixels(kSize, kSize, 3, px.data(), TextureDesc{});
    FootprintSetOptions o;
    o.count = 500;
    o.seed = 2024;
    o.textureWidth = o.textureHeight = kSize;
    o.maxMajorTexels = 128;
    footprints_ = makeFootprints(o);
    for (const Footprint& fp : footprints_) reference_.push_back(referenceFilter(*texture_, fp));
  }
  static void TearDownTestSuite() { texture_.reset(); }

  // RMSE (RGB) of a filter against the reference over the footprints selected by `keep`.
  template <class Keep>
  static double rmse(FilterMode mode, Keep keep) {
    FilterOptions options;
    options.mode = mode;
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < footprints_.size(); ++i) {
      if (!keep(footprints_[i])) continue;
      sum += squaredError(sample(*texture_, footprints_[i], options), reference_[i]);
      ++n;
    }
    return std::sqrt(sum / (3.0 * std::max(n, 1)));
  }
  static float aspect(const Footprint& fp) { return footprintAspect(fp, kSize, kSize); }

  static inline std::shared_ptr<const Texture> texture_;
  static inline std::vector<Footprint> footprints_;
  static inline std::vector<Rgba> reference_;
};

TEST_F(FilterAccuracy, FootprintSetCoversTheCases) {
  int magnified = 0, minified = 0, anisotropic16 = 0;
  float maxAspect = 0;
  for (const Footprint& fp : footprints_) {
    const float longest = std::sqrt(std::max(fp.dudx * fp.dudx + fp.dvdx * fp.dvdx,
                                             fp.dudy * fp.dudy + fp.dvdy * fp.dvdy)) *
                          kSize;
    magnified += longest < 1.0f;
    minified += longest > 4.0f;
    anisotropic16 += aspect(fp) > 16.0f;
    maxAspect = std::max(maxAspect, aspect(fp));
  }
  EXPECT_GT(magnified, 10);
  EXPECT_GT(minified, 200);
  EXPECT_GT(anisotropic16, 50);
  EXPECT_GT(maxAspect, 28.0f);
  EXPECT_LE(maxAspect, 32.5f);
}

TEST_F(FilterAccuracy, ErrorOrderingPointWorstEwaBest) {
  std::map<FilterMode, double> all, aniso;
  for (FilterMode m : kModes) {
    all[m] = rmse(m, [](const Footprint&) { return true; });
    aniso[m] = rmse(m, [](const Footprint& fp) { return aspect(fp) >= 4.0f; });
    std::printf("%-22s rmse vs reference: all %.4e, aspect>=4 %.4e\n", filterModeName(m), all[m],
                aniso[m]);
    RecordProperty(std::string("rmse_") + filterModeName(m), std::to_string(all[m]));
  }
  for (FilterMode m : kModes) {
    if (m != FilterMode::Point) {
      EXPECT_GT(all[FilterMode::Point], all[m]) << filterModeName(m);
    }
  }
  EXPECT_GT(all[FilterMode::Bilinear], all[FilterMode::Trilinear]);
  // EWA best among the non-stochastic filters on anisotropic footprints (and overall).
  for (FilterMode m : {FilterMode::Point, FilterMode::Bilinear, FilterMode::Trilinear}) {
    EXPECT_LT(aniso[FilterMode::Ewa], aniso[m]) << filterModeName(m);
    EXPECT_LT(all[FilterMode::Ewa], all[m]) << filterModeName(m);
  }
  EXPECT_LT(aniso[FilterMode::Ewa], 0.5 * aniso[FilterMode::Trilinear]);
  // The weight maps stay as accurate as exact EWA.
  for (FilterMode m : kWeightMapModes)
    EXPECT_LT(aniso[m], 1.05 * aniso[FilterMode::Ewa]) << filterModeName(m);
}

TEST_F(FilterAccuracy, EwaMatchesReferenceWhereItIsNotClamped) {
  // Moderate anisotropy (no clamp), clear minification: EWA is close to the reference.
  const double e = rmse(FilterMode::Ewa, [](const Footprint& fp) {
    const float longest = std::sqrt(fp.dudx * fp.dudx + fp.dvdx * fp.dvdx) * kSize;
    return aspect(fp) <= 8.0f && longest > 4.0f;
  });
  EXPECT_LT(e, 0.02);
}

struct WeightMapCase {
  const char* name;
  std::vector<float> pixels;
};

std::vector<WeightMapCase> eightBitTextures(int size) {
  std::vector<WeightMapCase> cases;
  cases.push_back({"high-frequency", highFrequencyPixels(size, 3)});
  cases.push_back({"noise", testing::noisePixels8(size, size, 3, 77)});
  std::vector<float> checker(static_cast<std::size_t>(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 3; ++c) checker[(y * size + x) * 3 + c] = ((x + y) % 2) ? 1.0f : 0.0f;
  cases.push_back({"1-texel-checker", checker});
  return cases;
}

// RMSE and max |difference| (RGB) of `mode` against exact EWA.
void errorVsEwa(const Texture& texture, const std::vector<Footprint>& fps, FilterMode mode,
                int resolution, double& rmse, double& maxAbs) {
  FilterOptions exact, mapped;
  exact.mode = FilterMode::Ewa;
  mapped.mode = mode;
  mapped.weightMapResolution = resolution;
  double sum = 0;
  maxAbs = 0;
  for (const Footprint& fp : fps) {
    const Rgba a = sample(texture, fp, exact), b = sample(texture, fp, mapped);
    sum += squaredError(a, b);
    maxAbs = std::max({maxAbs, std::fabs(double(a.r) - b.r), std::fabs(double(a.g) - b.g),
                       std::fabs(double(a.b) - b.b)});
  }
  rmse = std::sqrt(sum / (3.0 * fps.size()));
}

// Weight maps vs exact EWA on 8-bit textures in [0, 1]: the thesis' RMSE 7.08e-4, at the default
// resolution on every texture (the 1-texel checker is the worst case: full contrast at Nyquist),
// and at the thesis' 128 on natural-like textures.
TEST(WeightMapAccuracy, WithinThesisRmseOfExactEwa) {
  const int size = 256;
  FootprintSetOptions o;
  o.count = 4000;
  o.seed = 99;
  o.textureWidth = o.textureHeight = size;
  const std::vector<Footprint> fps = makeFootprints(o);
  const int defaultResolution = FilterOptions{}.weightMapResolution;
  for (const WeightMapCase& c : eightBitTextures(size)) {
    auto texture = Texture::fromPixels(size, size, 3, c.pixels.data(), TextureDesc{});
    for (FilterMode m : kWeightMapModes) {
      for (int resolution : {128, 256}) {
        double r = 0, maxAbs = 0;
        errorVsEwa(*texture, fps, m, resolution, r, maxAbs);
        std::printf("%-16s %-22s N=%d rmse vs ewa %.3e, max abs %.3e\n", c.name, filterModeName(m),
                    resolution, r, maxAbs);
        RecordProperty(std::string(c.name) + "_" + filterModeName(m) + "_" +
                           std::to_string(resolution) + "_max_abs",
                       std::to_string(maxAbs));
        const bool natural = std::string(c.name) != "1-texel-checker";
        if (resolution == defaultResolution || natural) {
          EXPECT_LE(r, 7.08e-4) << c.name << " " << filterModeName(m) << " N=" << resolution;
        }
        EXPECT_GT(r, 0.0) << "a map identical to exp() would mean the test is not measuring";
        EXPECT_LT(maxAbs, 0.02) << c.name << " " << filterModeName(m);
      }
    }
  }
}

}  // namespace
}  // namespace tessera::tex
