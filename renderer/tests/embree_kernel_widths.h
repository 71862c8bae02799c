// The Embree kernel widths the ray-tracing tests run on, as a GoogleTest parameter: "" = the
// widest kernels this CPU has; the others force narrower ones (Embree falls back to the widest
// available when a CPU lacks the one asked for). The value is EmbreeScene's device config.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace tessera::test {

inline auto embreeKernelWidths() {
  return ::testing::Values(std::string(), std::string("isa=avx2"), std::string("isa=sse4.2"));
}

// Test-name suffix of a kernel width: native, avx2, sse42.
inline std::string embreeKernelWidthName(const ::testing::TestParamInfo<std::string>& info) {
  return info.param.empty()                  ? std::string("native")
         : info.param.substr(4, 4) == "sse4" ? std::string("sse42")
                                             : info.param.substr(4);
}

}  // namespace tessera::test
