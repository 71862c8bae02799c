// Finding and opening the OpenImageIO module: each candidate path in turn, its entry point
// checked for the ABI version this library was built with.
#include "image_io_module.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "tessera/texturing/image_io.h"

namespace tessera::tex::detail {
namespace {

namespace fs = std::filesystem;

// An object of this library, whose address dladdr maps to the file that contains it.
const char kAnchor = 0;

struct ModuleState {
  const TesseraImageIoTable* table = nullptr;
  std::string error;  // why it could not be loaded
};

// The directory of the program or shared library this code is linked into: /proc/self/exe for
// the main program (whose dladdr name is only argv[0]), the loaded path for a shared library.
fs::path ownDirectory() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(&kAnchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0) return {};
  std::error_code ec;
  fs::path file = (map == nullptr || map->l_name == nullptr || map->l_name[0] == '\0')
                      ? fs::read_symlink("/proc/self/exe", ec)
                      : fs::path(map->l_name);
  if (ec || file.empty()) return {};
  const fs::path resolved = fs::weakly_canonical(file, ec);
  return (ec ? file : resolved).parent_path();
}

// The paths tried, in order. A bare file name lets the dynamic loader search (RUNPATH of the
// program, LD_LIBRARY_PATH, the system's directories).
std::vector<std::string> candidates() {
  const char* variable = std::getenv(kImageIoModuleVariable);
  if (variable != nullptr && variable[0] != '\0') return {variable};
  std::vector<std::string> paths;
  const fs::path dir = ownDirectory();
  if (!dir.empty()) {
    paths.push_back((dir / kImageIoModuleName).string());
    paths.push_back((dir.parent_path() / "lib" / kImageIoModuleName).string());
    const fs::path libdir = dir.parent_path() / TESSERA_INSTALL_LIBDIR / kImageIoModuleName;
    if (libdir.string() != paths.back()) paths.push_back(libdir.string());
  }
  paths.push_back(kImageIoModuleName);
  paths.push_back((fs::path(TESSERA_INSTALL_FULL_LIBDIR) / kImageIoModuleName).string());
  return paths;
}

// The table of the module at `path`, or null with `why` set.
const TesseraImageIoTable* open(const std::string& path, std::string& why) {
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    why = reason ? reason : "dlopen failed";
    return nullptr;
  }
  auto entry = reinterpret_cast<TesseraImageIoEntry>(dlsym(handle, TESSERA_IMAGE_IO_ENTRY));
  const TesseraImageIoTable* table = entry ? entry(TESSERA_IMAGE_IO_ABI_VERSION) : nullptr;
  if (table == nullptr || table->abiVersion != TESSERA_IMAGE_IO_ABI_VERSION ||
      table->tableSize < sizeof(TesseraImageIoTable)) {
    why = entry ? "its interface is not version " + std::to_string(TESSERA_IMAGE_IO_ABI_VERSION)
                : std::string("no entry point ") + TESSERA_IMAGE_IO_ENTRY;
    dlclose(handle);
    return nullptr;
  }
  return table;  // never closed: OpenImageIO stays loaded until the process exits
}

void load(ModuleState& state) {
  std::string tried;
  for (const std::string& path : candidates()) {
    std::string why;
    state.table = open(path, why);
    if (state.table != nullptr) return;
    tried += "\n  " + path + ": " + why;
  }
  state.error = std::string("cannot load the OpenImageIO module ") + kImageIoModuleName +
                " (needed to read images and write PNG); tried:" + tried + "\n  (set " +
                kImageIoModuleVariable + " to its path)";
}

}  // namespace

const TesseraImageIoTable& imageIoTable() {
  static ModuleState state;
  static std::once_flag once;
  std::call_once(once, [] { load(state); });
  if (state.table == nullptr) throw ImageIoModuleError(state.error);
  return *state.table;
}

std::string imageIoError(const TesseraImageIoTable& table) {
  const char* message = table.lastError();
  return message ? message : "";
}

}  // namespace tessera::tex::detail
