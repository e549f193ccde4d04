// SPDX-License-Identifier: MIT
#pragma once
/// The one child-process runner: argv without a shell, the child's stderr collected rather than
/// passed through, so that a failure is still one line of the parent's, which quotes the child's
/// last line. `rotviz golden` runs rotviz itself (run_self: golden mode draws exactly what users'
/// commands draw, whatever process layout those commands have); `animate --video` runs ffmpeg,
/// which it stops on SIGINT/SIGTERM or when it stalls.

#include <atomic>
#include <string>
#include <vector>

namespace rotviz::app {

struct ChildOptions {
  /// Read the child's stdout (and drop it: a sign of life for stall_seconds, as ffmpeg's
  /// `-progress` reports are); otherwise it is passed through.
  bool read_stdout = false;
  /// Its own process group, and SIGINT/SIGTERM at their defaults: stopping it stops whatever it
  /// started too.
  bool own_group = false;
  /// Looked at every 100 ms: non-zero (SIGINT/SIGTERM) stops the child at once (SIGTERM, SIGKILL after 1 s).
  const std::atomic<int>* stop_signal = nullptr;
  /// > 0: the child is stopped after this many seconds without a byte from it.
  int stall_seconds = 0;
};

struct ChildResult {
  int status = 0;        ///< exit status; 128 + signal when killed (128 + SIGTERM when we stopped it)
  std::string errors;    ///< the child's stderr (its last 16 KB)
  int stopped_by = 0;    ///< the stop signal that made us stop it, else 0
  bool stalled = false;  ///< stopped for sending nothing for stall_seconds
  std::string last_line() const;  ///< the last non-empty line of errors
};

/// Runs the program argv[0] with `argv`. Throws EnvironmentError when it cannot be started.
ChildResult run_program(const std::vector<std::string>& argv, const ChildOptions& options = {});

/// Runs this executable (/proc/self/exe) with `args`; its stdout is passed through.
ChildResult run_self(const std::vector<std::string>& args);

}  // namespace rotviz::app
