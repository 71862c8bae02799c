// InputFile: one private temporary folder per process, removed with the object.
#include "fuzz_input_file.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace tessera::fuzz {

InputFile::InputFile(std::string name) {
  const char* base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : nullptr;
  if (base == nullptr) base = std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp";
  std::string pattern = std::string(base) + "/tessera-fuzz-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("cannot create " + pattern);
  folder_ = buffer.data();
  path_ = folder_ + "/" + name;
}

InputFile::~InputFile() {
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

const std::string& InputFile::write(const uint8_t* data, std::size_t size) {
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path_);
  return path_;
}

}  // namespace tessera::fuzz
