// Random numbers for one (pixel, sample) path. Each path gets its own PCG32 stream derived
// only from (seed, pixel, sample index), so an image depends on the scene, spp and seed and
// never on thread count or scheduling.
//
// Choice: independent uniform samples (plain Monte Carlo), not a low-discrepancy sequence. It
// keeps every estimator's error at the textbook O(N^-1/2) rate the convergence test checks and
// keeps samples of different dimensions uncorrelated without per-dimension bookkeeping.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace tessera {

// SplitMix64 finaliser (Steele et al. 2014), used to derive stream seeds.
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// PCG32 (O'Neill 2014): 64-bit LCG state, XSH-RR output.
class PathSampler {
 public:
  PathSampler() = default;
  PathSampler(uint64_t seed, uint64_t pixelIndex, uint64_t sampleIndex) {
    const uint64_t key = mix64(seed ^ mix64(pixelIndex ^ mix64(sampleIndex + 0x51ed27)));
    inc_ = (mix64(key + 1) << 1) | 1u;
    state_ = 0;
    next();
    state_ += key;
    next();
  }

  uint32_t next() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, 1).
  float uniform() { return static_cast<float>(next() >> 8) * 0x1p-24f; }
  glm::vec2 uniform2() {
    const float a = uniform();
    return {a, uniform()};
  }

 private:
  uint64_t state_ = 0, inc_ = 1;
};

}  // namespace tessera
