// SPDX-License-Identifier: MIT
#pragma once
/// What every subcommand has, set up once in main after they are registered: `rotviz help
/// [COMMAND]`, --version and -q/--quiet on each subcommand, the ROTVIZ_* limits in --help, and
/// "did you mean …?" for a mistyped subcommand or flag.

#include <optional>
#include <string>

#include "rotviz/app/cli/commands.hpp"

namespace CLI {
class App;
}

namespace rotviz::app {

/// Adds `help`, and the limits footer to --help of rotviz, render and animate.
void add_cli_conventions(CLI::App& root, Action& action);

/// Adds --version and -q/--quiet (where missing) to every subcommand at every depth. Call it
/// after every command is registered.
void add_common_flags(CLI::App& root);

/// The message for a first word of argv that is no subcommand ("unknown subcommand \"rendr\";
/// did you mean 'render'?"), or nullopt when it is one.
std::optional<std::string> unknown_subcommand(const CLI::App& root, int argc, const char* const* argv);

/// Gives every option its value name for --help, the man page and the completion ("--width PX",
/// "--theme light|dark") instead of CLI11's type labels ("INT:INT"). Call it after every command
/// is registered.
void name_flag_values(CLI::App& root);

/// " (see rotviz render --help)": the help of the deepest subcommand named in argv, for the end of
/// a parse error; " (see rotviz --help)" before any.
std::string help_hint(const CLI::App& root, int argc, const char* const* argv);

/// "; did you mean '--width'?" for the first flag of argv that the chosen subcommand does not
/// know, when a known flag is near it; "" otherwise.
std::string typo_hint(const CLI::App& root, int argc, const char* const* argv);

}  // namespace rotviz::app
