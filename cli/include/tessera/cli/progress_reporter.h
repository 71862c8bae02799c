// Progress of long work on stderr: a bar with ETA when stderr is a terminal, otherwise plain
// lines every 10 %.
#pragma once

#include <chrono>
#include <string>

namespace tessera {

class ProgressReporter {
 public:
  ProgressReporter(std::string label, bool enabled);
  void update(double fraction);  // 0..1, called from one thread at a time
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool terminal_;
  int lastDecile_ = -1;
  int lastWidthDrawn_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace tessera
