// Small helpers shared by the command-line commands.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tessera {

// Whether the arguments ask for a command's help (`-h` or `--help` anywhere).
bool asksForHelp(const std::vector<std::string>& args);

// A path's extension with its dot, in lower case ("" without one): ".exr", ".png".
std::string extensionOf(const std::string& path);

// Parses a whole-string integer in [lo, hi]; throws InputError "<flag>: expected an integer in
// lo..hi, got '<value>'" otherwise.
long long parseIntegerOption(const std::string& flag, const std::string& value, long long lo,
                             long long hi);

// The environment variable that sets the memory limit when `--max-memory` is not given.
inline constexpr const char* kMaxMemoryVariable = "TESSERA_MAX_MEMORY";

// Parses a memory size: a whole number of bytes; a number (fractions allowed) with a binary
// suffix K, M, G or T (also KB/KiB ...; 1K = 1024, case-insensitive); or a percentage of
// availableMemoryBytes() in (0, 100], e.g. "50%". More than 0 bytes and less than 16 EiB. Throws
// InputError "<source>: expected a memory size ..., got '<value>'" otherwise.
std::uint64_t parseMemorySize(const std::string& source, const std::string& value);

// The memory limit of the control group this process runs in, 0 when there is none: the lowest
// cgroup v2 `memory.max` or v1 `memory.limit_in_bytes` of its group and of every ancestor (a
// container runtime or Slurm's task/cgroup plugin kills a process that goes beyond it). The
// arguments name /proc/self/cgroup and the cgroup mount, for tests. Never throws.
std::uint64_t cgroupMemoryLimitBytes(const std::string& procSelfCgroup = "/proc/self/cgroup",
                                     const std::string& cgroupMount = "/sys/fs/cgroup");
// Physical memory, or the cgroup's memory limit when that is lower; 0 if neither is known.
std::uint64_t availableMemoryBytes();

// The default memory limit of this process: three quarters of availableMemoryBytes() (core's
// defaultMemoryLimit() if it is unknown), or three quarters of the address-space limit
// (RLIMIT_AS, `ulimit -v`, `prlimit --as`) when that is lower, since no allocation beyond it can
// succeed.
std::uint64_t defaultProcessMemoryLimit();

// Sets the process's memory limit (tessera/core/memory_budget.h) from, in this order: the
// `--max-memory` value if given, else $TESSERA_MAX_MEMORY if set and not empty, else
// defaultProcessMemoryLimit(). Returns the limit in bytes.
std::uint64_t applyMemoryLimit(const std::optional<std::string>& maxMemoryOption);

// The help lines of `--max-memory` (two-space indent, option column 23 wide).
std::string maxMemoryHelp();

}  // namespace tessera
