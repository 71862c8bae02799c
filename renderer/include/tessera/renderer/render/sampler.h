// Random numbers for one (pixel, sample) path, from one of two samplers (render/sampler_kind.h):
//
// - padded-sobol (the default): stratified. Every request -- a 1-D number or a 2-D pair -- takes
//   the next *dimension* of the path, and each dimension has its own pseudo-random (hashed)
//   scramble and sample order: "padding" (Kollig & Keller 2002, "Efficient Multidimensional
//   Sampling"). Within a dimension, the pixel's samples 0..spp-1 take the points 0..spp-1 of
//   Sobol's first two dimensions -- a (0,2)-sequence in base 2 -- in an order shuffled per
//   (pixel, dimension) by a hashed permutation of 0..spp-1 (Kensler 2013), each coordinate
//   Owen-scrambled by a hash seeded per (pixel, dimension) (Burley 2020); render/sobol.h.
//   Shuffling decorrelates dimensions from each other, scrambling makes every point uniform
//   on its own (so each estimate stays unbiased) and keeps the stratification: for spp = 2^k
//   the pixel's 2-D points of one dimension form a (0,k,2)-net (one point in every elementary
//   interval of area 2^-k), and its 1-D numbers one point in each interval [j/spp, (j+1)/spp).
// - independent: a PCG32 stream per path; every estimator keeps the textbook O(N^-1/2) error and
//   all numbers are independent.
//
// Dimensions are numbered per path vertex so that the same decision takes the same dimension in
// every sample of a pixel even when earlier vertices drew a different count of numbers:
// dimension = (vertex, offset). The camera is vertex 0 (offset 0: the pixel jitter, 1: the lens);
// beginVertex(depth) starts vertex depth + 1 and seek() jumps to a fixed offset in it
// (VertexDimension). The independent sampler ignores both, so its stream is the plain sequence of
// requests. Either way an image depends only on the scene, spp, seed and sampler kind, never on
// thread count, scheduling or render passes (the sample index is the pixel's global one).
//
// Requests computed ahead (padded-sobol): the renderer traces one pixel's samples together, so
// the paths of a packet share the pixel and, vertex by vertex, the dimensions they ask for.
// PathSampler::computeAhead computes the next requests of the current vertex for all of them at
// once -- one dimension hash for all, the shuffles and scrambles as loops across the paths that
// the compiler vectorises (with AVX2 where the CPU has it) -- and each path's request then
// returns its value. The values are those the request computes itself, bit for bit.
//
// Thread-safety: a PathSampler is a small value owned by one path; no shared state.
// Allocation: none.
// Degenerate inputs (padded-sobol):
// - spp = 1: every pixel has one point per dimension, uniform by the scramble alone --
//   equivalent to independent sampling;
// - spp not a power of two: the points 0..spp-1 of the sequence, a prefix, which is still
//   stratified (within each aligned block of 2^k points a net) and covers [0,1) uniformly;
// - sampleIndex >= spp (not produced by the renderer): the index is used unshuffled;
// - an interrupted render (a prefix of the samples): a random subset of the pixel's points,
//   unbiased but only partly stratified;
// - dimension overflow: there is no table to run out of; a dimension is a key hashed with the
//   pixel, the offset counter is 32 bits per vertex (wrapping after 2^32 requests of one vertex)
//   and the vertex index is the path depth (at most max_depth + 1).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "tessera/renderer/render/sampler_kind.h"
#include "tessera/renderer/render/sobol.h"

namespace tessera {

// SplitMix64 finaliser (Steele et al. 2014), used to derive stream seeds.
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Fixed offsets of a path vertex's dimensions (padded-sobol; see above). The light sample takes
// Light (selection) and Light + 1 (the point), BSDF sampling Bsdf (lobe) and Bsdf + 1 (the
// direction), Russian roulette Roulette; shading (stochastic texture filters, ambient-occlusion
// rays) draws from Shading on, as many as the material needs.
enum class VertexDimension : uint32_t { Light = 0, Bsdf = 2, Roulette = 4, Shading = 5 };

// Which of a vertex's dimensions 0 .. kAheadDimensions - 1 PathSampler::computeAhead computes:
// bit d of `numbers` for a 1-D number (or a pair's first coordinate), of `pairs` for a 2-D pair.
inline constexpr uint32_t kAheadDimensions = 5;
struct AheadRequests {
  uint32_t numbers = 0, pairs = 0;
  static constexpr uint32_t bit(VertexDimension d, uint32_t offset = 0) {
    return 1u << (static_cast<uint32_t>(d) + offset);
  }
};

class PathSampler {
 public:
  PathSampler() = default;
  // An independent (PCG32) stream derived only from (seed, pixel, sample index).
  PathSampler(uint64_t seed, uint64_t pixelIndex, uint64_t sampleIndex) {
    startPcg(seed, pixelIndex, sampleIndex);
  }
  // Sample `sampleIndex` of `samplesPerPixel` (the pixel's requested total, >= 1) of a pixel
  // with the given sampler kind.
  PathSampler(SamplerKind kind, uint64_t seed, uint64_t pixelIndex, uint32_t sampleIndex,
              uint32_t samplesPerPixel) {
    if (kind == SamplerKind::Independent) {
      startPcg(seed, pixelIndex, sampleIndex);
      return;
    }
    sobol_ = true;
    pixelKey_ = mix64(seed ^ mix64(pixelIndex + 0x632be59bd9b4e019ull));
    sampleIndex_ = sampleIndex;
    samplesPerPixel_ = samplesPerPixel;
  }

  // Uniform in [0, 1).
  [[gnu::always_inline]] float uniform() {
    if (!sobol_) return sobol::toUnitFloat(next());
    if (offset_ < kAheadDimensions && vertex_ == aheadVertex_ && ((aheadNumbers_ >> offset_) & 1u))
      return ahead_[offset_++][0];
    const Point p = nextPoint();
    return sobol::toUnitFloat(sobol::owenScrambleReversed(sobol::dimension0Reversed(p.index),
                                                          static_cast<uint32_t>(p.hash >> 32)));
  }
  // Uniform in [0, 1)^2.
  [[gnu::always_inline]] glm::vec2 uniform2() {
    if (!sobol_) {
      const float a = uniform();
      return {a, uniform()};
    }
    if (offset_ < kAheadDimensions && vertex_ == aheadVertex_ && ((aheadPairs_ >> offset_) & 1u)) {
      const float* v = ahead_[offset_++];
      return {v[0], v[1]};
    }
    const Point p = nextPoint();
    const uint32_t scrambleY = secondScrambleSeed(p.hash);
    return {sobol::toUnitFloat(sobol::owenScrambleReversed(sobol::dimension0Reversed(p.index),
                                                           static_cast<uint32_t>(p.hash >> 32))),
            sobol::toUnitFloat(
                sobol::owenScrambleReversed(sobol::dimension1Reversed(p.index), scrambleY))};
  }

  // Skips the next request (a 1-D number or a 2-D pair) without computing it, for a decision
  // that needs no randomness here (one light to choose from, a point light, a pinhole camera):
  // padded-sobol only moves on to the next dimension; the independent stream draws and drops
  // the numbers. Either way every later request gets what it would have got had the skipped
  // one been drawn, so images do not depend on which numbers a scene happens to use.
  void skip() {
    if (sobol_) {
      ++offset_;
    } else {
      next();
    }
  }
  void skip2() {
    if (sobol_) {
      ++offset_;
    } else {
      next();
      next();
    }
  }

  // The path reaches the vertex after `depth` bounces: the next request takes its Light
  // dimension.
  void beginVertex(int depth) {
    vertex_ = static_cast<uint32_t>(depth) + 1u;
    offset_ = 0;
  }
  // The next request takes the current vertex's dimension `d`.
  void seek(VertexDimension d) { offset_ = static_cast<uint32_t>(d); }

  // Computes the requests `r` of the current vertex (padded-sobol) for the samplers
  // samplers[lanes[0..count)]: those at the first one's pixel and vertex (the others are left to
  // compute their own). Until the vertex changes, each of these requests returns its value.
  static void computeAhead(PathSampler* samplers, const int* lanes, int count, AheadRequests r);

  // The next 32 random bits of the independent stream (PCG32, O'Neill 2014: 64-bit LCG state,
  // XSH-RR output).
  uint32_t next() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

 private:
  void startPcg(uint64_t seed, uint64_t pixelIndex, uint64_t sampleIndex) {
    const uint64_t key = mix64(seed ^ mix64(pixelIndex ^ mix64(sampleIndex + 0x51ed27)));
    inc_ = (mix64(key + 1) << 1) | 1u;
    state_ = 0;
    next();
    state_ += key;
    next();
  }

  // A request's point: the index of this sample's point in its dimension (the shuffled sample
  // index) and the hash of (pixel, dimension) whose high bits seed the first coordinate's
  // scramble (the low bits seed the shuffle).
  struct Point {
    uint32_t index;
    uint64_t hash;
  };
  // The hash of (pixel, dimension).
  static uint64_t dimensionHash(uint64_t pixelKey, uint32_t vertex, uint32_t offset) {
    const uint64_t dimension = (uint64_t(vertex) << 32) | offset;
    return mix64(pixelKey ^ (dimension * 0xd1342543de82ef95ull));
  }
  // The second coordinate's scramble seed: other bits of the dimension's hash, remixed by one
  // multiplication.
  static uint32_t secondScrambleSeed(uint64_t hash) {
    return static_cast<uint32_t>((hash * 0xd6e8feb86659fd93ull) >> 32);
  }
  Point nextPoint() {
    const uint64_t h = dimensionHash(pixelKey_, vertex_, offset_++);
    if (sampleIndex_ >= samplesPerPixel_) return {sampleIndex_, h};
    return {sobol::permuteIndex(sampleIndex_, samplesPerPixel_, static_cast<uint32_t>(h)), h};
  }

  uint64_t state_ = 0, inc_ = 1;  // independent
  uint64_t pixelKey_ = 0;         // padded-sobol: hash of (seed, pixel)
  uint32_t sampleIndex_ = 0, samplesPerPixel_ = 1;
  uint32_t vertex_ = 0, offset_ = 0;  // the next request's dimension
  bool sobol_ = false;
  // computeAhead's values of vertex aheadVertex_: dimension d's number (or pair) in ahead_[d].
  uint32_t aheadVertex_ = ~0u, aheadNumbers_ = 0, aheadPairs_ = 0;
  float ahead_[kAheadDimensions][2];
};

}  // namespace tessera
