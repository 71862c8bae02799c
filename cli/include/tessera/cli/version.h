// The Tessera version (the CMake project version), for --version and cache keys.
#pragma once

namespace tessera {

const char* tesseraVersion();

}  // namespace tessera
