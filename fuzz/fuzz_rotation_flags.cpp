// SPDX-License-Identifier: MIT
/// The rotation input parsers, every form, through the real command line of `rotviz analyze`:
/// CLI11 → app/rotation_flags (--matrix, --axis + --angle, --gibbs, --quaternion, --rotvec,
/// --euler, two forms at once, one half of a pair) → app/number_parsing → core::matrix_from_spec →
/// core::analyze and the text / JSON output. Each input line is one argument after
/// `rotviz analyze`; every line is also given to the number parsers directly.
/// Bad input must be a UsageError (or a CLI11 parse error) with a one-line message.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

using rotviz::app::UsageError;
using rotviz::fuzz::check_one_line;
using rotviz::fuzz::violated;

void check_finite(const std::vector<double>& values, std::size_t count) {
  if (values.size() != count) violated("parse_numbers: wrong count");
  for (const double v : values)
    if (!std::isfinite(v)) violated("number parser returned a non-finite value");
}

void number_parsers(const std::string& text) {
  using namespace rotviz::app;
  const auto clean = [](auto&& call) {
    try {
      call();
    } catch (const UsageError& e) {
      check_one_line("number parser", e.what());
    }
  };
  clean([&] { check_finite({parse_number(text, "--x")}, 1); });
  clean([&] { check_finite({parse_angle_rad(text, "--x")}, 1); });
  clean([&] { check_finite(parse_numbers(text, 3, "--x"), 3); });
  clean([&] { check_finite(parse_numbers(text, 9, "--x"), 9); });
  clean([&] { check_finite(parse_angles_rad(text, 3, "--x"), 3); });
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // `analyze` prints its result on stdout: keep it out of the fuzzer's output.
  const int devnull = open("/dev/null", O_WRONLY);
  if (devnull >= 0) dup2(devnull, STDOUT_FILENO);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;  // flags are typed by people; longer inputs only slow the search
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args{"rotviz", "analyze"};
  for (std::size_t start = 0; start <= input.size();) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    args.push_back(input.substr(start, end - start));
    start = end + 1;
  }
  for (std::size_t i = 2; i < args.size(); ++i) number_parsers(args[i]);

  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  CLI::App root{"rotviz"};
  root.require_subcommand(1);
  rotviz::app::Action action;
  rotviz::app::register_analyze(root, action);
  try {
    const int argc = rotviz::app::split_analyze_sequence(static_cast<int>(argv.size()), argv.data());  // --then
    root.parse(argc, argv.data());
  } catch (const CLI::Error&) {
    return 0;  // CLI11's own message (an unknown flag, a missing value, --help)
  } catch (const UsageError& e) {
    check_one_line("analyze flags", e.what());
    return 0;
  }
  try {
    if (action() != rotviz::app::kExitOk) violated("analyze: returned a failure without an error");
  } catch (const UsageError& e) {
    check_one_line("analyze", e.what());
  }
  std::fflush(stdout);
  return 0;
}
