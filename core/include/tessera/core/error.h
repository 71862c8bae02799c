// Error types of the renderer. InputError = the user's input is wrong (exit code 2);
// anything else escaping to main is an internal error (exit code 1).
#pragma once

#include <stdexcept>
#include <string>

namespace tessera {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tessera
