// Building blocks of the padded Sobol sampler (render/sampler.h): the first two dimensions of
// the Sobol sequence, hash-based Owen scrambling and a hashed permutation of sample indices.
// All functions are pure, inline, allocation-free and thread-safe.
//
// Representation: a point coordinate is a 32-bit binary fraction (value / 2^32). The functions
// ending in "Reversed" work on the coordinate with its bits reversed (bit 0 = the first binary
// digit, 2^-1), the order in which nested scrambling is a simple carry-style hash.
#pragma once

#include <bit>
#include <cstdint>

namespace tessera::sobol {

// The 32 bits of v in reverse order: the byte order reversed by one instruction, then the bits
// within each byte by three swap steps.
inline uint32_t reverseBits(uint32_t v) {
  v = __builtin_bswap32(v);
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  return ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
}

// Sobol's first dimension, the base-2 van der Corput radical inverse, bit-reversed: the index
// itself.
inline uint32_t dimension0Reversed(uint32_t index) {
  return index;
}

// Sobol's second dimension, bit-reversed. Its generator matrix is the upper-triangular Pascal
// matrix mod 2: direction number k (reversed) is v_k = v_{k-1} xor (v_{k-1} << 1), v_0 = 1
// (Joe & Kuo's direction numbers for dimension 2; with dimension 0 it makes the (0,2)-sequence
// in base 2, Niederreiter 1992). The result is the xor of v_k over the index's set bits k,
// linear over GF(2), so it is the xor of one table entry per byte of the index.
namespace detail {
struct Dimension1Tables {
  uint32_t byte[4][256];
};
constexpr Dimension1Tables makeDimension1Tables() {
  Dimension1Tables t{};
  uint32_t v[32] = {};
  v[0] = 1;
  for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] << 1);
  for (int j = 0; j < 4; ++j) {
    for (uint32_t b = 0; b < 256; ++b) {
      uint32_t r = 0;
      for (int k = 0; k < 8; ++k) r ^= (b >> k) & 1u ? v[8 * j + k] : 0u;
      t.byte[j][b] = r;
    }
  }
  return t;
}
inline constexpr Dimension1Tables kDimension1 = makeDimension1Tables();
}  // namespace detail

// For an index below 256: one table entry.
inline uint32_t dimension1ReversedByte(uint32_t index) {
  return detail::kDimension1.byte[0][index & 0xffu];
}

// For any index, without a branch (every byte looked up; entries of byte 0 are 0), for loops
// the compiler vectorises.
inline uint32_t dimension1ReversedAllBytes(uint32_t index) {
  const auto& t = detail::kDimension1.byte;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
         t[3][index >> 24];
}

// For any index: one entry below 256 (the common case), else all four.
inline uint32_t dimension1Reversed(uint32_t index) {
  if (index >> 8) [[unlikely]]
    return dimension1ReversedAllBytes(index);
  return dimension1ReversedByte(index);
}

// Nested uniform (Owen) scrambling of a bit-reversed coordinate, returned in the normal bit
// order. Every step below changes a bit only as a function of itself, the seed and the bits of
// lower index (the more significant digits): adding the seed (carries move towards higher
// index) and xor with a product by an even constant (bit k of x * even depends on bits < k
// only). So digit k of the result is digit k of the input flipped by a hash of the digits before
// it, which is what Owen scrambling does; the composition is a bijection and keeps every
// elementary interval's point count, hence (t,m,s)-nets stay nets. The hash is Laine & Karras
// 2011 with the constants of Burley 2020, "Practical Hash-based Owen Scrambling", sec. 3.
inline uint32_t owenScrambleReversed(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverseBits(x);
}

// One round of permuteIndex's walk: a bijection of the low w bits (mask = 2^w - 1).
inline uint32_t permuteRound(uint32_t i, uint32_t mask, uint32_t seed) {
  i ^= seed;
  i *= 0x2c1b3c6du;
  i ^= (i & mask) >> 3;
  i ^= seed >> 16;
  i *= 0x297a2d39u;
  i ^= (i & mask) >> 1;
  i *= (seed >> 8) | 1u;
  i &= mask;
  i ^= i >> 5;
  return i;
}

// The mask of permuteIndex's hash for a permutation of 0..n-1 (n >= 2): 2^w - 1 >= n - 1.
inline uint32_t permuteMask(uint32_t n) {
  return 0xffffffffu >> std::countl_zero(n - 1);
}

// Element `index` of a pseudo-random permutation of 0..n-1 chosen by `seed` (n >= 1, index < n),
// in the manner of Kensler 2013, "Correlated Multi-Jittered Sampling", sec. 3: a bijective hash
// on the w-bit integers covering n, repeated ("cycle walking") until the value falls below n
// (without Kensler's final rotation: a division per call). Every step is a bijection of the low w
// bits (xor with a constant, multiplication by an odd constant, xor with its own right shift), so
// the walk ends and the result is a permutation. Expected hash rounds: below 2 (n > 2^(w-1)).
inline uint32_t permuteIndex(uint32_t index, uint32_t n, uint32_t seed) {
  if (n <= 1) return 0;
  const uint32_t mask = permuteMask(n);
  uint32_t i = index;
  do {
    i = permuteRound(i, mask, seed);
  } while (i >= n);
  return i;
}

// A 32-bit fraction to a float in [0, 1): its 24 leading bits (exact in a float).
inline float toUnitFloat(uint32_t fraction) {
  return static_cast<float>(fraction >> 8) * 0x1p-24f;
}

}  // namespace tessera::sobol
