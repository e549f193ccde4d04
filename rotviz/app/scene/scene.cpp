// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/scene.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "rotviz/app/scene/default_scene.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/figure/option_names.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/scene/mesh_file.hpp"
#include "rotviz/app/scene/reader.hpp"
#include "rotviz/app/scene/toml_guard.hpp"
#include "rotviz/core/invalid_input.hpp"
#include "rotviz/core/so3.hpp"
#include "rotviz/core/spec.hpp"
#include "rotviz/render/figure/caption.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;
using render::figure::FigureOptions;

/// [rotation]: exactly one form of the foundation's item 8, then the check that it is one.
/// `turns` receives the elementary turns of rotation.euler (for [animation] euler_steps).
Eigen::Matrix3d read_rotation(SceneReader r, std::vector<core::ElementaryTurn>& turns,
                              std::optional<render::figure::GivenEulerAngles>& given_euler) {
  std::optional<core::RotationSpec> spec;
  std::string form;
  const auto give = [&](std::string_view key, core::RotationSpec s) {
    if (spec) r.fail(key, "the rotation is already given by rotation." + form + "; give only one form");
    spec = std::move(s);
    form = key;
  };
  if (const auto m = r.numbers("matrix", 9)) {
    core::MatrixSpec s;
    std::copy(m->begin(), m->end(), s.row_major.begin());
    give("matrix", s);
  }
  const auto axis = r.vector3("axis");
  const auto angle = r.angle_rad("angle");
  if (axis && !angle) r.fail("axis", "needs rotation.angle");
  if (angle && !axis) r.fail("angle", "needs rotation.axis");
  if (axis) give("axis", core::AxisAngleSpec{*axis, *angle});
  if (const auto b = r.vector3("gibbs")) give("gibbs", core::GibbsSpec{*b});
  if (const auto q = r.numbers("quaternion", 4)) give("quaternion", core::QuaternionSpec{(*q)[0], (*q)[1], (*q)[2], (*q)[3]});
  if (const auto v = r.angles_rad("rotvec", 3)) give("rotvec", core::RotvecSpec{Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2])});
  if (auto euler = r.table("euler")) {
    const auto order = euler->string("order");
    const auto angles = euler->angles_rad("angles", 3);
    if (!order) euler->fail("order", "missing (such as \"ZYX\"; upper case intrinsic, lower case extrinsic)");
    if (!angles) euler->fail("angles", "missing (three angles)");
    euler->finish();
    give("euler", core::EulerSpec{*order, {(*angles)[0], (*angles)[1], (*angles)[2]}});
  }
  const bool nearest = r.boolean("nearest_rotation").value_or(false);
  core::OrthogonalityTolerance tolerance;
  if (const auto t = r.number("tolerance", 1e-15, 0.5)) tolerance.frobenius = tolerance.determinant = *t;
  r.finish();
  if (!spec) r.fail("matrix", "no rotation given (one of matrix, axis + angle, gibbs, quaternion, rotvec, euler)");

  Eigen::Matrix3d a;
  try {
    a = core::matrix_from_spec(*spec);
  } catch (const core::InvalidInput& e) {
    r.fail(form, e.what());
  }
  if (const auto* euler = std::get_if<core::EulerSpec>(&*spec)) {
    if (const auto order = core::parse_euler_order(euler->order).order) {
      const auto in_order = core::euler_turns_in_order(*order, euler->angles_rad);
      turns.assign(in_order.begin(), in_order.end());
    }
    const double deg = 180.0 / std::numbers::pi;
    given_euler = render::figure::GivenEulerAngles{euler->order, {euler->angles_rad[0] * deg, euler->angles_rad[1] * deg,
                                                          euler->angles_rad[2] * deg}};
  }
  if (nearest) a = core::nearest_rotation(a);
  if (const auto why = why_not_a_rotation(a, tolerance)) r.fail(form, *why);
  return a;
}

void read_show(SceneReader r, render::figure::FigureElements& s) {
  for (const auto& [key, member] : render::figure::kElementNames) s.*member = r.boolean(key).value_or(s.*member);
  r.finish();
}

void read_body(SceneReader r, render::figure::BodyOptions& b, const PathRules& paths, std::vector<InputFile>& inputs) {
  if (const auto kind = r.choice("kind", render::figure::kBodyKindNames)) {
    b.kind = *kind;
  }
  if (const auto mesh = r.string("mesh")) {
    if (r.has("kind")) r.fail("mesh", "give either body.kind or body.mesh");
    InputFile input;
    b.mesh = load_scene_mesh(paths, *mesh, r.where("mesh"), &input);
    inputs.push_back(input);
    b.kind = render::figure::BodyKind::mesh;
  }
  b.scale = static_cast<float>(r.number("scale", 1e-3, 1e3).value_or(b.scale));
  b.opacity = static_cast<float>(r.number("opacity", 0.01, 1.0).value_or(b.opacity));
  b.ghost_opacity = static_cast<float>(r.number("ghost_opacity", 0.01, 1.0).value_or(b.ghost_opacity));
  b.edges = r.boolean("edges").value_or(b.edges);
  r.finish();
}

void read_camera(SceneReader r, render::figure::CameraOptions& c) {
  c.azimuth_deg = r.number("azimuth", -360.0, 360.0).value_or(c.azimuth_deg);
  c.elevation_deg = r.number("elevation", -90.0, 90.0).value_or(c.elevation_deg);
  if (const auto* n = r.node("distance"); n && !(n->is_string() && n->as_string()->get() == "auto")) {
    c.distance = r.number("distance", 1e-3, 1e6);
  }
  if (const auto p = r.choice("projection", render::figure::kProjectionNames)) {
    c.projection = *p;
  }
  c.fov_deg = r.number("fov", 1.0, 119.0).value_or(c.fov_deg);
  c.margin = r.number("margin", 0.0, 0.45).value_or(c.margin);
  r.finish();
}

/// A label font as a scene gives it: a fontconfig family, or a font file (a path, resolved as
/// a scene's paths are: beneath its folder or an --allow-path folder).
std::string scene_label_font(const std::string& given, const PathRules& paths, const std::string& where) {
  const bool file = given.find('/') != std::string::npos || given.ends_with(".otf") || given.ends_with(".ttf") ||
                    given.ends_with(".ttc") || given.ends_with(".OTF") || given.ends_with(".TTF");
  return file ? resolve_scene_path(paths, given, where).string() : given;
}

void read_style(SceneReader r, render::figure::StyleOptions& s, const PathRules& paths) {
  if (const auto t = r.choice("theme", render::figure::kThemeNames)) {
    s.theme = *t;
  }
  s.transparent_background = r.boolean("transparent_background").value_or(s.transparent_background);
  s.colorblind_safe = r.boolean("colorblind_safe").value_or(s.colorblind_safe);
  if (const auto w = r.number("line_width", 0.25, 64.0)) s.line_width_px = static_cast<float>(*w);
  if (const auto f = r.number("label_font", 4.0, 256.0)) s.label_font_px = static_cast<float>(*f);
  if (const auto t = r.string("label_typeface")) {
    if (t->empty()) r.fail("label_typeface", "is empty (a fontconfig family such as \"STIXGeneral\", or a font file)");
    s.label_typeface = scene_label_font(*t, paths, r.where("label_typeface"));
  }
  if (const auto d = r.choice<render::figure::VectorDecoration>("vector_decoration", {{"plain", render::figure::VectorDecoration::plain},
                                                                              {"arrow", render::figure::VectorDecoration::arrow},
                                                                              {"bold", render::figure::VectorDecoration::bold}})) {
    s.vector_decoration = *d;
  }
  r.finish();
}

void read_overlay(SceneReader r, render::figure::OverlayOptions& o) {
  o.enabled = r.boolean("enabled").value_or(o.enabled);
  if (const auto c = r.choice("corner", render::figure::kCornerNames)) {
    o.corner = *c;
  }
  o.scale = static_cast<float>(r.number("scale", 0.1, 10.0).value_or(o.scale));
  if (const auto rows = r.strings("rows")) {
    std::string known;
    for (const auto& [name, section] : render::figure::kPanelSectionNames) known += (known.empty() ? "" : ", ") + std::string(name);
    if (rows->empty()) r.fail("rows", "is empty (one or more of: " + known + "; enabled = false leaves the panel out)");
    o.rows.clear();
    for (const std::string& row : *rows) {
      const auto* it = std::find_if(std::begin(render::figure::kPanelSectionNames), std::end(render::figure::kPanelSectionNames),
                                    [&](const render::figure::PanelSectionName& n) { return row == n.name; });
      if (it == std::end(render::figure::kPanelSectionNames)) r.fail("rows", "unknown row \"" + row + "\" (one of: " + known + ")");
      if (std::find(o.rows.begin(), o.rows.end(), it->section) != o.rows.end()) r.fail("rows", "\"" + row + "\" is listed twice");
      o.rows.push_back(it->section);
    }
  }
  r.finish();
}

/// [output]: sizes only. The file a figure goes to comes from the command line, never a scene.
void read_output(SceneReader r, render::figure::OutputOptions& o) {
  // The renderer's fixed limits (rotviz/app/base/limits.hpp), then the pixel limit, which can be raised.
  const auto size = [&](std::string_view key, int hi, int fallback) {
    const auto v = r.integer64(key);
    if (v && (*v < 1 || *v > hi)) {
      r.fail(key, "must be in [1, " + std::to_string(hi) + "], got " + std::to_string(*v) +
                      (*v > hi ? " (a fixed limit of the renderer)" : ""));
    }
    return v ? static_cast<int>(*v) : fallback;
  };
  o.width = size("width", limits::kMaxSide, o.width);
  o.height = size("height", limits::kMaxSide, o.height);
  o.supersample = size("supersample", limits::kMaxSupersample, o.supersample);
  if (o.width * o.supersample > limits::kMaxSide || o.height * o.supersample > limits::kMaxSide) {
    r.fail("supersample", "width and height × supersample must be at most 8192, got " +
                              std::to_string(o.width * o.supersample) + "×" + std::to_string(o.height * o.supersample) +
                              " (the renderer's largest side, a fixed limit)");
  }
  const char* pixel_key = r.has("supersample") ? "supersample" : r.has("height") ? "height" : "width";
  limits::check_pixels(o, r.where(pixel_key));
  r.finish();
}

/// [[animation.stages]]: caption, seconds, show (element names), motion.
AnimationStage read_stage(SceneReader r, const render::figure::FigureElements& shown) {
  AnimationStage stage;
  if (const auto c = r.string("caption")) {
    if (rotviz::text::decode_utf8(*c).size() > render::figure::kMaxCaptionChars) {
      r.fail("caption", "at most " + std::to_string(render::figure::kMaxCaptionChars) + " characters (one line of the panel)");
    }
    if (const auto cp = render::figure::unprintable_in_panel(*c)) {
      char text[120];
      std::snprintf(text, sizeof text, "the panel's font cannot print the character U+%04X", static_cast<unsigned>(*cp));
      r.fail("caption", text);
    }
    stage.caption = *c;
  }
  stage.seconds = r.number("seconds", 1e-3, 3600.0).value_or(stage.seconds);
  stage.motion = r.boolean("motion").value_or(stage.motion);
  for (const std::string& name : r.strings("show").value_or(std::vector<std::string>{})) {
    const auto* e = std::find_if(std::begin(render::figure::kElementNames), std::end(render::figure::kElementNames),
                                 [&](const render::figure::ElementName& n) { return name == n.name; });
    if (e == std::end(render::figure::kElementNames)) {
      std::string known;
      for (const auto& n : render::figure::kElementNames) known += (known.empty() ? "" : ", ") + std::string(n.name);
      r.fail("show", "unknown element \"" + name + "\" (one of: " + known + ")");
    }
    if (!(shown.*(e->member))) r.fail("show", "\"" + name + "\" is off in [show]: turn it on there to stage it");
    stage.show.push_back(e->member);
  }
  r.finish();
  return stage;
}

/// [animation]: frames, or duration × fps, or stages; path; easing; compare; orbit; fade.
void read_animation(SceneReader r, AnimationSettings& a, const render::figure::FigureElements& shown,
                    const std::vector<core::ElementaryTurn>& euler_turns) {
  const std::int64_t max_frames = limits::kFrames.value();  // ROTVIZ_MAX_FRAMES, rotviz/app/base/limits.hpp
  const auto frames = r.integer64("frames");
  if (frames && (*frames < 1 || *frames > max_frames)) {
    r.fail("frames", "must be in [1, " + std::to_string(max_frames) + "], got " + std::to_string(*frames) +
                         (*frames > max_frames ? limits::kFrames.how_to_raise(max_frames) : ""));
  }
  const auto fps = r.number("fps", 1.0, 1000.0);
  const auto duration = r.number("duration", 1e-3, 1e6);
  if (frames && duration) r.fail("duration", "give either animation.frames or animation.duration (× fps), not both");
  if (fps) a.fps = *fps;
  if (frames) a.frames = static_cast<int>(*frames);
  auto frames_of = [&](double seconds, std::string_view key) {
    const double n = std::round(seconds * a.fps);
    if (n < 1 || n > static_cast<double>(max_frames)) {
      char text[160];
      std::snprintf(text, sizeof text, "%g s × fps = %g frames; must be in [1, %lld]", seconds, n,
                    static_cast<long long>(max_frames));
      r.fail(key, text + (n > static_cast<double>(max_frames) ? limits::kFrames.how_to_raise(max_frames) : ""));
    }
    return static_cast<int>(n);
  };
  if (duration) a.frames = frames_of(*duration, "duration");
  if (const auto p = r.choice("path", kPathNames)) {
    a.path = *p;
  }
  if (const auto e = r.choice("easing", kEasingNames)) {
    a.easing = *e;
  }
  a.compare = r.boolean("compare").value_or(a.compare);
  if (const auto orbit = r.angle_rad("orbit")) {
    if (!(std::abs(*orbit) <= 4 * std::numbers::pi)) r.fail("orbit", "must be within ±720°");
    a.orbit_deg = *orbit * 180.0 / std::numbers::pi;
  }
  a.fade_s = r.number("fade", 0.0, 60.0).value_or(a.fade_s);
  if (auto stages = r.tables("stages")) {
    if (frames || duration) {
      r.fail(frames ? "frames" : "duration", "a staged animation's length is the sum of its stages' seconds; remove it");
    }
    if (stages->empty()) r.fail("stages", "needs at least one stage");
    double total = 0;
    for (SceneReader& stage : *stages) {
      a.stages.push_back(read_stage(stage, shown));
      total += a.stages.back().seconds;
    }
    a.frames = frames_of(total, "stages");
  }
  if (r.boolean("euler_steps").value_or(false)) {
    if (euler_turns.empty()) r.fail("euler_steps", "needs the rotation given as rotation.euler (its three turns)");
    if (a.compare) r.fail("euler_steps", "cannot be combined with animation.compare");
    const auto motions = std::count_if(a.stages.begin(), a.stages.end(), [](const AnimationStage& s) { return s.motion; });
    if (motions != 4) {
      r.fail("euler_steps", "needs exactly four stages with motion = true (turn 1, turn 2, turn 3, the single turn "
                            "about ω), got " + std::to_string(motions));
    }
    a.euler_steps = euler_turns;
  }
  r.finish();
}

}  // namespace

std::optional<std::string> why_not_a_rotation(const Eigen::Matrix3d& a, const core::OrthogonalityTolerance& tolerance,
                                              const char* projection) {
  const auto kind = core::classify(a, tolerance);
  if (kind == core::Classification::rotation) return std::nullopt;
  char text[240];
  std::snprintf(text, sizeof text, "not a rotation (det = %.3f, ‖AᵀA − I‖ = %.2e): %s%s%s", core::determinant(a),
                core::orthogonality_residual(a),
                kind == core::Classification::reflection ? "it is a reflection" : "it is not orthogonal (",
                kind == core::Classification::reflection ? "" : projection,
                kind == core::Classification::reflection ? "" : " projects it)");
  return text;
}

static void read_explore(SceneReader r, ExploreSettings& e) {  // [explore]
  if (auto angles = r.angles_rad("angles", 0)) {
    if (angles->size() > static_cast<std::size_t>(ExploreSettings::kMaxAngles)) {
      r.fail("angles", "at most " + std::to_string(ExploreSettings::kMaxAngles) + " angles, got " +
                           std::to_string(angles->size()));
    }
    e.angles_rad = std::move(*angles);
  }
  if (const auto steps = r.integer("steps", 2, 201)) e.steps = *steps;
  r.finish();
}

Scene default_scene() {
  // Every key at its default. This text is what the PNG records, and rendering it remakes the figure.
  static const std::string kText =
      "# The built-in default figure of rotviz: every key at its default\n"
      "# (rotation 100 deg about (0.3, 0.5, 0.81), point [1.0, 0.6, 0.3]).\n";
  return parse_scene(kText, "default", ".");
}

Scene parse_scene(const std::string& text, const std::string& file, const fs::path& base_dir,
                  const std::vector<fs::path>& allowed) {
  check_toml_text(text, file);  // rotviz/app/scene/toml_guard.hpp: text toml++ 3.3.0 cannot parse safely
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw UsageError(file + ":" + std::to_string(e.source().begin.line) + ": " + one_line(e.description()));
  }
  Scene scene;
  scene.rotation = default_rotation();
  scene.point = default_point();
  scene.name = fs::path(file).stem().string();
  scene.source_text = text;
  SceneReader r(root, file, "");
  r.string("title");  // free text for people; not drawn
  if (auto t = r.table("rotation")) scene.rotation = read_rotation(*t, scene.euler_turns, scene.figure.overlay.euler);
  if (const auto p = r.vector3("point", -limits::kMaxPointCoordinate, limits::kMaxPointCoordinate)) scene.point = *p;
  if (auto t = r.table("show")) read_show(*t, scene.figure.show);
  if (auto t = r.table("body")) read_body(*t, scene.figure.body, PathRules{base_dir, allowed}, scene.inputs);
  if (auto t = r.table("camera")) read_camera(*t, scene.figure.camera);
  if (auto t = r.table("style")) read_style(*t, scene.figure.style, PathRules{base_dir, allowed});
  if (auto t = r.table("overlay")) read_overlay(*t, scene.figure.overlay);
  if (auto t = r.table("output")) read_output(*t, scene.figure.output);
  if (auto t = r.table("animation")) read_animation(*t, scene.animation, scene.figure.show, scene.euler_turns);
  if (auto t = r.table("explore")) read_explore(*t, scene.explore);
  r.finish();
  return scene;
}

Scene load_scene(const fs::path& path, const std::vector<fs::path>& allowed) {
  std::error_code ec;
  // "-" is standard input (`rotviz scene fig.png | rotviz render -`): named <stdin> in messages,
  // its relative paths resolved against the working directory.
  const bool from_stdin = path == "-";
  const fs::path shown = from_stdin ? fs::path("<stdin>") : path;
  if (!from_stdin && fs::is_directory(path, ec)) throw UsageError(path.string() + ": is a directory, not a scene file");
  // Any readable file, a pipe too (`rotviz render <(…)`), read up to the limit.
  const int fd = from_stdin ? ::fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 0) : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw UsageError(shown.string() + ": cannot open the scene file: " + std::strerror(errno));
  const std::int64_t limit = limits::kSceneBytes.value();
  std::string content;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw UsageError(shown.string() + ": cannot read the scene file: " + std::strerror(error));
    }
    if (n == 0) break;
    content.append(buffer, static_cast<std::size_t>(n));
    if (static_cast<std::int64_t>(content.size()) > limit) {
      ::close(fd);
      throw UsageError(shown.string() + ": the scene file is larger than " + std::to_string(limit) + " bytes" +
                       limits::kSceneBytes.how_to_raise(limit));
    }
  }
  const InputFile input = input_file_of(fd, path);
  ::close(fd);
  if (content.find('\0') != std::string::npos) throw UsageError(shown.string() + ": is a binary file, not a TOML scene");
  if (content.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw UsageError(shown.string() + ": the scene file is empty (without a scene file rotviz draws its built-in default)");
  }
  if (from_stdin) {
    Scene scene = parse_scene(content, "<stdin>", ".", allowed);
    scene.name = "stdin";  // the default output stdin.png
    return scene;
  }
  Scene scene = parse_scene(content, path.string(), path.parent_path().empty() ? fs::path(".") : path.parent_path(), allowed);
  scene.inputs.insert(scene.inputs.begin(), input);
  return scene;
}

}  // namespace rotviz::app
