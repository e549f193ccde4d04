// SPDX-License-Identifier: MIT
// `rotviz scene FIG.png|.svg|.pdf`: prints the scene a figure was drawn from, with the flags it was drawn
// with written in, so that `rotviz scene fig.png | rotviz render - -o again.png` remakes it.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/figures/scene_remake.hpp"
#include "rotviz/app/output/recorded_scene.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

/// A figure is at most this large: the largest PNG rotviz writes (8192² RGBA, barely compressible) fits.
constexpr std::uintmax_t kMaxFigureBytes = std::uintmax_t{1} << 30;

struct SceneOptions {
  std::string figure;
  bool recorded = false;
  bool quiet = false;
};

int run_scene(const SceneOptions& o) {
  std::error_code ec;
  if (fs::is_directory(o.figure, ec)) throw UsageError(o.figure + ": is a folder, not a figure");
  const auto size = fs::file_size(o.figure, ec);
  if (ec) throw UsageError(o.figure + ": cannot read the figure: " + ec.message());
  if (size > kMaxFigureBytes) throw UsageError(o.figure + ": larger than 1 GiB, not a figure rotviz wrote");
  std::ifstream in(o.figure, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw UsageError(o.figure + ": cannot read the figure");

  const RecordedScene recorded = read_recorded_scene(bytes, o.figure);
  if (!o.quiet && recorded.frame) {
    std::fprintf(stderr, "rotviz: %s is a frame of `rotviz animate`: its scene remakes the animation, which records "
                         "no flags\n", text::printable(o.figure).c_str());
  }
  const auto& flags = recorded.flags;
  const std::string out = o.recorded || !flags ? recorded.scene : remake_scene_text(recorded.scene, *flags);
  if (o.recorded && flags && !flags->empty()) std::fprintf(stderr, "rotviz: flags: %s\n", text::printable(*flags).c_str());
  // A figure is anyone's file: on a terminal its control characters are shown escaped (ESC
  // starts the sequences that retitle or clear it); into a pipe or a file the text goes as it is.
  const std::string shown = isatty(fileno(stdout)) ? text::printable(out, true) : out;
  if (!o.quiet && shown != out && isatty(fileno(stdout))) {
    std::fprintf(stderr, "rotviz: warning: the recorded scene holds control characters or bytes that are not UTF-8, shown escaped\n");
  }
  std::fwrite(shown.data(), 1, shown.size(), stdout);
  if (std::fflush(stdout) != 0) throw EnvironmentError("cannot write to standard output");
  return kExitOk;
}

}  // namespace

void register_scene(CLI::App& root, Action& action) {
  auto options = std::make_shared<SceneOptions>();
  auto* cmd = root.add_subcommand("scene", "Print the scene a figure was drawn from, its flags written in (remakes it)");
  cmd->add_option("figure", options->figure, "a PNG, SVG or PDF written by rotviz render")->required();
  cmd->add_flag("--recorded", options->recorded, "print the scene text exactly as recorded (the flags to stderr)");
  cmd->add_flag("-q,--quiet", options->quiet, "print nothing on stderr on success");
  cmd->footer("Examples:\n  rotviz scene fig.png                              the scene (and its flags) fig.png was drawn from\n  rotviz scene fig.png | rotviz render - -o again.png   # the same pixels");
  cmd->callback([&action, options] { action = [options] { return run_scene(*options); }; });
}

}  // namespace rotviz::app
