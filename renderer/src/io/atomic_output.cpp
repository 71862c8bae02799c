#include "tessera/renderer/io/atomic_output.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "tessera/core/error.h"

namespace tessera {

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(path + ": output directory does not exist");
  // ".<stem>.tmp-<pid><ext>", built by appending (GCC 12 warns falsely on "." + string).
  std::string name = target.stem().string();
  name.insert(name.begin(), '.');
  name.append(".tmp-").append(std::to_string(::getpid())).append(target.extension().string());
  const fs::path temp = dir / name;
  try {
    write(temp.string());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot replace output file: " + ec.message());
  }
}

}  // namespace tessera
