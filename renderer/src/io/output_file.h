// A file written with POSIX calls, so that every failure reports the OS's own reason
// (ENOSPC, EACCES, EROFS, EIO, ...) as an InputError naming the output the user asked for
// rather than the temporary file actually written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera {

class OutputFile {
 public:
  // Creates or truncates `path`; messages name `shownAs`.
  OutputFile(const std::string& path, std::string shownAs);
  ~OutputFile();  // closes the file if close() was not reached (after an error)
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Small writes are gathered in a buffer (OpenEXR writes a header and each block's table
  // entries a few bytes at a time: hundreds of system calls per image otherwise); a failure may
  // then surface at a later write, seek or close, with the same message.
  void write(const void* data, std::size_t size);
  void seek(std::uint64_t offset);
  std::uint64_t position() const { return position_; }  // including the buffered bytes
  // Writes what is buffered, flushes the data to the disk and closes: a delayed allocation
  // failure shows up here.
  void close();

 private:
  static constexpr std::size_t kBufferBytes = std::size_t(64) << 10;
  void writeAll(const char* p, std::size_t size);
  void flushBuffer();
  [[noreturn]] void fail(int error) const;

  int fd_ = -1;
  std::uint64_t position_ = 0;
  std::vector<char> buffer_;  // bytes written but not yet given to the OS
  std::string shownAs_;
};

}  // namespace tessera
