// SPDX-License-Identifier: MIT
#pragma once
/// Running rotviz itself as a child (`rotviz golden` renders through `rotviz render` and `rotviz
/// animate`, so that golden mode draws exactly what users' commands draw, whatever process layout
/// those commands have): argv without a shell, the child's stderr collected rather than passed
/// through, so that a failure is still one line of the parent's.

#include <string>
#include <vector>

namespace rotviz::app {

struct ChildResult {
  int status = 0;        ///< exit status; 128 + signal when killed
  std::string errors;    ///< the child's stderr (its last 16 KB)
  std::string last_line() const;  ///< the last non-empty line of errors
};

/// Runs this executable (/proc/self/exe) with `args`; its stdout is passed through. Throws
/// EnvironmentError when it cannot be started.
ChildResult run_self(const std::vector<std::string>& args);

}  // namespace rotviz::app
