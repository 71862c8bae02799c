#include "test_support.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tessera/renderer/scene/json_reader.h"
#include "tessera/renderer/scene/scene.h"
#include "tessera/renderer/scene/scene_parser.h"

namespace tessera::test {

Film renderJson(const std::string& json, RenderStats* stats, const std::string& baseDir) {
  const SceneDesc desc = parseScene(parseJsonText(json, "test.json"), "test.json", baseDir);
  Scene scene = buildScene(desc, tex::FilterOptions{});
  RenderStats local;
  return renderScene(scene, stats ? *stats : local);
}

namespace {
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}
}  // namespace

namespace {

CommandResult runShell(const std::string& prefix, const std::vector<std::string>& args) {
  std::string command = prefix + shellQuote(TESSERA_BINARY);
  for (const auto& a : args) {
    command.push_back(' ');
    command.append(shellQuote(a));
  }
  command.append(" 2>&1");
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace

CommandResult runTessera(const std::vector<std::string>& args) {
  return runShell("", args);
}

LimitedResult runTesseraLimited(const std::vector<std::string>& args, const RunLimits& limits) {
  // `timeout` exits 124 after sending the signal; with -s KILL the child dies at once.
  std::string prefix = "timeout -s KILL " + std::to_string(limits.seconds) + " ";
  if (limits.addressSpaceMiB > 0 && !std::getenv("TESSERA_SANITIZE_RUN")) {
    prefix += "prlimit --as=" + std::to_string(limits.addressSpaceMiB << 20) + " -- ";
  }
  LimitedResult result;
  static_cast<CommandResult&>(result) = runShell(prefix, args);
  // timeout reports 124 (timed out) or 128 + 9 when the child was killed.
  if (result.exitCode == 124 || result.exitCode == 137) {
    result.timedOut = true;
    result.exitCode = -1;
  }
  return result;
}

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "tessera-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& content) const {
  const std::string p = file(name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

double luminance(const glm::vec3& c) {
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

}  // namespace tessera::test
