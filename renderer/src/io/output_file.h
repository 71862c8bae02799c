// A file written with POSIX calls, so that every failure reports the OS's own reason
// (ENOSPC, EACCES, EROFS, EIO, ...) as an InputError naming the output the user asked for
// rather than the temporary file actually written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tessera {

class OutputFile {
 public:
  // Creates or truncates `path`; messages name `shownAs`.
  OutputFile(const std::string& path, std::string shownAs);
  ~OutputFile();  // closes the file if close() was not reached (after an error)
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, std::size_t size);
  void seek(std::uint64_t offset);
  std::uint64_t position() const { return position_; }
  // Flushes the data to the disk and closes: a delayed allocation failure shows up here.
  void close();

 private:
  [[noreturn]] void fail(int error) const;

  int fd_ = -1;
  std::uint64_t position_ = 0;
  std::string shownAs_;
};

}  // namespace tessera
