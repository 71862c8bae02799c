// The SIGINT/SIGTERM handler of `tessera render` (see render_interrupt.h).
#include "tessera/cli/render_interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tessera/renderer/io/atomic_output.h"

namespace tessera {

namespace {

enum Phase : int { kLoading, kRendering, kWriting };

std::atomic<int> gPhase{kLoading};
std::atomic<int> gFirstSignal{0};
std::atomic<int> gSignalCount{0};
std::atomic<bool> gCancel{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

std::atomic<bool> gTerminal{false};  // stderr is a terminal: end the progress bar's line first

struct sigaction gPreviousInt {};
struct sigaction gPreviousTerm {};
bool gInstalledInt = false, gInstalledTerm = false;

void say(const char* line) {
  if (gTerminal.load()) {
    const ssize_t ignored = ::write(STDERR_FILENO, "\n", 1);
    (void)ignored;
  }
  const ssize_t ignored = ::write(STDERR_FILENO, line, std::strlen(line));
  (void)ignored;  // nothing to do if stderr is gone
}

extern "C" void onRenderSignal(int sig) {
  const int savedErrno = errno;
  const int count = gSignalCount.fetch_add(1) + 1;
  int none = 0;
  gFirstSignal.compare_exchange_strong(none, sig);
  const int phase = gPhase.load();
  if (phase == kLoading) {
    removeTemporaryFilesInProgress();  // at most checkOutputPath's probe
    say("tessera: interrupted before rendering started: nothing written\n");
    ::_exit(RenderInterrupt::exitStatus(sig));
  }
  if (count > 1) {
    removeTemporaryFilesInProgress();
    say("tessera: interrupted again: exiting without writing the image\n");
    ::_exit(RenderInterrupt::exitStatus(sig));
  }
  gCancel.store(true);
  if (phase == kRendering) {
    say("tessera: interrupted: stopping after the tiles in progress to write the samples so "
        "far (interrupt again to exit at once)\n");
  } else {
    say("tessera: interrupted: finishing the files being written (interrupt again to exit "
        "at once)\n");
  }
  errno = savedErrno;
}

// Installs the handler unless the signal is ignored (a background job of a script, nohup):
// then it stays ignored, as the convention goes.
bool install(int sig, struct sigaction& previous) {
  if (::sigaction(sig, nullptr, &previous) != 0 || previous.sa_handler == SIG_IGN) return false;
  struct sigaction action {};
  action.sa_handler = onRenderSignal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // one handler at a time: the count stays simple
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;
  return ::sigaction(sig, &action, nullptr) == 0;
}

}  // namespace

RenderInterrupt::RenderInterrupt() {
  gPhase.store(kLoading);
  gFirstSignal.store(0);
  gSignalCount.store(0);
  gCancel.store(false);
  gTerminal.store(::isatty(STDERR_FILENO) != 0);
  gInstalledInt = install(SIGINT, gPreviousInt);
  gInstalledTerm = install(SIGTERM, gPreviousTerm);
}

RenderInterrupt::~RenderInterrupt() {
  if (gInstalledInt) ::sigaction(SIGINT, &gPreviousInt, nullptr);
  if (gInstalledTerm) ::sigaction(SIGTERM, &gPreviousTerm, nullptr);
}

void RenderInterrupt::renderingStarted() {
  gPhase.store(kRendering);
}

void RenderInterrupt::writingStarted() {
  gPhase.store(kWriting);
}

void RenderInterrupt::stop() {
  gCancel.store(true);
}

const std::atomic<bool>& RenderInterrupt::cancel() const {
  return gCancel;
}

int RenderInterrupt::signal() const {
  return gFirstSignal.load();
}

}  // namespace tessera
