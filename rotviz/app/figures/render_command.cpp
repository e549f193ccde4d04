// SPDX-License-Identifier: MIT
// `rotviz render [SCENE...] [-o PATH] [flags]`: lecture figures as PNG, PDF, SVG or EPS; one GL context
// for all the PNGs, none when only vector figures are asked for.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <unistd.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/output_target.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/flags/recorded.hpp"
#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/app/output/format.hpp"
#include "rotviz/app/output/write_figure.hpp"
#include "rotviz/app/scene/point_scale.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::vector<std::string> scenes;
  std::optional<std::string> output;
  FigureFlags figure;
  std::optional<std::string> format;  ///< --format png|pdf|svg|eps (default: from -o's extension)
  bool latex = false;                 ///< --latex: PDF without label text + NAME.tex
  std::vector<std::string> argv;  ///< the flags as given (--name=value), recorded in the figure
  bool times = false;
  bool quiet = false;
  std::optional<std::string> layout;  ///< --layout: the layout report (one scene: a file; several: a folder)
  bool alt_text = false;              ///< --alt-text: print each figure's alt text on stdout
};

/// The extension of default file names: --format's, else .png.
std::string default_extension(const RenderOptions& o) {
  return o.format ? format_extension(parse_format(*o.format)) : std::string(".png");
}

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
    const fs::path p = o.output ? fs::path(*o.output) : fs::path(scenes[0].name + default_extension(o));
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
    paths.push_back(dir / (s.name + default_extension(o)));
  }
  return paths;
}

/// Where each layout report goes: --layout FILE for one scene, --layout DIR (NAME.json) for several.
std::vector<fs::path> layout_paths(const RenderOptions& o, const std::vector<Scene>& scenes) {
  std::vector<fs::path> paths;
  if (!o.layout) return paths;
  const fs::path p(*o.layout);
  std::error_code ec;
  if (scenes.size() > 1) {
    if (!fs::is_directory(p, ec)) throw UsageError("--layout: with several scenes --layout names a folder, and " + p.string() + " is none");
    for (const auto& s : scenes) paths.push_back(p / (s.name + ".json"));
    return paths;
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(dir, ec)) throw UsageError("--layout: the folder " + dir.string() + " does not exist");
  if (fs::is_directory(p, ec)) throw UsageError("--layout: " + p.string() + " is a folder; give a file name");
  paths.push_back(p);
  return paths;
}

/// --alt-text: the figure's alt text on one line of stdout, after "FILE: " when there are several.
void print_alt_text(const fs::path& path, std::size_t figures, const std::string& text) {
  if (figures > 1) std::printf("%s: ", path.c_str());
  std::printf("%s\n", text.c_str());
  std::fflush(stdout);
}

/// What one run of `rotviz render` makes: every input parsed and every output checked.
struct RenderPlan {
  std::vector<Scene> scenes;
  std::vector<fs::path> paths;         ///< per scene; the empty path is standard output
  std::vector<OutputFormat> formats;   ///< per scene
  std::vector<fs::path> layouts;       ///< per scene with --layout, else none
  std::string flags;                   ///< the flags as recorded in each figure
  bool any_png = false;                ///< a PNG is asked for: the GL context is needed
};

/// Each scene, read and checked, with the render flags applied (none: the built-in default).
std::vector<Scene> load_render_scenes(const RenderOptions& o) {
  std::vector<Scene> scenes;
  if (o.scenes.empty()) scenes.push_back(default_scene());
  const auto allowed = allowed_folders(o.figure);
  if (std::count(o.scenes.begin(), o.scenes.end(), "-") > 1) throw UsageError("-: standard input can be read only once");
  for (const auto& file : o.scenes) scenes.push_back(load_scene(file, allowed));
  for (auto& s : scenes) prepare_still(s, o.figure);
  return scenes;
}

/// Each figure's format, checked against --latex and --layout, and every target (a device, a FIFO,
/// an input of this run) before its format.
void check_render_outputs(const RenderOptions& o, RenderPlan& p) {
  std::vector<InputFile> inputs;
  for (const auto& s : p.scenes) inputs.insert(inputs.end(), s.inputs.begin(), s.inputs.end());
  for (const auto& path : p.paths)
    if (!path.empty()) check_output_target(path, "-o", inputs);
  for (const auto& path : p.paths) {
    // Standard output (the empty path) takes --format, else PNG.
    p.formats.push_back(path.empty() ? (o.format ? parse_format(*o.format) : OutputFormat::png) : output_format(path, o.format));
  }
  if (p.paths[0].empty() && o.latex)
    throw UsageError("--latex: writes NAME.tex beside the PDF, which standard output has not; write the PDF to a file");
  p.any_png = std::find(p.formats.begin(), p.formats.end(), OutputFormat::png) != p.formats.end();
  for (std::size_t i = 0; i < p.paths.size(); ++i) {
    if (o.latex && p.formats[i] != OutputFormat::pdf)
      throw UsageError("--latex: writes a PDF and its .tex, but " + p.paths[i].string() + " is " +
                       std::string(format_name(p.formats[i])));
    if (o.layout && p.formats[i] != OutputFormat::png)
      throw UsageError("--layout: the layout report is measured on a PNG, but " + p.paths[i].string() + " is " +
                       std::string(format_name(p.formats[i])));
  }
  for (const auto& path : p.layouts) check_output_target(path, "--layout", inputs);
  if (o.latex) {
    for (const auto& path : p.paths) {
      check_output_target(fs::path(path).replace_extension(".tex"), "--latex", inputs);
      if (!latex_can_name(path.filename().string())) {
        throw UsageError("--latex: " + text::printable(path.filename().string()) +
                         ": the PDF's name holds characters TeX would read as commands; name it with ASCII letters, "
                         "digits, '.', '-', '_' or '+' only");
      }
    }
  }
}

/// Parses and checks every input and output before any work; makes the output folder last.
RenderPlan plan_render(const RenderOptions& o) {
  if (o.output && *o.output != "-") check_path_length(*o.output, "-o");
  RenderPlan p;
  p.scenes = load_render_scenes(o);
  p.paths = output_paths(o, p.scenes);
  if (o.alt_text && p.paths[0].empty()) throw UsageError("--alt-text: prints on standard output, where -o - writes the figure");
  if (!o.quiet) {
    for (const auto& s : p.scenes)
      if (const auto w = far_point_warning(s, o.figure.point ? "--point" : s.name + ": point"))
        std::fprintf(stderr, "rotviz: warning: %s\n", w->c_str());
  }
  p.layouts = layout_paths(o, p.scenes);
  check_render_outputs(o, p);
  // Every scene's label font before the first figure is written: a batch stops at nothing half done.
  for (const auto& s : p.scenes)
    if (s.figure.show.labels) (void)render::figure::LabelFont::find(s.figure.style.label_typeface);
  if (!p.paths[0].empty() && (p.scenes.size() > 1 || (o.output && names_folder(*o.output))))
    make_output_folder(p.paths[0].parent_path());
  p.flags = record_flags(o.argv);
  return p;
}

/// Figure i through the one figure writer; then what --alt-text, --layout and --times ask for.
void write_render_figure(const RenderOptions& o, const RenderPlan& p, std::size_t i) {
  const Scene& s = p.scenes[i];
  const fs::path& path = p.paths[i];
  const FigureRequest request = still_request(s, p.flags, p.formats[i]);
  if (!o.quiet && render::figure::overlay_panel_left_out(request.options, request.input))
    std::fprintf(stderr, "rotviz: warning: %s: the panel does not fit a %d×%d figure with %.0f px text; left out\n",
                 s.name.c_str(), s.figure.output.width, s.figure.output.height, render::figure::kMinTextPx);
  const WrittenFigure w = write_figure(request, path, {.latex = o.latex, .times = o.times, .layout = !p.layouts.empty()});
  const std::string where = path.empty() ? std::string("standard output") : path.string();
  if (!o.quiet && request.format == OutputFormat::png) std::fprintf(stderr, "rotviz: wrote %s (%d×%d)\n", where.c_str(), w.width, w.height);
  if (!o.quiet && request.format != OutputFormat::png)
    std::fprintf(stderr, "rotviz: wrote %s%s (%s, %d×%d px at 96 dpi, %zu bytes)\n", where.c_str(), o.latex ? " and its .tex" : "",
                 std::string(format_name(request.format)).c_str(), w.width, w.height, w.bytes);
  if (o.alt_text) print_alt_text(path, p.scenes.size(), w.alt_text);
  if (!p.layouts.empty()) {
    try {
      render::image::write_file_atomically(p.layouts[i], w.layout_json);
    } catch (const render::image::FileWriteError& e) {
      throw EnvironmentError(e.what());
    }
    if (!o.quiet) std::fprintf(stderr, "rotviz: wrote %s\n", p.layouts[i].c_str());
  }
  for (const std::string& line : w.times) std::fprintf(stderr, "rotviz: %s\n", line.c_str());
}

/// Whether the run will likely draw a PNG, known before its plan: no --format or -o naming a
/// vector format (a folder's or standard output's figures are PNG unless --format says).
bool likely_png(const RenderOptions& o) {
  if (o.format) return *o.format == "png";
  if (!o.output || *o.output == "-" || names_folder(*o.output)) return true;
  try {
    return output_format(*o.output, std::nullopt) == OutputFormat::png;
  } catch (const UsageError&) {  // a folder, or a bad name the plan reports
    return false;
  }
}

int run_render(const RenderOptions& o) {
  const EarlyGlSession early_gl(likely_png(o));  // the context is made while the scenes and fonts are read
  const RenderPlan p = plan_render(o);
  if (p.any_png) start_gl();  // a GL context that cannot be made fails before any figure is written
  for (std::size_t i = 0; i < p.scenes.size(); ++i) write_render_figure(o, p, i);
  return kExitOk;
}

}  // namespace

void register_render(CLI::App& root, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  auto* cmd = root.add_subcommand("render", "Draw lecture figures (PNG, PDF, SVG, EPS, TikZ) from scene files (default: the built-in figure)");
  cmd->add_option("scenes", options->scenes, "scene files (TOML), - for standard input; none = the built-in default figure");
  cmd->add_option("-o,--output", options->output,
                  "output file (one scene; .png, .pdf, .svg, .eps or .tikz), - for standard output (PNG, or --format's), or folder "
                  "(several scenes, or ending in /: created); default NAME.png");
  cmd->add_option("--format", options->format, "png, pdf, svg, eps or tikz (default: from -o's extension)")
      ->check(CLI::IsMember({"png", "pdf", "svg", "eps", "tikz"}));
  cmd->add_flag("--latex", options->latex,
                "with a PDF: leave the label text out of it and write NAME.tex beside it, which sets the labels "
                "in the document's font (\\input it; needs graphicx and xcolor)");
  add_figure_flags(*cmd, options->figure);
  cmd->add_flag("--times", options->times, "print the time of each stage to stderr");
  cmd->add_option("--layout", options->layout,
                  "write the layout report (JSON: content box, panel, labels with anchors and contrast) "
                  "to FILE (one scene) or FOLDER/NAME.json (several)");
  cmd->add_flag("--alt-text", options->alt_text,
                "print each figure's alt text on standard output (it is also in the figure: the PNG's Description, "
                "the SVG's <desc>, the PDF's Subject)");
  cmd->add_flag("-q,--quiet", options->quiet, "print nothing on success");
  cmd->footer(
      "Examples:\n"
      "  rotviz render                                     the built-in default figure → default.png\n"
      "  rotviz render assets/scenes/cayley_rhombus.toml -o rhombus.png --theme dark\n"
      "  rotviz render assets/scenes/reference.toml -o reference.pdf --latex\n"
      "  rotviz render assets/scenes/*.toml -o figures/    several scenes, one GL context\n"
      "  rotviz render --axis 0,0,1 --angle 60 --width 3840 --height 2160 -o slide.png");
  cmd->callback([&action, options, cmd] {
    options->argv.clear();
    for (const auto* opt : cmd->get_options()) {
      for (const auto& value : opt->results()) options->argv.push_back(opt->get_name() + "=" + value);
    }
    action = [options] { return run_render(*options); };
  });
}

}  // namespace rotviz::app
