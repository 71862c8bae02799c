// Option parsing shared by the commands: bounded integers and memory sizes.
#include "tessera/cli/cli_args.h"

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tessera/core/error.h"
#include "tessera/core/memory_budget.h"

namespace tessera {

bool asksForHelp(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "-h" || a == "--help") return true;
  return false;
}

std::string extensionOf(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

namespace {

// 1, 2^10, 2^20, 2^30 or 2^40 for "", "B", "K", "KB", "KiB", ... "TiB" (any case); 0 otherwise.
std::uint64_t suffixMultiplier(std::string suffix) {
  for (char& c : suffix) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (suffix.empty() || suffix == "b") return 1;
  const std::string units = "kmgt";
  const std::size_t unit = units.find(suffix[0]);
  if (unit == std::string::npos) return 0;
  const std::string rest = suffix.substr(1);
  if (!rest.empty() && rest != "b" && rest != "ib") return 0;
  return std::uint64_t{1} << (10 * (unit + 1));
}

[[noreturn]] void badSize(const std::string& source, const std::string& value,
                          const std::string& why = "") {
  throw InputError(source + ": expected a memory size: bytes, or a number with a K, M, G or T " +
                   "suffix (1K = 1024 bytes), or a percentage of the memory available such as 50%" +
                   (why.empty() ? "" : " (" + why + ")") + ", got '" + excerptForMessage(value) +
                   "'");
}

// The number in a cgroup limit file ("max", a limit of 2^62 or more, or an unreadable file: 0,
// no limit; cgroup v1 writes "no limit" as 2^63 rounded down to a page).
std::uint64_t readCgroupLimit(const std::string& file) {
  std::ifstream in(file);
  std::string text;
  if (!(in >> text) || text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return 0;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value >= (1ull << 62)) return 0;
  return value;
}

// The smallest non-zero of a and b (0 when both are 0).
std::uint64_t smallestLimit(std::uint64_t a, std::uint64_t b) {
  if (a == 0) return b;
  return b == 0 ? a : std::min(a, b);
}

}  // namespace

std::uint64_t cgroupMemoryLimitBytes(const std::string& procSelfCgroup,
                                     const std::string& cgroupMount) {
  std::ifstream in(procSelfCgroup);
  std::uint64_t limit = 0;
  std::string line;
  while (std::getline(in, line)) {
    // "hierarchy-ID:controllers:path"; "0::/path" is the unified (v2) hierarchy.
    const std::size_t first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    std::string path = line.substr(second + 1);
    if (path.empty() || path[0] != '/' || path.find("/..") != std::string::npos) continue;
    const bool unified = line.compare(0, first, "0") == 0 && controllers.empty();
    bool memory = false;
    std::istringstream names(controllers);
    for (std::string name; std::getline(names, name, ',');) memory = memory || name == "memory";
    if (!unified && !memory) continue;
    const std::string base = cgroupMount + (unified ? "" : "/memory");
    const std::string file = unified ? "/memory.max" : "/memory.limit_in_bytes";
    // The group and each of its ancestors up to the root: any of them may hold the limit. In a
    // container the group's path is often not visible, and the mount's root is the group.
    for (;;) {
      limit = smallestLimit(limit, readCgroupLimit(base + (path == "/" ? "" : path) + file));
      if (path == "/") break;
      path = path.substr(0, std::max<std::size_t>(path.rfind('/'), 1));
    }
  }
  return limit;
}

std::uint64_t availableMemoryBytes() {
  return smallestLimit(physicalMemoryBytes(), cgroupMemoryLimitBytes());
}

long long parseIntegerOption(const std::string& flag, const std::string& value, long long lo,
                             long long hi) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || v < lo || v > hi) {
    throw InputError(flag + ": expected an integer in " + std::to_string(lo) + ".." +
                     std::to_string(hi) + ", got '" + excerptForMessage(value) + "'");
  }
  return v;
}

std::uint64_t parseMemorySize(const std::string& source, const std::string& value) {
  // The number: digits, optionally a fraction (no sign, exponent, spaces or hex).
  std::size_t end = 0;
  while (end < value.size() && std::isdigit(static_cast<unsigned char>(value[end]))) ++end;
  const std::size_t digits = end;
  if (end < value.size() && value[end] == '.') {
    ++end;
    while (end < value.size() && std::isdigit(static_cast<unsigned char>(value[end]))) ++end;
  }
  if (digits == 0 || end == digits + 1) badSize(source, value);
  const std::string number = value.substr(0, end), suffix = value.substr(end);
  const double amount = std::strtod(number.c_str(), nullptr);
  double bytes = 0.0;
  if (suffix == "%") {
    if (!(amount > 0.0 && amount <= 100.0)) badSize(source, value, "a percentage in (0, 100]");
    const std::uint64_t available = availableMemoryBytes();
    if (available == 0) badSize(source, value, "this system does not report its physical memory");
    bytes = static_cast<double>(available) * (amount / 100.0);
  } else {
    const std::uint64_t multiplier = suffixMultiplier(suffix);
    if (multiplier == 0) badSize(source, value);
    if (digits == number.size()) {  // a whole number: exact, in integers
      errno = 0;
      const unsigned long long whole = std::strtoull(number.c_str(), nullptr, 10);
      const std::uint64_t result = multiplyBytes(whole, multiplier);
      if (errno == ERANGE || result == kBytesOverflow) badSize(source, value, "less than 16 EiB");
      if (result == 0) badSize(source, value, "more than 0 bytes");
      return result;
    }
    if (multiplier == 1) badSize(source, value, "whole bytes");
    bytes = amount * static_cast<double>(multiplier);
  }
  // 2^64 is exactly representable: anything at or above it does not fit.
  if (!(bytes < 18446744073709551616.0)) badSize(source, value, "less than 16 EiB");
  const auto result = static_cast<std::uint64_t>(bytes);
  if (result == 0) badSize(source, value, "more than 0 bytes");
  return result;
}

std::uint64_t defaultProcessMemoryLimit() {
  const std::uint64_t available = availableMemoryBytes();
  std::uint64_t limit = available == 0 ? defaultMemoryLimit() : available / 4 * 3;
  rlimit addressSpace{};
  if (getrlimit(RLIMIT_AS, &addressSpace) == 0 && addressSpace.rlim_cur != RLIM_INFINITY)
    limit = std::min<std::uint64_t>(limit, addressSpace.rlim_cur / 4 * 3);
  return limit;
}

std::uint64_t applyMemoryLimit(const std::optional<std::string>& maxMemoryOption) {
  std::uint64_t limit = defaultProcessMemoryLimit();
  if (maxMemoryOption) {
    limit = parseMemorySize("--max-memory", *maxMemoryOption);
  } else if (const char* env = std::getenv(kMaxMemoryVariable); env && *env) {
    limit = parseMemorySize(kMaxMemoryVariable, env);
  }
  setMemoryLimit(limit);
  return limit;
}

std::string maxMemoryHelp() {
  return "  --max-memory SIZE      memory limit, checked before large allocations: bytes, K/M/G/T\n"
         "                         (1K = 1024) or a % of the memory available; default: $" +
         std::string(kMaxMemoryVariable) +
         ",\n"
         "                         else 75% of the memory available: physical memory, the\n"
         "                         cgroup's memory limit or ulimit -v, whichever is lowest\n";
}

}  // namespace tessera
