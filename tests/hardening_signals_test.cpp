// Interrupting a render and writing output files (labels: scene-errors, hardening): SIGINT and
// SIGTERM write the samples so far as a valid EXR and exit 130/143, a second signal exits at
// once without a file, a signal while loading writes nothing, no temporary file is left
// behind, stale ones of dead processes are removed, and every output path is checked before
// the render with the OS's reason for a failure.
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tessera/cli/default_scene.h"
#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"
#include "test_support.h"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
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
std::vector<std::string> tempFilesIn(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) found.push_back(name);
  }
  return found;
}

// The default scene small and with many samples: about 20 s at full spp on two loaded cores,
// in passes of 16 samples that take a fraction of a second each.
std::vector<std::string> longRender(const std::string& out) {
  return {"render", "-o", out, "--spp", "4096", "--resolution", "64x64", "--threads", "2"};
}

struct ExrContents {
  int sppReached = -1, sppRequested = -1, interrupted = -1;
  std::vector<std::string> channels;
  std::vector<float> pixels;
};

ExrContents readExr(const std::string& path) {
  ExrContents c;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return c;
  const OIIO::ImageSpec& spec = in->spec();
  c.sppReached = spec.get_int_attribute("tessera:spp_reached", -1);
  c.sppRequested = spec.get_int_attribute("tessera:spp_requested", -1);
  c.interrupted = spec.get_int_attribute("tessera:interrupted", -1);
  c.channels = spec.channelnames;
  c.pixels.resize(spec.image_pixels() * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, c.pixels.data()))
    c.pixels.clear();
  return c;
}

// Runs a long render, interrupts it with `sig` once it renders and checks what it wrote.
void interruptAndCheck(int sig, int expectedStatus) {
  TempDir dir;
  const std::string out = dir.file("out.exr");
  std::vector<std::string> args = longRender(out);
  args.insert(args.end(), {"--stats-json", dir.file("stats.json")});
  Child child(args);
  ASSERT_TRUE(child.waitForOutput("rendering 64x64", 30)) << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(child.pid(), sig), 0);
  const auto signalled = Clock::now();
  const std::optional<int> status = child.waitForExit(10);
  const double stopSeconds = secondsSince(signalled);
  ASSERT_TRUE(status.has_value()) << child.output();
  EXPECT_EQ(*status, expectedStatus) << child.output();
  EXPECT_LT(stopSeconds, 2.0) << "the render took too long to stop";
  EXPECT_NE(child.output().find("interrupted: wrote "), std::string::npos) << child.output();
  EXPECT_NE(child.output().find(" of 4096 samples per pixel to " + out), std::string::npos)
      << child.output();

  const ExrContents exr = readExr(out);
  EXPECT_EQ(exr.interrupted, 1);
  EXPECT_EQ(exr.sppRequested, 4096);
  EXPECT_GT(exr.sppReached, 0);
  EXPECT_LT(exr.sppReached, 4096);
  EXPECT_EQ(exr.sppReached % 16, 0) << "whole passes of 16 samples";
  for (const char* channel : {"R", "G", "B", "albedo.R", "normal.X", "depth.Z"}) {
    EXPECT_NE(std::find(exr.channels.begin(), exr.channels.end(), channel), exr.channels.end())
        << "missing channel " << channel;
  }
  ASSERT_FALSE(exr.pixels.empty());
  EXPECT_TRUE(
      std::all_of(exr.pixels.begin(), exr.pixels.end(), [](float v) { return std::isfinite(v); }));
  EXPECT_TRUE(std::any_of(exr.pixels.begin(), exr.pixels.end(), [](float v) { return v > 0; }));
  std::ifstream stats(dir.file("stats.json"));
  const std::string json((std::istreambuf_iterator<char>(stats)), {});
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"spp\": " + std::to_string(exr.sppReached) + ","), std::string::npos)
      << json;
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(RenderInterrupt, SigintWritesTheSamplesSoFar) {
  interruptAndCheck(SIGINT, 130);
}

TEST(RenderInterrupt, SigtermWritesTheSamplesSoFar) {
  interruptAndCheck(SIGTERM, 143);
}

TEST(RenderInterrupt, SecondSignalExitsAtOnceWithoutAFile) {
  TempDir dir;
  const std::string out = dir.file("out.exr");
  Child child(longRender(out));
  ASSERT_TRUE(child.waitForOutput("rendering 64x64", 30)) << child.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // Two different signals, as two SIGINTs sent at once would merge into one pending signal.
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  ASSERT_EQ(::kill(child.pid(), SIGTERM), 0);
  const auto signalled = Clock::now();
  const std::optional<int> status = child.waitForExit(10);
  ASSERT_TRUE(status.has_value()) << child.output();
  // The two signals can be handled by two threads at once, so either may be the second: the
  // status is that of the one handled second.
  EXPECT_TRUE(*status == 130 || *status == 143) << *status << ": " << child.output();
  EXPECT_LT(secondsSince(signalled), 1.0);
  EXPECT_NE(child.output().find("interrupted again"), std::string::npos) << child.output();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(RenderInterrupt, SignalWhileLoadingExitsWithoutWriting) {
  TempDir dir;
  // Building a sphere of four million triangles (and its BVH) takes seconds before the first
  // sample.
  const std::string scene = dir.write("slow.json", R"({
    "camera": {"type": "perspective", "position": [0, 0, 5], "look_at": [0, 0, 0],
               "fov_y": 40, "resolution": [32, 32]},
    "render": {"spp": 64},
    "materials": {"m": {"type": "diffuse", "base_color": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "sphere", "material": "m", "segments": 2048, "rings": 1024}],
    "lights": [{"type": "environment", "radiance": [1, 1, 1]}]})");
  Child child({"render", scene, "-o", dir.file("out.exr")});
  ASSERT_TRUE(child.waitForHandler(20));
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  const auto signalled = Clock::now();
  const std::optional<int> status = child.waitForExit(10);
  ASSERT_TRUE(status.has_value()) << child.output();
  EXPECT_EQ(*status, 130) << child.output();
  EXPECT_LT(secondsSince(signalled), 1.0);
  EXPECT_EQ(child.output().find("rendering 32x32"), std::string::npos) << child.output();
  EXPECT_NE(child.output().find("nothing written"), std::string::npos) << child.output();
  EXPECT_FALSE(fs::exists(dir.file("out.exr")));
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

// A bad output path fails at once: exit 2 naming it with the OS's reason, without starting the
// render (of the default scene at a million samples per pixel, which would take hours). The
// time bound leaves room for a slow start of the program on a loaded machine.
void expectRejectedBeforeRendering(const std::vector<std::string>& extraArgs,
                                   const std::string& expected) {
  std::vector<std::string> args{"render", "--spp", "1000000"};
  args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  const auto start = Clock::now();
  const LimitedResult r = runTesseraLimited(args, {30, 4096});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_LT(secondsSince(start), 15.0);
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rendering 640x400"), std::string::npos) << r.output;
}

TEST(OutputPaths, OutputThatIsADirectory) {
  TempDir dir;
  fs::create_directory(dir.file("out"));
  expectRejectedBeforeRendering({"-o", dir.file("out")}, dir.file("out") + ": Is a directory");
  fs::create_directory(dir.file("image.exr"));
  expectRejectedBeforeRendering({"-o", dir.file("image.exr")},
                                dir.file("image.exr") + ": Is a directory");
}

std::string missingDirectoryReason(const TempDir& dir) {
  return "cannot write in output directory '" + dir.file("missing") +
         "': No such file or directory";
}

TEST(OutputPaths, OutputIntoAMissingDirectory) {
  TempDir dir;
  const std::string out = dir.file("missing/out.exr");
  expectRejectedBeforeRendering({"-o", out}, out + ": " + missingDirectoryReason(dir));
}

TEST(OutputPaths, StatsJsonIntoAMissingDirectory) {
  TempDir dir;
  const std::string stats = dir.file("missing/stats.json");
  expectRejectedBeforeRendering({"-o", dir.file("out.exr"), "--stats-json", stats},
                                stats + ": " + missingDirectoryReason(dir));
  EXPECT_FALSE(fs::exists(dir.file("out.exr")));
}

TEST(OutputPaths, LodPngIntoAMissingDirectory) {
  TempDir dir;
  const std::string lod = dir.file("missing/lod.png");
  expectRejectedBeforeRendering({"-o", dir.file("out.exr"), "--lod-png", lod},
                                lod + ": " + missingDirectoryReason(dir));
}

TEST(OutputPaths, PreviewPngThatIsADirectory) {
  TempDir dir;
  fs::create_directory(dir.file("out.png"));  // where --preview would write
  expectRejectedBeforeRendering({"-o", dir.file("out.exr"), "--preview"},
                                dir.file("out.png") + ": Is a directory");
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(OutputPaths, DirectoryThatIsAFile) {
  TempDir dir;
  dir.write("file", "");
  expectRejectedBeforeRendering({"-o", dir.file("file/out.exr")},
                                "'" + dir.file("file") + "': Not a directory");
}

TEST(OutputPaths, UnwritableDirectory) {
  // /proc refuses new files even to root, whom permission bits do not stop.
  expectRejectedBeforeRendering({"-o", "/proc/tessera-out.exr"},
                                "/proc/tessera-out.exr: cannot write in output directory '/proc'");
}

TEST(OutputPaths, ReadOnlyDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a 0555 directory anyway";
  TempDir dir;
  const std::string ro = dir.file("ro");
  fs::create_directory(ro);
  ::chmod(ro.c_str(), 0555);
  expectRejectedBeforeRendering({"-o", ro + "/out.exr"}, "Permission denied");
  ::chmod(ro.c_str(), 0755);
}

TEST(OutputPaths, FailedWriteGivesTheOsReasonAndLeavesNoTemporaryFile) {
  TempDir dir;
  // The EXR (tens of kilobytes) cannot grow past 4 KiB: write(2) fails with EFBIG.
  Child child(
      {"render", "-o", dir.file("out.exr"), "--spp", "1", "--resolution", "64x64", "--quiet"},
      4096);
  const std::optional<int> status = child.waitForExit(60);
  ASSERT_TRUE(status.has_value()) << child.output();
  EXPECT_EQ(*status, 2) << child.output();
  EXPECT_NE(child.output().find(dir.file("out.exr") + ": cannot write: File too large"),
            std::string::npos)
      << child.output();
  EXPECT_FALSE(fs::exists(dir.file("out.exr")));
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;  // reaped: no process has this PID until the system wraps around
}

TEST(OutputPaths, StaleTemporaryFileOfADeadProcessIsRemoved) {
  TempDir dir;
  const std::string stale = dir.write(".out.tmp-" + std::to_string(deadPid()) + ".exr", "x");
  const std::string alive = dir.write(".out.tmp-" + std::to_string(::getpid()) + ".exr", "x");
  const std::string other = dir.write(".other.tmp-" + std::to_string(deadPid()) + ".exr", "x");
  const LimitedResult r = runTesseraLimited(
      {"render", "-o", dir.file("out.exr"), "--spp", "1", "--resolution", "8x8", "--quiet"},
      {60, 4096});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(fs::exists(stale)) << "left by a process that no longer exists";
  EXPECT_TRUE(fs::exists(alive)) << "its process exists: it may be writing now";
  EXPECT_TRUE(fs::exists(other)) << "a temporary file of another output";
}

TEST(AtomicOutput, FailedRenameGivesItsOwnReasonAndRemovesTheTemporaryFile) {
  TempDir dir;
  const std::string target = dir.file("out.json");
  try {
    // The target becomes a directory while the file is written: rename(2) fails with EISDIR.
    writeAtomically(target, [&](const std::string& temp) {
      std::ofstream(temp) << "{}";
      fs::create_directory(target);
    });
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), target + ": cannot replace output file: Is a directory");
  }
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

TEST(AtomicOutput, WriterErrorAndSignalHandlerRemoveTheTemporaryFile) {
  TempDir dir;
  std::string tempSeen;
  EXPECT_THROW(writeAtomically(dir.file("a.exr"),
                               [&](const std::string& temp) {
                                 std::ofstream(temp) << "partial";
                                 tempSeen = temp;
                                 throw InputError("disk on fire");
                               }),
               InputError);
  EXPECT_FALSE(fs::exists(tempSeen));
  // What a second signal's handler does while a file is written.
  EXPECT_THROW(writeAtomically(dir.file("b.exr"),
                               [&](const std::string& temp) {
                                 std::ofstream(temp) << "partial";
                                 removeTemporaryFilesInProgress();
                                 EXPECT_FALSE(fs::exists(temp));
                               }),
               InputError);  // nothing left to rename
  EXPECT_TRUE(tempFilesIn(dir.path()).empty());
}

// The default scene at 48x32 with `spp` samples; cancelled once the progress passes `cancelAt`.
Film renderCancelled(int spp, int threads, double cancelAt, RenderStats& stats) {
  SceneDesc desc = parseScene(parseJsonText(kDefaultSceneJson, "default"), "default", "");
  desc.camera.width = 48;
  desc.camera.height = 32;
  desc.render.spp = spp;
  desc.render.threads = threads;
  Scene scene = buildScene(desc, tex::FilterOptions{});
  std::atomic<bool> cancel{false};
  RenderControl control;
  control.cancel = &cancel;
  control.progress = [&](double f) {
    if (f >= cancelAt) cancel = true;
  };
  return renderScene(scene, stats, control);
}

bool sameFilm(const Film& a, const Film& b) {
  return a.beauty.size() == b.beauty.size() && a.aovs.size() == b.aovs.size() &&
         std::memcmp(a.beauty.data(), b.beauty.data(), a.beauty.size() * sizeof(glm::vec3)) == 0 &&
         std::memcmp(a.aovs.data(), b.aovs.data(), a.aovs.size() * sizeof(float)) == 0;
}

TEST(RenderCancel, InterruptedFilmHoldsWholePassesWhereverTheRenderStopped) {
  // 64 spp = 4 passes of 6 tiles. Stopped at the end of the first pass, or in the middle of the
  // second on one or two threads: always the first 16 samples of every pixel, bit for bit.
  RenderStats atBoundary, midPass1, midPass2;
  const Film a = renderCancelled(64, 1, 0.25, atBoundary);
  const Film b = renderCancelled(64, 1, 0.3, midPass1);
  const Film c = renderCancelled(64, 2, 0.3, midPass2);
  for (const RenderStats* s : {&atBoundary, &midPass1, &midPass2}) {
    EXPECT_TRUE(s->interrupted);
    EXPECT_EQ(s->spp, 16);
    EXPECT_EQ(s->sppRequested, 64);
    EXPECT_EQ(s->paths, 48u * 32u * 16u);
  }
  EXPECT_TRUE(sameFilm(a, b));
  EXPECT_TRUE(sameFilm(a, c));
  EXPECT_TRUE(
      std::any_of(a.beauty.begin(), a.beauty.end(), [](const glm::vec3& v) { return v.x > 0.0f; }));
}

TEST(RenderCancel, InterruptedInTheLastPassKeepsTheOnesBefore) {
  RenderStats atBoundary, inLastPass;
  const Film a = renderCancelled(64, 2, 0.75, atBoundary);
  const Film b = renderCancelled(64, 2, 0.8, inLastPass);
  EXPECT_EQ(atBoundary.spp, 48);
  EXPECT_EQ(inLastPass.spp, 48);
  EXPECT_TRUE(sameFilm(a, b));
}

TEST(RenderCancel, CancelledInTheFirstPassGivesABlackFilm) {
  RenderStats stats;
  const Film f = renderCancelled(64, 2, 0.0, stats);
  EXPECT_TRUE(stats.interrupted);
  EXPECT_EQ(stats.spp, 0);
  EXPECT_TRUE(std::all_of(f.beauty.begin(), f.beauty.end(),
                          [](const glm::vec3& v) { return v == glm::vec3(0.0f); }));
}

TEST(RenderCancel, PassesKeepTheImageIndependentOfTheThreadCount) {
  RenderStats one, two;
  const Film a = renderCancelled(40, 1, 2.0, one);  // never cancelled: 16 + 16 + 8 samples
  const Film b = renderCancelled(40, 2, 2.0, two);
  EXPECT_FALSE(one.interrupted);
  EXPECT_EQ(one.spp, 40);
  EXPECT_TRUE(sameFilm(a, b));
}

}  // namespace
}  // namespace tessera::test
