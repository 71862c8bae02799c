// The path samplers (render/sampler.h): the padded Sobol sampler's stratification -- a pixel's
// 2-D points of one dimension form a (0,k,2)-net for spp = 2^k, its 1-D numbers one per
// interval of width 1/spp --, uniform coverage for other spp (chi-square, fixed seed), the
// decorrelation of dimensions, and the independent sampler's stream being the plain PCG32 one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tessera/renderer/render/sampler.h"

namespace tessera {
namespace {

// Sample `sample` of `spp` of a pixel, advanced to dimension (vertex of `depth`, `offset`).
PathSampler samplerAt(uint64_t seed, uint64_t pixel, uint32_t sample, uint32_t spp, int depth,
                      uint32_t offset) {
  PathSampler s(SamplerKind::PaddedSobol, seed, pixel, sample, spp);
  if (depth >= 0) s.beginVertex(depth);
  for (uint32_t k = 0; k < offset; ++k) (void)s.uniform();
  return s;
}

std::vector<glm::vec2> pixelPoints2(uint64_t seed, uint64_t pixel, uint32_t spp, int depth,
                                    uint32_t offset) {
  std::vector<glm::vec2> points;
  for (uint32_t i = 0; i < spp; ++i)
    points.push_back(samplerAt(seed, pixel, i, spp, depth, offset).uniform2());
  return points;
}

// Whether every elementary interval [a 2^-i, (a+1) 2^-i) x [b 2^-(k-i), (b+1) 2^-(k-i)) of
// area 2^-k, for every split i = 0..k, holds exactly one of the 2^k points.
bool isZeroNet(const std::vector<glm::vec2>& points, int k) {
  const int n = 1 << k;
  for (int i = 0; i <= k; ++i) {
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (const glm::vec2& p : points) {
      if (!(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f)) return false;
      const int a = static_cast<int>(p.x * float(1 << i));
      const int b = static_cast<int>(p.y * float(1 << (k - i)));
      ++count[static_cast<std::size_t>((a << (k - i)) | b)];
    }
    for (const int c : count)
      if (c != 1) return false;
  }
  return true;
}

TEST(PaddedSobolSampler, PixelPointsOfADimensionAreAZeroNet) {
  for (const int k : {0, 1, 2, 4, 6, 8, 10}) {
    const uint32_t spp = 1u << k;
    for (const uint64_t pixel : {0ull, 1ull, 77ull, 123456ull}) {
      // The camera vertex, and dimensions of the first and a deep vertex.
      for (const auto& [depth, offset] : {std::pair{-1, 0u}, std::pair{-1, 1u}, std::pair{0, 0u},
                                          std::pair{0, 3u}, std::pair{5, 9u}}) {
        EXPECT_TRUE(isZeroNet(pixelPoints2(3, pixel, spp, depth, offset), k))
            << "k " << k << " pixel " << pixel << " depth " << depth << " offset " << offset;
      }
    }
  }
}

TEST(PaddedSobolSampler, OneDimensionalNumbersAreStratified) {
  for (const int k : {2, 5, 8}) {
    const uint32_t spp = 1u << k;
    for (const uint32_t offset : {0u, 1u, 2u, 7u}) {
      std::vector<int> count(spp, 0);
      for (uint32_t i = 0; i < spp; ++i) {
        const float u = samplerAt(11, 42, i, spp, 2, offset).uniform();
        ASSERT_TRUE(u >= 0.0f && u < 1.0f);
        ++count[static_cast<std::size_t>(u * float(spp))];
      }
      for (const int c : count) EXPECT_EQ(c, 1) << "spp " << spp << " offset " << offset;
    }
  }
}

// Pearson's chi-square of 2-D points pooled over many pixels in a 10 x 10 grid of cells.
double chiSquare(uint32_t spp, uint64_t seed) {
  constexpr int kCells = 10, kPixels = 600;
  std::vector<double> count(kCells * kCells, 0.0);
  for (uint64_t pixel = 0; pixel < kPixels; ++pixel) {
    for (const glm::vec2& p : pixelPoints2(seed, pixel, spp, 1, 2))
      count[static_cast<std::size_t>(int(p.x * kCells) * kCells + int(p.y * kCells))] += 1.0;
  }
  const double expected = double(kPixels) * spp / (kCells * kCells);
  double chi2 = 0.0;
  for (const double c : count) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

// With spp not a power of two the points are a prefix of the sequence in a shuffled order:
// still uniform on [0,1)^2. 99 degrees of freedom: the 0.999 quantile is 148.2 (independent
// uniform points exceed it once in a thousand seeds; stratified ones spread more evenly).
TEST(PaddedSobolSampler, NonPowerOfTwoSppCoversTheSquareUniformly) {
  for (const uint32_t spp : {1u, 3u, 12u, 100u}) {
    const double chi2 = chiSquare(spp, 7);
    EXPECT_LT(chi2, 148.2) << "spp " << spp;
  }
}

// Two dimensions of one pixel are shuffled independently: the correlation of their numbers over
// the pixel's samples is that of independent ones, with standard error 1 / sqrt(spp).
TEST(PaddedSobolSampler, DimensionsAreUncorrelated) {
  constexpr uint32_t kSpp = 1024;
  for (const uint32_t other : {1u, 2u, 5u}) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    for (uint32_t i = 0; i < kSpp; ++i) {
      PathSampler s = samplerAt(5, 9, i, kSpp, 0, 0);
      const double a = s.uniform();
      for (uint32_t k = 1; k < other; ++k) (void)s.uniform();
      const double b = s.uniform();
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
    }
    const double n = kSpp;
    const double r = (sab - sa * sb / n) / std::sqrt((saa - sa * sa / n) * (sbb - sb * sb / n));
    EXPECT_LT(std::abs(r), 4.0 / std::sqrt(n)) << "dimensions 0 and " << other;
  }
}

// Vertices restart the dimension numbering: the first request of a vertex does not depend on
// how many numbers the vertex before it drew.
TEST(PaddedSobolSampler, BeginVertexFixesTheDimension) {
  PathSampler a(SamplerKind::PaddedSobol, 1, 2, 3, 16), b = a;
  (void)a.uniform2();
  for (int k = 0; k < 9; ++k) (void)b.uniform();
  a.beginVertex(1);
  b.beginVertex(1);
  EXPECT_EQ(a.uniform(), b.uniform());
  a.seek(VertexDimension::Bsdf);
  b.uniform2();
  EXPECT_EQ(a.uniform(), b.uniform());
}

TEST(PaddedSobolSampler, PixelsAndSeedsGetDifferentScrambles) {
  const glm::vec2 p = samplerAt(0, 0, 0, 16, -1, 0).uniform2();
  EXPECT_NE(p, samplerAt(0, 1, 0, 16, -1, 0).uniform2());
  EXPECT_NE(p, samplerAt(1, 0, 0, 16, -1, 0).uniform2());
}

TEST(PaddedSobolSampler, PermuteIndexIsAPermutation) {
  for (const uint32_t n : {1u, 2u, 3u, 7u, 16u, 100u, 384u, 1000u, 4096u}) {
    for (const uint32_t seed : {0u, 1u, 0x9e3779b9u, 0xffffffffu}) {
      std::vector<int> hits(n, 0);
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t p = sobol::permuteIndex(i, n, seed);
        ASSERT_LT(p, n);
        ++hits[p];
      }
      for (const int h : hits) EXPECT_EQ(h, 1) << "n " << n << " seed " << seed;
    }
  }
}

// The table-driven second dimension and the byte-swap bit reversal equal their definitions:
// direction numbers v_k = v_{k-1} xor (v_{k-1} << 1) summed over the index's set bits, and
// bit k moved to bit 31 - k.
TEST(PaddedSobolSampler, SecondDimensionAndBitReversalMatchTheirDefinitions) {
  const auto reference = [](uint32_t index) {
    uint32_t result = 0;
    for (uint32_t v = 1; index != 0; index >>= 1, v ^= v << 1)
      if (index & 1u) result ^= v;
    return result;
  };
  const auto reversed = [](uint32_t v) {
    uint32_t r = 0;
    for (int k = 0; k < 32; ++k) r |= ((v >> k) & 1u) << (31 - k);
    return r;
  };
  uint32_t x = 12345;
  for (uint32_t i = 0; i < (1u << 17); ++i) {
    x = x * 1664525u + 1013904223u;  // large indices too
    for (const uint32_t index : {i, x}) {
      ASSERT_EQ(sobol::dimension1Reversed(index), reference(index)) << index;
      ASSERT_EQ(sobol::reverseBits(index), reversed(index)) << index;
    }
  }
}

// A skipped request moves on exactly as a drawn one: the next request is the same, for both
// kinds, 1-D and 2-D.
TEST(PathSamplerSkip, LaterRequestsAreThoseOfTheDrawnSequence) {
  for (const SamplerKind kind : {SamplerKind::PaddedSobol, SamplerKind::Independent}) {
    PathSampler drawn(kind, 7, 8, 3, 16), skipped = drawn;
    (void)drawn.uniform();
    skipped.skip();
    (void)drawn.uniform2();
    skipped.skip2();
    EXPECT_EQ(drawn.uniform2(), skipped.uniform2());
    EXPECT_EQ(drawn.uniform(), skipped.uniform());
  }
}

// Requests computed ahead for a packet return what each sampler computes on its own, for every
// kind of request and sample count (powers of two, others, above 256 where the second
// coordinate's table has more bytes), and only for the samplers at the lead's pixel and vertex.
TEST(PaddedSobolSampler, RequestsComputedAheadAreTheSamplersOwn) {
  using D = VertexDimension;
  const AheadRequests all{
      AheadRequests::bit(D::Light) | AheadRequests::bit(D::Bsdf) | AheadRequests::bit(D::Roulette),
      AheadRequests::bit(D::Light, 1) | AheadRequests::bit(D::Bsdf, 1)};
  for (const uint32_t spp : {1u, 2u, 13u, 16u, 64u, 300u, 1024u}) {
    for (uint32_t first = 0; first < spp; first += 16) {
      std::vector<PathSampler> own, ahead;
      std::vector<int> lanes;
      for (uint32_t i = first; i < std::min(spp, first + 16); ++i) {
        // Every fifth path is at another pixel, every seventh at another vertex.
        const uint64_t pixel = i % 5 == 4 ? 99 : 42;
        own.emplace_back(SamplerKind::PaddedSobol, 3, pixel, i, spp);
        own.back().beginVertex(i % 7 == 6 ? 4 : 2);
        ahead.push_back(own.back());
        lanes.push_back(static_cast<int>(lanes.size()));
      }
      PathSampler::computeAhead(ahead.data(), lanes.data(), static_cast<int>(lanes.size()), all);
      for (std::size_t k = 0; k < own.size(); ++k) {
        SCOPED_TRACE(::testing::Message() << "spp " << spp << " sample " << first + k);
        EXPECT_EQ(own[k].uniform(), ahead[k].uniform());    // Light
        EXPECT_EQ(own[k].uniform2(), ahead[k].uniform2());  // Light + 1
        EXPECT_EQ(own[k].uniform(), ahead[k].uniform());    // Bsdf
        EXPECT_EQ(own[k].uniform2(), ahead[k].uniform2());  // Bsdf + 1
        EXPECT_EQ(own[k].uniform(), ahead[k].uniform());    // Roulette
        EXPECT_EQ(own[k].uniform(), ahead[k].uniform());    // Shading: not computed ahead
        own[k].seek(D::Bsdf);                               // asked again: the same number
        ahead[k].seek(D::Bsdf);
        EXPECT_EQ(own[k].uniform(), ahead[k].uniform());
        own[k].beginVertex(5);  // the next vertex computes its own
        ahead[k].beginVertex(5);
        EXPECT_EQ(own[k].uniform2(), ahead[k].uniform2());
      }
    }
  }
}

// The independent kind is the PCG32 stream of (seed, pixel, sample), untouched by the dimension
// bookkeeping.
TEST(IndependentSampler, IsThePlainStream) {
  PathSampler plain(4, 5, 6);
  PathSampler kind(SamplerKind::Independent, 4, 5, 6, 16);
  for (int k = 0; k < 20; ++k) {
    kind.beginVertex(k);
    kind.seek(VertexDimension::Shading);
    EXPECT_EQ(plain.uniform(), kind.uniform());
  }
}

}  // namespace
}  // namespace tessera
