// Writing output files (labels: scene-errors, hardening): every output path is checked before
// the render, failing at once with the OS's reason; a failed write or rename names its own
// reason and leaves no temporary file behind, and stale temporary files of dead processes are
// removed. Interrupting a render is in hardening_signals_test.cpp.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/error.h"
#include "tessera/renderer/io/atomic_output.h"
#include "tessera_child.h"
#include "test_support.h"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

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

}  // namespace
}  // namespace tessera::test
