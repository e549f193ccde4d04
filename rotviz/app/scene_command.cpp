// SPDX-License-Identifier: MIT
// `rotviz scene FIG.png`: prints the scene a figure was drawn from, with the flags it was drawn
// with written in, so that `rotviz scene fig.png | rotviz render - -o again.png` remakes it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "rotviz/app/commands.hpp"
#include "rotviz/app/errors.hpp"
#include "rotviz/app/scene_remake.hpp"
#include "rotviz/render/image/png.hpp"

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

  std::vector<render::PngText> text;
  try {
    text = render::read_png_text(bytes);
  } catch (const render::PngError& e) {
    throw UsageError(o.figure + ": " + e.what() + " (rotviz scene reads the PNGs rotviz writes)");
  }
  const auto* scene = render::find_png_text(text, "rotviz:scene");
  if (!scene) throw UsageError(o.figure + ": holds no rotviz:scene text chunk (it was not drawn by rotviz render)");
  const auto* flags = render::find_png_text(text, "rotviz:flags");
  if (!o.quiet && render::find_png_text(text, "rotviz:frame")) {
    std::fprintf(stderr, "rotviz: %s is a frame of `rotviz animate`: its scene remakes the animation, which records "
                         "no flags\n", o.figure.c_str());
  }
  std::string out = o.recorded || !flags ? scene->value : remake_scene_text(scene->value, flags->value);
  if (o.recorded && flags && !flags->value.empty()) std::fprintf(stderr, "rotviz: flags: %s\n", flags->value.c_str());
  std::fwrite(out.data(), 1, out.size(), stdout);
  if (std::fflush(stdout) != 0) throw EnvironmentError("cannot write to standard output");
  return kExitOk;
}

}  // namespace

void register_scene(CLI::App& root, Action& action) {
  auto options = std::make_shared<SceneOptions>();
  auto* cmd = root.add_subcommand("scene", "Print the scene a figure was drawn from, its flags written in (remakes it)");
  cmd->add_option("figure", options->figure, "a PNG written by rotviz render")->required();
  cmd->add_flag("--recorded", options->recorded, "print the scene text exactly as recorded (the flags to stderr)");
  cmd->add_flag("-q,--quiet", options->quiet, "print nothing on stderr on success");
  cmd->footer("Example:\n  rotviz scene fig.png | rotviz render - -o again.png   # the same pixels");
  cmd->callback([&action, options] { action = [options] { return run_scene(*options); }; });
}

}  // namespace rotviz::app
