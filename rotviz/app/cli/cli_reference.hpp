// SPDX-License-Identifier: MIT
#pragma once
/// The man page and the bash completion, generated from the CLI11 definition itself (every
/// subcommand, option, group, description and --help footer with its examples), so that neither
/// can drift from the program. `rotviz completion bash` prints the completion script and the
/// hidden `rotviz manpage` the man page (roff); the build runs both on rotviz-draw and installs
/// their output (rotviz/app/CMakeLists.txt).

#include <string>

#include "rotviz/app/cli/commands.hpp"

namespace rotviz::app {

/// rotviz(1) in roff (man(7) macros, UTF-8), for the tree under `root`.
std::string man_page(const CLI::App& root);

/// A bash completion script for `root`: its subcommands, each one's flags, and file names after
/// a flag that takes a value and for positional arguments.
std::string bash_completion(const CLI::App& root);

/// Registers `completion SHELL` and the hidden `manpage`. Call it after every other command:
/// both read the tree as it is when they run.
void register_cli_reference(CLI::App& root, Action& action);

}  // namespace rotviz::app
