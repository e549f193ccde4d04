// SPDX-License-Identifier: MIT
// rotviz: parse the command line, run the chosen subcommand, map failures to exit codes.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <string_view>

#include "rotviz/app/cli/reference.hpp"
#include "rotviz/app/cli/conventions.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/cli/drawing_program.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/cli/shader_cache.hpp"
#include "rotviz/app/cli/process_memory.hpp"
#include "rotviz/version.hpp"

namespace {

/// The one line on stderr that every failure prints (rotviz/app/base/errors.hpp one_line).
int fail(const std::string& what, int code) {
  std::fprintf(stderr, "rotviz: error: %s\n", rotviz::app::one_line(what).c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
#if !ROTVIZ_DRAWING
  // `rotviz` runs analyze and diff itself; every other command line goes to rotviz-draw, which
  // holds the GL stack (rotviz/app/cli/drawing_program.hpp).
  if (!rotviz::app::runs_without_gl(argc, argv)) return rotviz::app::exec_drawing_program(argv);
#endif
  // A write past the file-size limit (ulimit -f) then fails with EFBIG, which is reported like a
  // full disk (exit 1, one line), instead of killing rotviz with SIGXFSZ and a core dump.
  std::signal(SIGXFSZ, SIG_IGN);
  rotviz::app::tune_process_memory();
  using namespace rotviz::app;
  CLI::App root{"rotviz — an explorer of 3D rotations (ME 115(a) notes): analysis, figures, animations"};
  root.name("rotviz");
  root.set_version_flag("--version", std::string("rotviz ") + rotviz::kVersion);
  root.require_subcommand(1);

  Action action;
  register_analyze(root, action);
  register_diff(root, action);
#if ROTVIZ_DRAWING  // commands that draw, and whatever needs the whole CLI: in rotviz-draw only
  register_render(root, action);
  register_animate(root, action);
  register_scene(root, action);
  register_golden(root, action);
  register_explore(root, action);
#endif
  add_cli_conventions(root, action);  // help, the limits in --help
#if ROTVIZ_DRAWING
  register_cli_reference(root, action);  // last: the man page and completion walk every command above
#endif
  add_common_flags(root);  // --version and -q on every subcommand, completion and golden hash too
  name_flag_values(root);  // "--width PX" in --help, the man pages and the completion

  const int original_argc = argc;
  try {
    argc = split_analyze_sequence(argc, argv);  // `analyze A --then B …`: B… parsed per factor
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ArgumentMismatch& e) {
    // CLI11's "--axis: At Most 1 required but received 2" for a flag given twice.
    const std::string what = e.what();
    const auto colon = what.find(':');
    if (what.find("At Most 1 required") != std::string::npos && colon != std::string::npos) {
      const bool sequence = argc > 1 && std::string_view(argv[1]) == "analyze" && argc < original_argc;
      return fail(what.substr(0, colon) + ": given " + what.substr(what.find_last_of(' ') + 1) + " times; give it once" +
                      (sequence ? " (in factor 1, before the first --then)" : ""),
                  kExitBadInput);
    }
    return fail(what + help_hint(root, argc, argv), kExitBadInput);
  } catch (const CLI::ParseError& e) {
    if (const auto unknown = unknown_subcommand(root, argc, argv)) return fail(*unknown + " (see rotviz --help)", kExitBadInput);
    return fail(std::string(e.what()) + typo_hint(root, argc, argv) + help_hint(root, argc, argv), kExitBadInput);
  } catch (const UsageError& e) {  // raised by a subcommand's callback while parsing
    return fail(e.what(), kExitBadInput);
  }

  try {
    limits::check_all_variables();  // a bad ROTVIZ_MAX_* is bad input for every command
    prepare_shader_cache();        // rotviz/app/cli/shader_cache.hpp: no Mesa warning on stderr
    const int code = action();
    // A write error on stdout (`> /dev/full`) is a failure, not a silent success.
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
      return fail(std::string("cannot write to standard output: ") + std::strerror(errno), kExitFailure);
    }
    return code;
  } catch (const UsageError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const EnvironmentError& e) {
    return fail(e.what(), kExitFailure);
  } catch (const std::bad_alloc&) {
    return fail("out of memory (a smaller --width/--height, --supersample or mesh needs less)", kExitFailure);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitFailure);
  }
}
