// SIGINT (Ctrl-C) and SIGTERM during `tessera render`, in three phases:
//   loading   (parsing, building, BVH): exit at once, 128 + signal, nothing written;
//   rendering: the first signal stops the render after the tiles in progress, and the command
//              writes the samples so far (whole passes) and exits 128 + signal;
//   writing:   the first signal lets the files being written complete, then exit 128 + signal.
// In every phase a second signal exits at once (128 + that signal) after removing the
// temporary file being written, so no partial output is left. The handler only sets atomics,
// write(2)s one line to stderr, unlinks and _exits: all async-signal-safe.
#pragma once

#include <atomic>

namespace tessera {

class RenderInterrupt {
 public:
  RenderInterrupt();   // installs the handlers, in the loading phase
  ~RenderInterrupt();  // restores the handlers there were before
  RenderInterrupt(const RenderInterrupt&) = delete;
  RenderInterrupt& operator=(const RenderInterrupt&) = delete;

  void renderingStarted();  // the first signal now cancels the render
  void writingStarted();    // the first signal now waits for the files to be written

  // Cancels the render as a first signal would, without one (--time-limit); thread-safe.
  void stop();
  // Set by the first signal while rendering or writing, or by stop() (RenderControl::cancel).
  const std::atomic<bool>& cancel() const;
  // The first signal received (SIGINT, SIGTERM), 0 if none.
  int signal() const;
  // The exit status after `signal`: 130 for SIGINT, 143 for SIGTERM.
  static int exitStatus(int signal) { return 128 + signal; }
};

}  // namespace tessera
