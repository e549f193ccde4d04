// SPDX-License-Identifier: MIT
// The environment golden mode pins before any GL context (see determinism.hpp).
#include "rotviz/app/golden/determinism.hpp"

#include <cstdlib>

namespace rotviz::app {

const std::vector<std::pair<std::string, std::string>>& determinism_settings() {
  static const std::vector<std::pair<std::string, std::string>> settings{
      {"LP_NUM_THREADS", "2"},
      {"LP_NATIVE_VECTOR_WIDTH", "128"},
      {"GALLIUM_DRIVER", "llvmpipe"},
      {"LP_PERF", ""},
      {"LP_DEBUG", ""},
      {"GALLIUM_OVERRIDE_CPU_CAPS", ""},
  };
  return settings;
}

void apply_determinism_settings() {
  for (const auto& [name, value] : determinism_settings()) {
    if (value.empty()) ::unsetenv(name.c_str());
    else ::setenv(name.c_str(), value.c_str(), 1);
  }
}

}  // namespace rotviz::app
