// SPDX-License-Identifier: MIT
// `rotviz render [SCENE...] [-o PATH] [flags]`: lecture figures as PNG, one GL context for all.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <unistd.h>

#include "rotviz/app/commands.hpp"
#include "rotviz/app/errors.hpp"
#include "rotviz/app/figure_flags.hpp"
#include "rotviz/app/gl_session.hpp"
#include "rotviz/app/limits.hpp"
#include "rotviz/app/recorded_flags.hpp"
#include "rotviz/app/scene.hpp"
#include "rotviz/app/standard_output.hpp"
#include "rotviz/app/still.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/render/gl/renderer.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::vector<std::string> scenes;
  std::optional<std::string> output;
  FigureFlags figure;
  std::vector<std::string> argv;  ///< the flags as given (--name=value), recorded in the PNG
  bool times = false;
  bool quiet = false;
};

/// -o ends in '/': a folder, whatever exists there (as `animate -o DIR/`).
bool names_folder(const std::string& output) { return !output.empty() && output.back() == '/'; }

/// The folder `dir` for figures, created with its parents when missing (as `animate -o` does).
void make_output_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw UsageError("-o: " + dir.string() + " is not a folder");
  for (fs::path up = dir.parent_path(); !up.empty() && up != up.parent_path(); up = up.parent_path()) {
    if (!fs::exists(up, ec)) continue;
    if (!fs::is_directory(up, ec)) throw UsageError("-o: " + up.string() + " is not a folder");
    break;
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw EnvironmentError("-o: cannot create the folder " + dir.string() + ": " + ec.message());
}

/// Where each figure goes: -o FILE for one scene (default NAME.png), -o DIR/ or -o DIR for several
/// (created when missing), -o - for standard output (one scene; the empty path stands for it).
/// Only checks: the folder is made by make_output_folder once every input has been checked.
std::vector<fs::path> output_paths(const RenderOptions& o, const std::vector<Scene>& scenes) {
  std::vector<fs::path> paths;
  if (o.output && *o.output == "-") {
    if (scenes.size() != 1) throw UsageError("-o -: standard output takes one figure, and " + std::to_string(scenes.size()) + " scenes were given");
    if (isatty(STDOUT_FILENO) == 1) throw UsageError("-o -: standard output is a terminal; redirect it to a file or a pipe");
    paths.emplace_back();
    return paths;
  }
  if (scenes.size() == 1 && !(o.output && names_folder(*o.output))) {
    const fs::path p = o.output ? fs::path(*o.output) : fs::path(scenes[0].name + ".png");
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw UsageError("-o: " + dir.string() + " is not a folder");
    if (!fs::is_directory(dir, ec)) throw UsageError("-o: the folder " + dir.string() + " does not exist (end -o with / to create it)");
    if (fs::is_directory(p, ec)) throw UsageError("-o: " + p.string() + " is a folder; give a file name, or end it with / for NAME.png in it");
    paths.push_back(p);
    return paths;
  }
  const fs::path dir = o.output ? fs::path(*o.output) : fs::path(".");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw UsageError("-o: with several scenes -o names a folder, and " + dir.string() + " is a file");
  }
  std::set<std::string> seen;
  for (const auto& s : scenes) {
    if (!seen.insert(s.name).second) throw UsageError("two scenes are both named \"" + s.name + "\"; their figures would collide");
    paths.push_back(dir / (s.name + ".png"));
  }
  return paths;
}

int run_render(const RenderOptions& o) {
  // Parse and check every input before any work.
  std::vector<Scene> scenes;
  if (o.scenes.empty()) scenes.push_back(default_scene());
  const auto allowed = allowed_folders(o.figure);
  if (std::count(o.scenes.begin(), o.scenes.end(), "-") > 1) throw UsageError("-: standard input can be read only once");
  for (const auto& file : o.scenes) scenes.push_back(load_scene(file, allowed));
  for (auto& s : scenes) prepare_still(s, o.figure);
  const auto paths = output_paths(o, scenes);
  if (!paths[0].empty() && (scenes.size() > 1 || (o.output && names_folder(*o.output)))) make_output_folder(paths[0].parent_path());
  const std::string flags = record_flags(o.argv);

  std::lock_guard gl_lock(gl_mutex());
  auto& [renderer, overlay] = gl_session();
  renderer.set_stage_timing(o.times);  // --times: wait for the GL after each stage to time it
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const Scene& s = scenes[i];
    const render::Image image = draw_still(renderer, overlay, s);
    const render::PngEncodeOptions png = still_png_options(s, flags);
    const auto encode_start = std::chrono::steady_clock::now();
    try {
      if (paths[i].empty()) {
        write_standard_output(render::encode_png(image, png));
      } else {
        render::save_png(paths[i], image, png);
      }
    } catch (const render::FileWriteError& e) {
      throw EnvironmentError(e.what());
    }
    const std::chrono::duration<double, std::milli> encode_ms = std::chrono::steady_clock::now() - encode_start;
    const std::string where = paths[i].empty() ? std::string("standard output") : paths[i].string();
    if (!o.quiet) std::fprintf(stderr, "rotviz: wrote %s (%d×%d)\n", where.c_str(), image.width, image.height);
    if (o.times) {
      const auto& t = renderer.last_times();
      std::fprintf(stderr, "rotviz: times (ms): context %.1f  build %.1f  draw %.1f  overlay %.1f  resolve %.1f  "
                   "readback %.1f  downsample %.1f  encode+write %.1f\n", t.context_ms, t.build_ms, t.draw_ms,
                   t.overlay_ms, t.resolve_ms, t.readback_ms, t.downsample_ms, encode_ms.count());
    }
  }
  return kExitOk;
}

}  // namespace

void register_render(CLI::App& root, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  auto* cmd = root.add_subcommand("render", "Draw lecture figures (PNG) from scene files (default: the built-in figure)");
  cmd->add_option("scenes", options->scenes, "scene files (TOML), - for standard input; none = the built-in default figure");
  cmd->add_option("-o,--output", options->output, "output PNG (one scene), - for standard output, or folder (several scenes, or ending in /: created); default NAME.png");
  add_figure_flags(*cmd, options->figure);
  cmd->add_flag("--times", options->times, "print the time of each stage to stderr");
  cmd->add_flag("-q,--quiet", options->quiet, "print nothing on success");
  cmd->callback([&action, options, cmd] {
    options->argv.clear();
    for (const auto* opt : cmd->get_options()) {
      for (const auto& value : opt->results()) options->argv.push_back(opt->get_name() + "=" + value);
    }
    action = [options] { return run_render(*options); };
  });
}

}  // namespace rotviz::app
