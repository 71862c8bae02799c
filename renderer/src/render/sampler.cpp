// PathSampler::computeAhead: a vertex's padded-sobol requests for a packet of paths at once
// (render/sampler.h). Each value is computed with the same integer operations as the request
// itself, so images do not depend on whether it was computed ahead.
#include "tessera/renderer/render/sampler.h"

#include <algorithm>

#include "tessera/core/isa.h"

namespace tessera {

namespace {

constexpr int kChunk = 16;  // paths per kernel call (the renderer's packet size)

// The points of one dimension for `count` paths: the pixel's sample indices shuffled by the
// dimension's permutation (render/sobol.h, permuteIndex) and the shuffled index's Sobol
// coordinates Owen-scrambled, x for every path and y when `pair`. The loops across paths are
// branch-free so that the compiler vectorises them, for AVX2 where the CPU has it (core/isa.h).
TESSERA_ISA_CLONES void dimensionPoints(const uint32_t* index, int count, uint32_t n,
                                        uint32_t permuteSeed, uint32_t seedX, uint32_t seedY,
                                        bool pair, float* x, float* y) {
  uint32_t shuffled[kChunk];
  if (n <= 1) {
    std::fill(shuffled, shuffled + count, 0u);
  } else {
    // The walk's first round for every path, then those still outside 0..n-1 walk on alone.
    const uint32_t mask = sobol::permuteMask(n);
    for (int k = 0; k < count; ++k) shuffled[k] = sobol::permuteRound(index[k], mask, permuteSeed);
    if (n != mask + 1) {  // (for n a power of two every value is inside)
      for (int k = 0; k < count; ++k) {
        while (shuffled[k] >= n) shuffled[k] = sobol::permuteRound(shuffled[k], mask, permuteSeed);
      }
    }
  }
  for (int k = 0; k < count; ++k)
    x[k] = sobol::toUnitFloat(
        sobol::owenScrambleReversed(sobol::dimension0Reversed(shuffled[k]), seedX));
  if (!pair) return;
  if (n <= 256) {  // indices of one byte: one table
    for (int k = 0; k < count; ++k)
      y[k] = sobol::toUnitFloat(
          sobol::owenScrambleReversed(sobol::dimension1ReversedByte(shuffled[k]), seedY));
    return;
  }
  for (int k = 0; k < count; ++k)
    y[k] = sobol::toUnitFloat(
        sobol::owenScrambleReversed(sobol::dimension1ReversedAllBytes(shuffled[k]), seedY));
}

}  // namespace

void PathSampler::computeAhead(PathSampler* samplers, const int* lanes, int count,
                               AheadRequests r) {
  if (count <= 0 || !samplers[lanes[0]].sobol_) return;
  const PathSampler& lead = samplers[lanes[0]];
  const uint32_t numbers = (r.numbers | r.pairs) & ((1u << kAheadDimensions) - 1u);
  for (int first = 0; first < count; first += kChunk) {
    // The paths of this chunk that share the lead's pixel, sample count and vertex (sample
    // indices past the count are used unshuffled by nextPoint: those compute their own).
    PathSampler* chunk[kChunk];
    uint32_t index[kChunk];
    int m = 0;
    for (int k = first; k < std::min(count, first + kChunk); ++k) {
      PathSampler& s = samplers[lanes[k]];
      if (!s.sobol_ || s.pixelKey_ != lead.pixelKey_ || s.vertex_ != lead.vertex_ ||
          s.samplesPerPixel_ != lead.samplesPerPixel_ || s.sampleIndex_ >= s.samplesPerPixel_)
        continue;
      s.aheadVertex_ = s.vertex_;
      s.aheadNumbers_ = numbers;
      s.aheadPairs_ = r.pairs & numbers;
      index[m] = s.sampleIndex_;
      chunk[m++] = &s;
    }
    for (uint32_t d = 0; d < kAheadDimensions; ++d) {
      if (((numbers >> d) & 1u) == 0) continue;
      const uint64_t h = dimensionHash(lead.pixelKey_, lead.vertex_, d);
      const bool pair = ((r.pairs >> d) & 1u) != 0;
      float x[kChunk], y[kChunk];
      dimensionPoints(index, m, lead.samplesPerPixel_, static_cast<uint32_t>(h),
                      static_cast<uint32_t>(h >> 32), secondScrambleSeed(h), pair, x, y);
      for (int k = 0; k < m; ++k) {
        chunk[k]->ahead_[d][0] = x[k];
        if (pair) chunk[k]->ahead_[d][1] = y[k];
      }
    }
  }
}

}  // namespace tessera
