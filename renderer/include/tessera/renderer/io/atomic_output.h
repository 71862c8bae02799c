// Writing an output file so that an existing file is never left half-written: the data goes
// to a temporary file in the same directory, which is renamed over the target only on success.
#pragma once

#include <functional>
#include <string>

namespace tessera {

// Calls write(tempPath); on success renames tempPath to path, otherwise removes tempPath and
// rethrows. The temporary name keeps the target's extension (writers pick formats by it).
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace tessera
