#pragma once
/// Runs the built rotviz binary with arguments (no shell), capturing exit code, stdout, stderr.

#include <string>
#include <vector>

namespace rotviz::test {

struct RunResult {
  int exit_code = -1;  ///< the process's exit status; 128 + signal when it was killed
  std::string out;
  std::string err;
};

RunResult run_rotviz(const std::vector<std::string>& args, const std::vector<std::string>& env = {});

}  // namespace rotviz::test
