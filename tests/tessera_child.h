// The tessera binary run in the background for the signal and output-file tests: its output
// read through a pipe while it runs, signals sent to it, its exit status awaited; and the
// temporary files (".NAME.tmp-PID.ext") an interrupted write could leave. Not thread-safe: one
// test thread drives a Child. POSIX only.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace tessera::test {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The tessera binary running in the background, its stdout and stderr read through a pipe.
class Child {
 public:
  // `fileSizeLimit` > 0: RLIMIT_FSIZE in bytes, with SIGXFSZ ignored so that writes past it
  // fail with EFBIG instead of killing the process.
  explicit Child(const std::vector<std::string>& args, rlim_t fileSizeLimit = 0) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    std::vector<std::string> all{TESSERA_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::dup2(fds[1], STDERR_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::signal(SIGINT, SIG_DFL);  // not inherited as ignored from whoever started the test
      ::signal(SIGTERM, SIG_DFL);
      if (fileSizeLimit > 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{fileSizeLimit, fileSizeLimit};
        ::setrlimit(RLIMIT_FSIZE, &limit);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~Child() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }

  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  // Reads output until it contains `needle` (true) or `seconds` pass (false).
  bool waitForOutput(const std::string& needle, double seconds) {
    const auto start = Clock::now();
    while (output_.find(needle) == std::string::npos) {
      if (secondsSince(start) > seconds || readSome(50) == kEnd) return false;
    }
    return true;
  }

  // Waits until the process catches SIGINT (its handler is installed: /proc/PID/status).
  bool waitForHandler(double seconds) {
    const auto start = Clock::now();
    while (secondsSince(start) < seconds) {
      std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
      for (std::string line; std::getline(status, line);) {
        if (line.rfind("SigCgt:", 0) == 0 &&
            (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1) & 1))
          return true;
      }
      readSome(10);
    }
    return false;
  }

  // The exit status once the process has exited, within `seconds`; nullopt if it has not (or
  // died of a signal).
  std::optional<int> waitForExit(double seconds) {
    const auto start = Clock::now();
    while (!status_ && secondsSince(start) < seconds) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = status;
      } else {
        readSome(10);
      }
    }
    while (readSome(0) == kRead) {
    }
    if (!status_ || !WIFEXITED(*status_)) return std::nullopt;
    return WEXITSTATUS(*status_);
  }

 private:
  enum ReadResult { kNothing, kRead, kEnd };
  // Reads what arrives within `ms` milliseconds.
  ReadResult readSome(int ms) {
    pollfd p{out_, POLLIN, 0};
    if (::poll(&p, 1, ms) <= 0) return kNothing;
    char buffer[4096];
    const ssize_t n = ::read(out_, buffer, sizeof buffer);
    if (n <= 0) return kEnd;
    output_.append(buffer, static_cast<std::size_t>(n));
    return kRead;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  std::string output_;
  std::optional<int> status_;
};

// Temporary files (".NAME.tmp-PID.ext") in `dir`.
inline std::vector<std::string> tempFilesIn(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) found.push_back(name);
  }
  return found;
}

}  // namespace tessera::test
