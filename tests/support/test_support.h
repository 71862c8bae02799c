// Helpers shared by the renderer's integration tests.
#pragma once

#include <string>
#include <vector>

#include "tessera/renderer/render/film.h"
#include "tessera/renderer/render/render_job.h"

namespace tessera::test {

// Parses and renders a scene given as JSON text (relative paths resolve against baseDir).
Film renderJson(const std::string& json, RenderStats* stats = nullptr,
                const std::string& baseDir = "");

struct CommandResult {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};
// Runs the tessera binary with the given arguments (each is shell-quoted).
CommandResult runTessera(const std::vector<std::string>& args);

// Bounds for a run of the binary that must neither hang nor exhaust memory.
struct RunLimits {
  int seconds = 60;                        // wall-clock; killed (SIGKILL) after this
  unsigned long long addressSpaceMiB = 0;  // RLIMIT_AS for the process; 0 = unlimited
};
// Like runTessera(), inside `timeout` and `prlimit`. A killed run reports exitCode -1 and
// timedOut. Under sanitizers (TESSERA_SANITIZE_RUN set), which reserve terabytes of address
// space, the address-space limit is not applied.
struct LimitedResult : CommandResult {
  bool timedOut = false;
};
LimitedResult runTesseraLimited(const std::vector<std::string>& args, const RunLimits& limits);

// A fresh temporary directory, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::string write(const std::string& name, const std::string& content) const;

 private:
  std::string path_;
};

double luminance(const glm::vec3& c);

}  // namespace tessera::test
