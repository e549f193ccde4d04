// rotviz: parse the command line, run the chosen subcommand, map failures to exit codes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "app/commands.hpp"
#include "app/errors.hpp"
#include "rotviz/version.hpp"

namespace {

int fail(const char* what, int code) {
  std::fprintf(stderr, "rotviz: error: %s\n", what);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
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
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail((std::string(e.what()) + " (see rotviz --help)").c_str(), kExitBadInput);
  } catch (const UsageError& e) {  // raised by a subcommand's callback while parsing
    return fail(e.what(), kExitBadInput);
  }

  try {
    return action();
  } catch (const UsageError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const EnvironmentError& e) {
    return fail(e.what(), kExitFailure);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitFailure);
  }
}
