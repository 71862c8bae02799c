#include "tessera/cli/cli_args.h"

#include <stdexcept>

#include "tessera/core/error.h"

namespace tessera {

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

}  // namespace tessera
