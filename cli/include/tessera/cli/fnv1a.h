// 64-bit FNV-1a: a small, stable (across builds and platforms) non-cryptographic hash, used to
// name cache files and to detect changed input files. Not for anything adversarial.
#pragma once

#include <cstdint>
#include <string_view>

namespace tessera {

inline constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ull;

// Continues hash `h` over `data` (start with kFnv1aOffset; feed a file in chunks).
constexpr std::uint64_t fnv1a(std::string_view data, std::uint64_t h = kFnv1aOffset) {
  for (unsigned char c : data) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace tessera
