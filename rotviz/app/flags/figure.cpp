// SPDX-License-Identifier: MIT
#include "rotviz/app/flags/figure.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <cstdlib>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/figure/option_names.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/scene/mesh_file.hpp"
#include "rotviz/app/flags/named_value.hpp"
#include "rotviz/app/flags/number.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/spec.hpp"
#include "rotviz/render/figure/figure.hpp"

namespace rotviz::app {

void add_figure_flags(CLI::App& cmd, FigureFlags& f) {
  add_rotation_flags(cmd, f.rotation);
  cmd.add_flag("--nearest-rotation", f.nearest_rotation,
               "replace the given matrix by its nearest rotation (SVD) first, as analyze does; exit 2 when it is not unique")
      ->group("Rotation");
  cmd.add_option("--point", f.point, "the point v₀ = x,y,z (default: a corner of the body)")->group("Rotation");
  cmd.add_option("--width", f.width, "output width in pixels, 1..8192")->check(decimal_integer())->group("Output");
  cmd.add_option("--height", f.height, "output height in pixels, 1..8192")->check(decimal_integer())->group("Output");
  cmd.add_option("--supersample", f.supersample, "render N× larger and downsample, 1..4 (print quality)")->check(decimal_integer())->group("Output");
  // The GL context's API, for this run: the renderer reads ROTVIZ_GL (rotviz/render/gl/context.hpp).
  cmd.add_option_function<std::string>(
         "--gl", [](const std::string& api) { setenv("ROTVIZ_GL", api.c_str(), 1); },
         "GL context: auto (EGL, else OSMesa), egl or osmesa (default: $ROTVIZ_GL, else auto)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->type_name("auto|egl|osmesa")
      ->group("Output");
  cmd.add_option("--theme", f.theme, "light (print) or dark (slides)")->type_name("light|dark")->group("Style");
  cmd.add_flag("--transparent", f.transparent, "transparent background (RGBA PNG)")->group("Style");
  cmd.add_flag("--colorblind", f.colorblind, "colour-blind-safe palette (Okabe–Ito)")->group("Style");
  cmd.add_option("--azimuth", f.azimuth, "camera azimuth in degrees, from +x towards +y")->check(decimal_number())->group("Camera");
  cmd.add_option("--elevation", f.elevation, "camera elevation in degrees above the xy-plane")->check(decimal_number())->group("Camera");
  cmd.add_option("--projection", f.projection, "orthographic or perspective")->type_name("orthographic|perspective")->group("Camera");
  cmd.add_option("--body", f.body, "standard or reference_box")->type_name("standard|reference_box")->group("Style");
  cmd.add_flag("--no-overlay", f.no_overlay, "leave out the ImGui panel")->group("Style");
  cmd.add_flag("--no-labels", f.no_labels, "leave out the labels v₀, v₁, d⁺, …")->group("Style");
  cmd.add_option("--label-font", f.label_font,
                 "the labels' font: a fontconfig family or a font file (default STIXGeneral, from fonts-stix)")
      ->type_name("NAME|FILE")
      ->group("Style");
  cmd.add_option("--vector-decoration", f.vector_decoration,
                 "how the labels of vectors (v, d, ω, c) are marked: plain (italic), arrow (as \\vec) or bold")
      ->type_name("plain|arrow|bold")
      ->group("Style");
  cmd.add_option("--allow-path", f.allow_paths,
                 "let the scene's paths (body.mesh) reach files under DIR too; repeatable (default: only the "
                 "scene's own folder)")
      ->type_name("DIR")
      ->allow_extra_args(false)  // one DIR per --allow-path: a scene file after it stays a scene
      ->group("Input");
}

std::vector<std::filesystem::path> allowed_folders(const FigureFlags& f) { return allowed_folders(f.allow_paths); }

namespace {

/// A rotation flag: the scene's A, and the Euler turns (and angles in the panel) that follow it.
void apply_rotation_flags(const FigureFlags& f, Scene& scene) {
  auto& fig = scene.figure;
  if (f.nearest_rotation && !rotation_spec_from_flags(f.rotation)) {
    throw UsageError("--nearest-rotation: needs a rotation flag (--matrix, …); a scene file's rotation is projected "
                     "by rotation.nearest_rotation = true");
  }
  if (auto a = rotation_matrix_from_flags(f.rotation)) {
    if (f.nearest_rotation) a = nearest_rotation_for_flag(*a);
    if (const auto why = why_not_a_rotation(*a, {}, "--nearest-rotation")) throw UsageError(rotation_flag_name(f.rotation) + ": " + *why);
    scene.rotation = *a;
    // The Euler turns follow the flag: an animation playing them (animation.euler_steps) plays
    // the flag's, and needs the rotation given as --euler.
    scene.euler_turns.clear();
    fig.overlay.euler.reset();  // the panel's euler section prints the flag's angles, or says there are none
    if (const auto spec = rotation_spec_from_flags(f.rotation)) {
      if (const auto* euler = std::get_if<core::EulerSpec>(&*spec)) {
        const double deg = 180.0 / M_PI;
        fig.overlay.euler = render::figure::GivenEulerAngles{
            euler->order, {euler->angles_rad[0] * deg, euler->angles_rad[1] * deg, euler->angles_rad[2] * deg}};
        if (const auto order = core::parse_euler_order(euler->order).order) {
          const auto turns = core::euler_turns_in_order(*order, euler->angles_rad);
          scene.euler_turns.assign(turns.begin(), turns.end());
        }
      }
    }
    if (!scene.animation.euler_steps.empty()) {
      if (scene.euler_turns.empty()) {
        throw UsageError(rotation_flag_name(f.rotation) +
                         ": the scene plays Euler angles step by step (animation.euler_steps); give the rotation as --euler");
      }
      scene.animation.euler_steps = scene.euler_turns;
    }
  }
}

/// --width, --height, --supersample: each in range, and together within the renderer's limits.
void apply_size_flags(const FigureFlags& f, Scene& scene) {
  auto& fig = scene.figure;
  const auto in_range = [](const char* flag, int value, int lo, int hi, const char* fixed) {
    if (value < lo || value > hi) {
      throw UsageError(std::string(flag) + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                       std::to_string(value) + (value > hi ? fixed : ""));
    }
    return value;
  };
  constexpr const char* kFixedSide = " (the renderer's largest side, a fixed limit)";
  constexpr const char* kFixedSupersample = " (a fixed limit of the renderer)";
  if (f.width) fig.output.width = in_range("--width", *f.width, 1, limits::kMaxSide, kFixedSide);
  if (f.height) fig.output.height = in_range("--height", *f.height, 1, limits::kMaxSide, kFixedSide);
  if (f.supersample) {
    fig.output.supersample = in_range("--supersample", *f.supersample, 1, limits::kMaxSupersample, kFixedSupersample);
  }
  // The flags that set the size, for messages ("--width/--supersample"); none: the scene's.
  std::string size_flags;
  for (const auto& [given, name] : {std::pair{f.width.has_value(), "--width"}, std::pair{f.height.has_value(), "--height"},
                                    std::pair{f.supersample.has_value(), "--supersample"}}) {
    if (given) size_flags += (size_flags.empty() ? "" : "/") + std::string(name);
  }
  const std::string size_where = size_flags.empty() ? scene.name + ": output" : size_flags;
  if (fig.output.width * fig.output.supersample > limits::kMaxSide ||
      fig.output.height * fig.output.supersample > limits::kMaxSide) {
    throw UsageError(size_where + ": width and height × supersample must be at most 8192, got " +
                     std::to_string(fig.output.width * fig.output.supersample) + "×" +
                     std::to_string(fig.output.height * fig.output.supersample) + kFixedSide);
  }
  limits::check_pixels(fig.output, size_where);
}

/// Theme, projection, body, camera angles and the style switches.
void apply_style_flags(const FigureFlags& f, render::figure::FigureOptions& fig) {
  fig.style.theme = named(render::figure::kThemeNames, f.theme, "--theme", "theme").value_or(fig.style.theme);
  fig.camera.projection = named(render::figure::kProjectionNames, f.projection, "--projection", "projection").value_or(fig.camera.projection);
  fig.body.kind = named(render::figure::kBodyKindNames, f.body, "--body", "body").value_or(fig.body.kind);
  if (f.azimuth) {
    if (!(*f.azimuth >= -360 && *f.azimuth <= 360)) throw UsageError("--azimuth: must be in [-360, 360]");
    fig.camera.azimuth_deg = *f.azimuth;
  }
  if (f.elevation) {
    if (!(*f.elevation >= -90 && *f.elevation <= 90)) throw UsageError("--elevation: must be in [-90, 90]");
    fig.camera.elevation_deg = *f.elevation;
  }
  if (f.transparent) fig.style.transparent_background = true;
  if (f.colorblind) fig.style.colorblind_safe = true;
  if (f.no_overlay) fig.overlay.enabled = false;
  if (f.no_labels) fig.show.labels = false;
  if (f.label_font) {
    if (f.label_font->empty()) throw UsageError("--label-font: the name is empty (a fontconfig family or a font file)");
    fig.style.label_typeface = *f.label_font;
  }
  if (f.vector_decoration) {
    const auto d = render::figure::parse_vector_decoration(*f.vector_decoration);
    if (!d) throw UsageError("--vector-decoration: unknown decoration \"" + *f.vector_decoration + "\" (plain, arrow or bold)");
    fig.style.vector_decoration = *d;
  }
}

}  // namespace

void apply_figure_flags(const FigureFlags& f, Scene& scene) {
  apply_rotation_flags(f, scene);
  if (f.point) {
    const auto p = parse_numbers(*f.point, 3, "--point");
    limits::check_point_coordinates(p, "--point");
    scene.point = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  apply_size_flags(f, scene);
  apply_style_flags(f, scene.figure);
}

void prepare_still(Scene& scene, const FigureFlags& flags) {
  apply_figure_flags(flags, scene);
  try {
    render::figure::validate(scene.figure);
  } catch (const std::invalid_argument& e) {
    throw UsageError(scene.name + ": " + e.what());
  }
  limits::check_memory(scene.figure.output);
}

}  // namespace rotviz::app
