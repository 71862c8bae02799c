// OutputFile: POSIX writes that report the OS's reason for every failure.
#include "output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "tessera/core/error.h"

namespace tessera {

OutputFile::OutputFile(const std::string& path, std::string shownAs)
    : shownAs_(std::move(shownAs)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) fail(errno);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  if (buffer_.size() + size > kBufferBytes) flushBuffer();
  if (size >= kBufferBytes) {
    writeAll(p, size);
  } else {
    buffer_.insert(buffer_.end(), p, p + size);
  }
  position_ += size;
}

void OutputFile::writeAll(const char* p, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    if (n == 0) fail(EIO);  // a regular file never accepts nothing; do not spin
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void OutputFile::flushBuffer() {
  writeAll(buffer_.data(), buffer_.size());
  buffer_.clear();  // keeps the capacity for the next writes
}

void OutputFile::seek(std::uint64_t offset) {
  flushBuffer();
  if (::lseek(fd_, static_cast<off_t>(offset), SEEK_SET) < 0) fail(errno);
  position_ = offset;
}

void OutputFile::close() {
  flushBuffer();
  const int fd = std::exchange(fd_, -1);
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: a file that cannot sync (a pipe)
    const int error = errno;
    ::close(fd);
    fail(error);
  }
  if (::close(fd) != 0 && errno != EINTR) fail(errno);
}

void OutputFile::fail(int error) const {
  throw InputError(excerptForMessage(shownAs_) + ": cannot write: " + std::strerror(error));
}

}  // namespace tessera
