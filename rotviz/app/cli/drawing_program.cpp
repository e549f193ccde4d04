// SPDX-License-Identifier: MIT
#include "rotviz/app/cli/drawing_program.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {
namespace {

/// The commands `rotviz` runs without the GL stack; main.cpp registers exactly these outside
/// its ROTVIZ_DRAWING block (tests/package/no_gl_test.sh checks that rotviz needs no GL library).
constexpr std::string_view kCommandsWithoutGl[] = {"analyze", "diff"};

}  // namespace

bool runs_without_gl(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word.starts_with('-')) continue;  // a flag of the root, such as --version
    for (const auto command : kCommandsWithoutGl) {
      if (word != command) continue;
      // `diff --hashes` records and compares the machine kind, whose renderer strings need a GL
      // context (rotviz/app/golden/machine_kind.hpp): it runs in rotviz-draw.
      for (int j = i + 1; j < argc; ++j) {
        const std::string_view flag = argv[j];
        if (flag == "--hashes" || flag.starts_with("--hashes=")) return false;
      }
      return true;
    }
    return false;
  }
  return false;  // no command: help of the root, --version
}

int exec_drawing_program(char** argv) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    std::fprintf(stderr, "rotviz: error: cannot find its own executable (/proc/self/exe: %s)\n", error.message().c_str());
    return kExitFailure;
  }
  const auto program = (self.parent_path() / ROTVIZ_DRAW_RELATIVE).lexically_normal();
  execv(program.c_str(), argv);
  std::fprintf(stderr, "rotviz: error: cannot run %s, the program of the drawing commands (%s); reinstall rotviz\n",
               program.c_str(), std::strerror(errno));
  return kExitFailure;
}

}  // namespace rotviz::app
