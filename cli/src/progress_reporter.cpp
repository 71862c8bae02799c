#include "tessera/cli/progress_reporter.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace tessera {

namespace {
std::string formatSeconds(double s) {
  char buf[32];
  const int total = static_cast<int>(std::lround(s));
  std::snprintf(buf, sizeof buf, "%d:%02d", total / 60, total % 60);
  return buf;
}
}  // namespace

ProgressReporter::ProgressReporter(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

void ProgressReporter::update(double fraction) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (!terminal_) {
    const int decile = static_cast<int>(fraction * 10.0 + 1e-9);
    if (decile == lastDecile_ || decile == 0) return;
    lastDecile_ = decile;
    std::fprintf(stderr, "%s: %3d%% elapsed %s eta %s\n", label_.c_str(), decile * 10,
                 formatSeconds(elapsed).c_str(), formatSeconds(eta).c_str());
    return;
  }
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(fraction * kWidth);
  if (filled == lastWidthDrawn_ && std::chrono::duration<double>(now - lastDraw_).count() < 0.25)
    return;
  lastWidthDrawn_ = filled;
  lastDraw_ = now;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%% %s eta %s ", label_.c_str(), bar.c_str(),
               fraction * 100.0, formatSeconds(elapsed).c_str(), formatSeconds(eta).c_str());
  std::fflush(stderr);
}

void ProgressReporter::finish() {
  if (enabled_ && terminal_) std::fprintf(stderr, "\n");
}

}  // namespace tessera
