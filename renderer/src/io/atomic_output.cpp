// writeAtomically and its helpers: temporary names, removal of stale temporary files, the
// registry of files in progress a signal handler may remove, and the checks of output paths.
#include "tessera/renderer/io/atomic_output.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "output_file.h"
#include "tessera/core/error.h"

namespace tessera {

namespace {

namespace fs = std::filesystem;

// Temporary files being written, for removeTemporaryFilesInProgress. A slot is claimed with
// `used`, its path copied, then published with `ready`; the handler reads only ready slots.
// Paths longer than a slot are not registered (the OS refuses such paths anyway).
struct TempSlot {
  std::atomic<bool> used{false};
  std::atomic<bool> ready{false};
  char path[4096] = {};
};
static_assert(std::atomic<bool>::is_always_lock_free);
std::array<TempSlot, 8> gTempSlots;

class TempRegistration {
 public:
  explicit TempRegistration(const std::string& path) {
    if (path.size() >= sizeof(TempSlot::path)) return;
    for (TempSlot& s : gTempSlots) {
      if (s.used.exchange(true, std::memory_order_acquire)) continue;
      std::memcpy(s.path, path.c_str(), path.size() + 1);
      s.ready.store(true, std::memory_order_release);
      slot_ = &s;
      return;
    }
  }
  ~TempRegistration() {
    if (!slot_) return;
    slot_->ready.store(false, std::memory_order_release);
    slot_->used.store(false, std::memory_order_release);
  }
  TempRegistration(const TempRegistration&) = delete;
  TempRegistration& operator=(const TempRegistration&) = delete;

 private:
  TempSlot* slot_ = nullptr;
};

std::string shown(const std::string& path) {
  return excerptForMessage(path);
}

fs::path directoryOf(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// "<stem>.tmp-" and the extension around the PID of a temporary file of `target`.
struct TempName {
  std::string prefix, suffix;
  std::string with(long pid) const { return prefix + std::to_string(pid) + suffix; }
};

TempName tempNameOf(const fs::path& target) {
  TempName n;
  n.prefix = target.stem().string();
  n.prefix.insert(n.prefix.begin(), '.');
  n.prefix.append(".tmp-");
  n.suffix = target.extension().string();
  return n;
}

// The PID in `name` if it is a temporary file of the target `n` describes, else -1.
long pidOfTempName(const std::string& name, const TempName& n) {
  if (name.size() <= n.prefix.size() + n.suffix.size() ||
      name.compare(0, n.prefix.size(), n.prefix) != 0 ||
      name.compare(name.size() - n.suffix.size(), n.suffix.size(), n.suffix) != 0) {
    return -1;
  }
  const std::string digits =
      name.substr(n.prefix.size(), name.size() - n.prefix.size() - n.suffix.size());
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  return std::stol(digits);
}

// Removes the temporary files of `target` left by processes that no longer exist (a process
// killed with SIGKILL cannot remove its own). A PID that exists again, whoever it belongs to,
// keeps its file: it may be another render writing the same output right now.
void removeStaleTempFiles(const fs::path& dir, const TempName& name) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = pidOfTempName(it->path().filename().string(), name);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

}  // namespace

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
  checkOutputPath(path);
  const fs::path target(path);
  const fs::path dir = directoryOf(target);
  const TempName name = tempNameOf(target);
  removeStaleTempFiles(dir, name);
  const std::string temp = (dir / name.with(::getpid())).string();
  const TempRegistration registration(temp);
  try {
    write(temp);
  } catch (...) {
    ::unlink(temp.c_str());
    throw;
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;  // before unlink, which may set errno again
    ::unlink(temp.c_str());
    throw InputError(shown(path) + ": cannot replace output file: " + std::strerror(error));
  }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  writeAtomically(path, [&](const std::string& temp) {
    OutputFile file(temp, path);
    file.write(bytes.data(), bytes.size());
    file.close();
  });
}

void checkOutputPath(const std::string& path) {
  if (path.empty()) throw InputError("an output path is empty");
  const fs::path target(path);
  struct stat st {};
  if (!target.has_filename() || (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)))
    throw InputError(shown(path) + ": " + std::strerror(EISDIR));
  const fs::path dir = directoryOf(target);
  int error = 0;
  if (::stat(dir.c_str(), &st) != 0) {
    error = errno;
  } else if (!S_ISDIR(st.st_mode)) {
    error = ENOTDIR;
  } else {
    // Creating the temporary file is the one test that also holds for root (who may write
    // anywhere the permissions say no), read-only mounts and pseudo file systems like /proc.
    const std::string probe = (dir / tempNameOf(target).with(::getpid())).string();
    const TempRegistration registration(probe);
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      ::unlink(probe.c_str());
    } else if (errno != EEXIST) {  // EEXIST: a leftover of ours, overwritten when writing
      error = errno;
    }
  }
  if (error != 0) {
    throw InputError(shown(path) + ": cannot write in output directory '" + shown(dir.string()) +
                     "': " + std::strerror(error));
  }
}

void removeTemporaryFilesInProgress() noexcept {
  for (TempSlot& s : gTempSlots) {
    if (s.ready.load(std::memory_order_acquire)) ::unlink(s.path);
  }
}

}  // namespace tessera
