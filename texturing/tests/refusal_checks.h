// The check the corrupt-file tests share: a load refused with a TextureError that names the
// image and says why, quickly (a corrupt header must not be read for long). Header only;
// GoogleTest assertions, so call it from a test's thread.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>

#include "tessera/texturing/texture.h"

namespace tessera::tex::testing {

// Expects `load` to throw a TextureError naming `name` and containing `expected`, within 2 s.
inline void expectRefused(const std::function<void()>& load, const std::string& name,
                          const std::string& expected) {
  const auto start = std::chrono::steady_clock::now();
  try {
    load();
    ADD_FAILURE() << "expected a TextureError";
  } catch (const TextureError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(name + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

}  // namespace tessera::tex::testing
