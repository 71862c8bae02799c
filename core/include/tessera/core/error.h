// Error types of the renderer. InputError = the user's input is wrong (exit code 2);
// anything else escaping to main is an internal error (exit code 1).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace tessera {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A user-supplied value as it may appear in a message: at most `maxChars` bytes, longer ones
// cut with "... (N bytes)" so that a 50 MB string never floods the terminal.
inline std::string excerptForMessage(std::string_view value, std::size_t maxChars = 100) {
  if (value.size() <= maxChars) return std::string(value);
  return std::string(value.substr(0, maxChars)) + "... (" + std::to_string(value.size()) +
         " bytes)";
}

}  // namespace tessera
