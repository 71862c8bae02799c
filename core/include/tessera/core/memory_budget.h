// The process-wide memory limit Tessera checks *before* each large allocation (film, mesh
// accessors, decoded images, tessellation), so that an input asking for more memory than the
// machine has fails with a clear InputError saying how much it needed, instead of dying in
// std::bad_alloc or being killed by the OOM killer halfway through.
//
// Thread-safety: every function may be called from any thread (the limit is an atomic).
// Allocation: none, except the message string of the error.
// Degenerate input: a byte count that overflows 64 bits while being computed is reported as
// "more than 16 EiB"; use multiplyBytes() to compute sizes so that overflow cannot wrap.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "tessera/core/error.h"

namespace tessera {

inline constexpr std::uint64_t kBytesOverflow = std::numeric_limits<std::uint64_t>::max();

// Physical memory of this machine in bytes (0 when the system does not say).
inline std::uint64_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
}

// The default limit: three quarters of physical memory (8 GiB when unknown).
inline std::uint64_t defaultMemoryLimit() {
  const std::uint64_t physical = physicalMemoryBytes();
  return physical == 0 ? (std::uint64_t{8} << 30) : physical / 4 * 3;
}

namespace detail {
inline std::atomic<std::uint64_t>& memoryLimitStorage() {
  static std::atomic<std::uint64_t> limit{defaultMemoryLimit()};
  return limit;
}
}  // namespace detail

// The current limit in bytes (set by `--max-memory`).
inline std::uint64_t memoryLimit() {
  return detail::memoryLimitStorage().load(std::memory_order_relaxed);
}
inline void setMemoryLimit(std::uint64_t bytes) {
  detail::memoryLimitStorage().store(bytes, std::memory_order_relaxed);
}

// a * b, saturating at kBytesOverflow instead of wrapping.
inline std::uint64_t multiplyBytes(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > kBytesOverflow / a) return kBytesOverflow;
  return a * b;
}
inline std::uint64_t addBytes(std::uint64_t a, std::uint64_t b) {
  return b > kBytesOverflow - a ? kBytesOverflow : a + b;
}

// "1.5 GiB", "640 MiB", "12 KiB", "100 bytes".
inline std::string formatBytes(std::uint64_t bytes) {
  if (bytes == kBytesOverflow) return "more than 16 EiB";
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 6) {
    value /= 1024.0;
    ++unit;
  }
  char text[48];
  if (unit == 0) {
    std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(text, sizeof text, value < 10.0 ? "%.1f %s" : "%.0f %s", value, units[unit]);
  }
  return text;
}

// Throws InputError "<what> needs <bytes>, more than the memory limit of <limit> (set with
// --max-memory)" when `bytes` exceeds the limit. `what` names the input, e.g.
// "scene.json: camera.resolution: the film (32768 x 32768, 5 AOVs)".
inline void requireMemory(std::uint64_t bytes, const std::string& what) {
  const std::uint64_t limit = memoryLimit();
  if (bytes <= limit) return;
  throw InputError(what + " needs " + formatBytes(bytes) + ", more than the memory limit of " +
                   formatBytes(limit) + " (set with --max-memory)");
}

}  // namespace tessera
