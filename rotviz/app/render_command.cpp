// SPDX-License-Identifier: MIT
// `rotviz render [SCENE...] [-o PATH] [flags]`: lecture figures as PNG (one GL context for
// all) or as PDF / SVG / EPS (the vector backend: no GL context at all).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "rotviz/app/commands.hpp"
#include "rotviz/app/errors.hpp"
#include "rotviz/app/figure_flags.hpp"
#include "rotviz/app/limits.hpp"
#include "rotviz/app/output_format.hpp"
#include "rotviz/app/scene.hpp"
#include "rotviz/app/vector_output.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::vector<std::string> scenes;
  std::optional<std::string> output;
  FigureFlags figure;
  std::optional<std::string> format;  ///< --format png|pdf|svg|eps (default: from -o's extension)
  bool latex = false;                 ///< --latex: PDF without label text + NAME.tex
  std::vector<std::string> argv;  ///< the flags as typed, recorded in the PNG
  bool times = false;
  bool quiet = false;
};

/// The extension of default file names: --format's, else .png.
std::string default_extension(const RenderOptions& o) {
  return o.format ? format_extension(parse_format(*o.format)) : std::string(".png");
}

/// Where each figure goes: -o FILE for one scene (default NAME.png), -o DIR for several.
std::vector<fs::path> output_paths(const RenderOptions& o, const std::vector<Scene>& scenes) {
  std::vector<fs::path> paths;
  if (scenes.size() == 1) {
    const fs::path p = o.output ? fs::path(*o.output) : fs::path(scenes[0].name + default_extension(o));
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw UsageError("-o: " + dir.string() + " is not a folder");
    if (!fs::is_directory(dir, ec)) throw UsageError("-o: the folder " + dir.string() + " does not exist");
    if (fs::is_directory(p, ec)) throw UsageError("-o: " + p.string() + " is a folder; give a file name");
    paths.push_back(p);
    return paths;
  }
  const fs::path dir = o.output ? fs::path(*o.output) : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError("-o: with several scenes -o names a folder, and " + dir.string() + " is none");
  std::set<std::string> seen;
  for (const auto& s : scenes) {
    if (!seen.insert(s.name).second) throw UsageError("two scenes are both named \"" + s.name + "\"; their figures would collide");
    paths.push_back(dir / (s.name + default_extension(o)));
  }
  return paths;
}

/// The flags as one line of printable ASCII (a PNG text value must be valid text; a stray
/// byte of an argument becomes '?').
std::string joined(const std::vector<std::string>& args) {
  std::string text;
  for (const auto& a : args) {
    if (!text.empty()) text += ' ';
    for (const char c : a) text += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  return text;
}

int run_render(const RenderOptions& o) {
  // Parse and check every input before any work.
  std::vector<Scene> scenes;
  if (o.scenes.empty()) scenes.push_back(default_scene());
  const auto allowed = allowed_folders(o.figure);
  for (const auto& file : o.scenes) scenes.push_back(load_scene(file, allowed));
  for (auto& s : scenes) {
    apply_figure_flags(o.figure, s);
    try {
      render::validate(s.figure);
    } catch (const std::invalid_argument& e) {
      throw UsageError(s.name + ": " + e.what());
    }
    limits::check_memory(s.figure.output);
  }
  const auto paths = output_paths(o, scenes);
  std::vector<OutputFormat> formats;
  for (const auto& p : paths) formats.push_back(output_format(p, o.format));
  const bool any_png = std::find(formats.begin(), formats.end(), OutputFormat::png) != formats.end();
  if (o.latex)
    for (std::size_t i = 0; i < paths.size(); ++i)
      if (formats[i] != OutputFormat::pdf)
        throw UsageError("--latex: writes a PDF and its .tex, but " + paths[i].string() + " is " +
                         std::string(format_name(formats[i])));

  // The GL context only when a PNG is asked for: vector figures need none.
  std::optional<render::Renderer> renderer;
  std::optional<render::Overlay> overlay;  // after the renderer: its GL objects go before the context
  if (any_png) {
    renderer.emplace();
    renderer->set_stage_timing(o.times);  // --times: wait for the GL after each stage to time it
    overlay.emplace();
  }
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const Scene& s = scenes[i];
    const auto analysis = core::analyze(s.rotation, s.point);
    if (formats[i] != OutputFormat::png) {
      const auto start = std::chrono::steady_clock::now();
      std::vector<render::Figure> figure;
      figure.push_back(render::build_figure(render::figure_input(analysis, s.rotation), s.figure,
                                            render::make_body(s.figure.body)));
      const std::chrono::duration<double, std::milli> build_ms = std::chrono::steady_clock::now() - start;
      const render::vector::DocumentInfo info{s.name, std::string("rotviz ") + kVersion, s.source_text, joined(o.argv)};
      std::vector<VectorPanel> panel;
      if (s.figure.overlay.enabled) panel.push_back({render::build_panel(analysis), s.figure.overlay, s.figure.style.theme});
      const auto st = write_vector(paths[i], formats[i], figure, info, o.latex, render::Durability::flush_to_disk, panel);
      if (!o.quiet)
        std::fprintf(stderr, "rotviz: wrote %s%s (%s, %d×%d px at 96 dpi, %zu bytes)\n", paths[i].c_str(),
                     o.latex ? " and its .tex" : "", std::string(format_name(formats[i])).c_str(),
                     s.figure.output.width, s.figure.output.height, st.bytes);
      if (o.times)
        std::fprintf(stderr, "rotviz: times (ms): build %.1f  hidden-surface %.1f  write %.1f\n", build_ms.count(),
                     st.hsr_ms, st.write_ms);
      continue;
    }
    const render::Image image = renderer->render(analysis, s.figure, s.rotation, overlay->pass(analysis, s.figure));
    render::PngEncodeOptions png;
    png.channels = s.figure.style.transparent_background ? render::PngChannels::rgba : render::PngChannels::rgb;
    png.text = {{"Software", std::string("rotviz ") + kVersion}, {"rotviz:scene", s.source_text},
                {"rotviz:flags", joined(o.argv)}};
    const auto encode_start = std::chrono::steady_clock::now();
    try {
      render::save_png(paths[i], image, png);
    } catch (const render::FileWriteError& e) {
      throw EnvironmentError(e.what());
    }
    const std::chrono::duration<double, std::milli> encode_ms = std::chrono::steady_clock::now() - encode_start;
    if (!o.quiet) std::fprintf(stderr, "rotviz: wrote %s (%d×%d)\n", paths[i].c_str(), image.width, image.height);
    if (o.times) {
      const auto& t = renderer->last_times();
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
  auto* cmd = root.add_subcommand("render", "Draw lecture figures (PNG, PDF, SVG, EPS) from scene files (default: the built-in figure)");
  cmd->add_option("scenes", options->scenes, "scene files (TOML); none = the built-in default figure");
  cmd->add_option("-o,--output", options->output,
                  "output file (one scene; .png, .pdf, .svg or .eps) or folder (several); default NAME.png");
  cmd->add_option("--format", options->format, "png, pdf, svg or eps (default: from -o's extension)")
      ->check(CLI::IsMember({"png", "pdf", "svg", "eps"}));
  cmd->add_flag("--latex", options->latex,
                "with a PDF: leave the label text out of it and write NAME.tex beside it, which sets the labels "
                "in the document's font (\\input it; needs graphicx and xcolor)");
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
