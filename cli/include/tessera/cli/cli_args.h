// Small helpers shared by the command-line commands.
#pragma once

#include <string>

namespace tessera {

// Parses a whole-string integer in [lo, hi]; throws InputError "<flag>: expected an integer in
// lo..hi, got '<value>'" otherwise.
long long parseIntegerOption(const std::string& flag, const std::string& value, long long lo,
                             long long hi);

}  // namespace tessera
