// tesseraVersion(): TESSERA_VERSION comes from CMake's project(VERSION) (renderer/CMakeLists.txt
// sets it on this file only, so a version bump rebuilds one file).
#include "tessera/cli/version.h"

#ifndef TESSERA_VERSION
#error "TESSERA_VERSION must be defined by the build"
#endif

namespace tessera {

const char* tesseraVersion() {
  return TESSERA_VERSION;
}

}  // namespace tessera
