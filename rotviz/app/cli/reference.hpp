// SPDX-License-Identifier: MIT
#pragma once
/// The man pages and the shell completions, generated from the CLI11 definition itself (every
/// subcommand, option, value name, group, description and --help footer with its examples), so
/// that none can drift from the program. `rotviz completion bash|zsh|fish` prints a completion
/// script and the hidden `rotviz manpage [COMMAND]` a man page (roff); the build runs them on
/// rotviz-draw and installs their output (cmake/install.cmake).

#include <string>

#include "rotviz/app/cli/commands.hpp"

namespace rotviz::app {

/// rotviz(1) in roff (man(7) macros, UTF-8), for the tree under `root`: the commands, each with
/// a page of its own, the root options, EXIT STATUS, ENVIRONMENT, FILES.
std::string man_page(const CLI::App& root);

/// rotviz-COMMAND(1): every flag of `cmd` (and of its subcommands), its examples, EXIT STATUS and
/// ENVIRONMENT.
std::string command_man_page(const CLI::App& root, const CLI::App& cmd);

/// Completion scripts for `root`: the subcommands at each level (golden check), each one's flags,
/// an enumerated flag's values ("--theme light|dark"), and file names after any other flag that
/// takes a value and for positional arguments.
std::string bash_completion(const CLI::App& root);
std::string zsh_completion(const CLI::App& root);
std::string fish_completion(const CLI::App& root);

/// Registers `completion SHELL` and the hidden `manpage [COMMAND]`. Call it after every other command:
/// both read the tree as it is when they run.
void register_cli_reference(CLI::App& root, Action& action);

}  // namespace rotviz::app
