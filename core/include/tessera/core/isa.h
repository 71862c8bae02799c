// TESSERA_ISA_CLONES: marks a hot function that GCC builds twice, for AVX2 and for the baseline
// x86-64 instruction set, the CPU's support picking one when the program is loaded (an ifunc,
// GCC's `target_clones`). Code inlined into the function is built for the clone's instruction
// set too; functions it calls keep their single baseline build.
//
// Images do not depend on the clone taken: the AVX2 target does not include FMA, so neither build
// fuses a multiply and an add, and without -ffast-math GCC neither reorders nor approximates
// floating-point operations, so each one rounds the same way in SSE and AVX registers. (A build of
// the whole renderer with -mavx2 renders every golden image bit for bit:
// scripts/image-hashes.sh.) What AVX2 gains is the three-operand VEX encoding (fewer register
// copies) and wider integer and float vectors where loops vectorise.
//
// Elsewhere (another compiler or architecture) the macro is empty. tests/isa_clones.sh renders
// the same scenes on an emulated CPU with AVX2 and one without and compares the images bit for bit.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define TESSERA_HAS_ISA_CLONES 1
#define TESSERA_ISA_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define TESSERA_HAS_ISA_CLONES 0
#define TESSERA_ISA_CLONES
#endif

namespace tessera {

// The clones this CPU runs: "avx2" or "baseline" (the name `--stats-json` reports as "isa").
// The same test GCC's loader-time choice makes; thread-safe, no allocation.
inline const char* isaClonesName() {
#if TESSERA_HAS_ISA_CLONES
  return __builtin_cpu_supports("avx2") ? "avx2" : "baseline";
#else
  return "baseline";
#endif
}

}  // namespace tessera
