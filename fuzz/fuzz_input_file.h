// The fuzz targets' way into the file-based loaders (OBJ, glTF): each input is written to a file
// in a private temporary folder (on /dev/shm when it exists, so it stays in memory) and loaded
// by its path, through exactly the code `tessera render` runs, pre-checks of the file included.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tessera::fuzz {

class InputFile {
 public:
  // `name` is the file's name inside the folder (its extension matters to some loaders).
  explicit InputFile(std::string name);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Replaces the file's content with the input and returns its path.
  const std::string& write(const uint8_t* data, std::size_t size);

 private:
  std::string folder_;
  std::string path_;
};

}  // namespace tessera::fuzz
