// SPDX-License-Identifier: MIT
#pragma once
/// Runs the built rotviz binary with arguments (no shell), capturing exit code, stdout, stderr.

#include <functional>
#include <sys/types.h>
#include <string>
#include <vector>

namespace rotviz::test {

struct RunResult {
  int exit_code = -1;  ///< the process's exit status; 128 + signal when it was killed
  std::string out;
  std::string err;
  long max_rss_kb = 0;  ///< peak resident memory of the process and the children it waited for (wait4)
};

/// `env`: "NAME=value" entries added to the inherited environment. `in_child`, when given, runs in
/// the child after fork and before exec (resource limits, dropped privileges); it must be
/// async-signal-safe in spirit: no allocation-heavy work, and _exit on failure.
RunResult run_rotviz(const std::vector<std::string>& args, const std::vector<std::string>& env = {},
                     const std::function<void()>& in_child = {});

/// Starts the binary with `args` in the background, stdin/stdout/stderr on /dev/null, and returns
/// its pid (the caller signals and reaps it): for tests that stop a run midway.
pid_t start_rotviz(const std::vector<std::string>& args);

}  // namespace rotviz::test
