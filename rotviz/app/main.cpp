// SPDX-License-Identifier: MIT
// rotviz: parse the command line, run the chosen subcommand, map failures to exit codes.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "rotviz/app/commands.hpp"
#include "rotviz/app/errors.hpp"
#include "rotviz/app/process_memory.hpp"
#include "rotviz/version.hpp"

namespace {

/// The one line on stderr that every failure prints (rotviz/app/errors.hpp one_line).
int fail(const std::string& what, int code) {
  std::fprintf(stderr, "rotviz: error: %s\n", rotviz::app::one_line(what).c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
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
  register_render(root, action);
  register_diff(root, action);
  register_animate(root, action);

  try {
    argc = split_analyze_sequence(argc, argv);  // `analyze A --then B …`: B… parsed per factor
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see rotviz --help)", kExitBadInput);
  } catch (const UsageError& e) {  // raised by a subcommand's callback while parsing
    return fail(e.what(), kExitBadInput);
  }

  try {
    return action();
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
