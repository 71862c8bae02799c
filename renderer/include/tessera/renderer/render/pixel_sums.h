// Exact per-pixel sums of a render's samples: every sample value (the beauty's RGB and each AOV
// float) is quantised to fixed point, units of 2^-kSumFractionBits, and added as a 128-bit
// integer. Integer addition is associative, so the sums of samples 0..31 plus those of 32..63
// equal the sums of 0..63 taken in sequence bit for bit: a frame split into regions or sample
// ranges (partial renders, `tessera merge`) or interrupted and resumed gives the same image as
// one uninterrupted render, which uses these same sums. The mean is computed once, at the end.
//
// Quantisation: a float v with 2^-17 <= |v| < 2^60 is exact (its ulp is at least 2^-40); a
// smaller one is rounded to the nearest unit (ties to even), an absolute error of at most
// 2^-41 ~ 4.5e-13 per sample and so in the mean. |v| >= 2^60 (~1.15e18) saturates at +-2^60,
// NaN counts as 0 (non-finite radiance is dropped before this, RenderStats::invalidSamples).
// With |v| < 2^60 and at most 2^20 samples per pixel (the --spp limit) a sum stays below
// 2^120, well inside the 127 bits: no overflow.
//
// Thread-safety: plain values; a pixel's sums are written by one task at a time.
// Allocation: none (fixed-size arrays).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "tessera/renderer/render/aov.h"
#include "tessera/renderer/render/film.h"

namespace tessera {

__extension__ typedef __int128 FixedSum;  // GCC/Clang extension, silenced for -Wpedantic

inline constexpr int kSumFractionBits = 40;
// Sum channels of a pixel: the beauty's R, G, B, then the AOV floats (render/aov.h offsets).
inline constexpr int kSumChannels = 3 + kAovFloats;

namespace pixel_sums_detail {
// |v| >= 2^22, infinities and NaN, from the float's bits: v's multiples of 2^-40 are exact
// integers there (shift >= 11), so nothing is rounded.
inline FixedSum quantiseLarge(float v) noexcept {
  const uint32_t bits = std::bit_cast<uint32_t>(v);
  const int exponent = static_cast<int>((bits >> 23) & 0xffu);
  if (exponent == 0xff && (bits & 0x7fffffu) != 0) return 0;  // NaN
  constexpr int kLimitExponent = 127 + 60;                    // |v| >= 2^60 saturates
  const FixedSum q = exponent >= kLimitExponent ? FixedSum(1) << (60 + kSumFractionBits)
                                                : FixedSum((bits & 0x7fffffu) | 0x800000u)
                                                      << (exponent - 150 + kSumFractionBits);
  return (bits >> 31) != 0 ? -q : q;
}
}  // namespace pixel_sums_detail

// v in units of 2^-kSumFractionBits, rounded to the nearest (ties to even; the default rounding
// mode, which the render never changes). The common case |v| < 2^22 is one exact multiplication
// by a power of two in double and one rounding conversion to int64 (|v| 2^40 < 2^62); the rest
// goes by the float's bits. Subnormal floats (< 1.2e-38) give 0 either way (also when the
// render's denormals-are-zero mode reads them as 0).
inline FixedSum quantiseSample(float v) noexcept {
  if (std::fabs(v) < 0x1p22f) [[likely]] {
    const double scaled = static_cast<double>(v) * 0x1p40;
#if defined(__SSE2__)
    return _mm_cvtsd_si64(_mm_set_sd(scaled));  // rounds by MXCSR: to nearest, ties to even
#else
    return std::llrint(scaled);
#endif
  }
  return pixel_sums_detail::quantiseLarge(v);
}

// A sum as a double (rounded to nearest), in the samples' own units.
inline double sumValue(FixedSum s) noexcept {
  // Through int64 when it fits (one instruction instead of the 128-bit conversion's library
  // call); both round to nearest, so the value is the same.
  const auto small = static_cast<int64_t>(s);
  return (small == s ? static_cast<double>(small) : static_cast<double>(s)) * 0x1p-40;
}
static_assert(kSumFractionBits == 40, "sumValue's scale");

// The sums of one pixel's samples, and how many samples they hold (dropped non-finite samples
// included: a mean divides by the samples taken).
struct PixelSums {
  std::array<FixedSum, kSumChannels> sums{};

  void add(const glm::vec3& radiance, const float* aovs) noexcept {
    for (int c = 0; c < 3; ++c) sums[c] += quantiseSample(radiance[c]);
    for (int k = 0; k < kAovFloats; ++k) sums[3 + k] += quantiseSample(aovs[k]);
  }
  void add(const PixelSums& other) noexcept {
    for (int k = 0; k < kSumChannels; ++k) sums[k] += other.sums[k];
  }

  // The means over `samples` samples (> 0) into pixel i of the film: per channel, except the
  // unit-vector AOVs (the normal), whose sum is normalised.
  void store(Film& film, std::size_t i, int samples) const {
    const double inv = 1.0 / samples;
    const glm::dvec3 beauty(sumValue(sums[0]), sumValue(sums[1]), sumValue(sums[2]));
    film.beauty[i] = glm::vec3(beauty * inv);
    for (const AovInfo& a : kAovs) {
      const FixedSum* sum = sums.data() + 3 + a.offset;
      if (a.mean == AovMean::UnitVector) {
        const glm::dvec3 v(sumValue(sum[0]), sumValue(sum[1]), sumValue(sum[2]));
        const double length = glm::length(v);
        film.setVec3(a.id, i, length > 0.0 ? glm::vec3(v / length) : glm::vec3(0.0f));
      } else {
        for (int c = 0; c < a.floats; ++c)
          film.plane(a.id, c)[i] = static_cast<float>(sumValue(sum[c]) * inv);
      }
    }
  }
};

// One PixelSums per pixel of a film, in its storage (render/film.h).
using SumPlanes = FilmPlanes<PixelSums>;

// The sums of up to kMaxSamples samples of one pixel in 64-bit integers, added to its
// PixelSums once (flush): in the common case of every value below 2^11 a sample costs an
// exact multiply, a rounding by the 1.5 * 2^52 trick and an int64 add per channel, in a loop
// the compiler can vectorise, instead of 128-bit adds in memory. Larger values go straight to
// the PixelSums' 128-bit sums. kMaxSamples values below 2^11 * 2^40 = 2^51 sum below 2^55:
// no overflow. The rounding is the same as quantiseSample's (nearest, ties to even), so the
// sums are the same whichever way a sample goes.
struct PacketSums {
  static constexpr int kMaxSamples = 16;
  std::array<int64_t, kSumChannels> sums{};

  void add(PixelSums& pixel, const glm::vec3& radiance, const float* aovs) noexcept {
    std::array<float, kSumChannels> v;
    for (int c = 0; c < 3; ++c) v[c] = radiance[c];
    for (int k = 0; k < kAovFloats; ++k) v[3 + k] = aovs[k];
    bool small = true;
    for (int k = 0; k < kSumChannels; ++k) small &= std::fabs(v[k]) < 0x1p11f;  // NaN: false
    if (!small) {
      pixel.add(radiance, aovs);
      return;
    }
    constexpr double kRound = 0x1.8p52;  // x + 1.5 * 2^52 rounds x (|x| < 2^51) to an integer
    for (int k = 0; k < kSumChannels; ++k) {
      const double rounded = static_cast<double>(v[k]) * 0x1p40 + kRound;
      sums[k] += std::bit_cast<int64_t>(rounded) - std::bit_cast<int64_t>(kRound);
    }
  }
  void flush(PixelSums& pixel) const noexcept {
    for (int k = 0; k < kSumChannels; ++k) pixel.sums[k] += sums[k];
  }
};

}  // namespace tessera
