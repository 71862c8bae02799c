// The OpenImageIO module's table, loaded on first use (dlopen of libtessera_oiio.so, searched as
// tessera/texturing/image_io.h says). Thread-safe: the first callers wait for one load; later
// calls only read a pointer. A failed load is not retried: every call throws the same
// ImageIoModuleError.
#pragma once

#include <string>

#include "image_io_abi.h"

namespace tessera::tex::detail {

// The module's file name, as the build writes it and the install copies it.
inline constexpr const char* kImageIoModuleName = "libtessera_oiio.so";
// The environment variable that, when set, is the only path tried.
inline constexpr const char* kImageIoModuleVariable = "TESSERA_OIIO_MODULE";

// The table, loading the module on the first call; throws ImageIoModuleError.
const TesseraImageIoTable& imageIoTable();

// The module's last error on this thread, as a string.
std::string imageIoError(const TesseraImageIoTable& table);

}  // namespace tessera::tex::detail
