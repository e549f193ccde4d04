#include "app/scene.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/default_scene.hpp"
#include "app/errors.hpp"
#include "app/mesh_file.hpp"
#include "app/scene_reader.hpp"
#include "core/invalid_input.hpp"
#include "core/so3.hpp"
#include "core/spec.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;
using render::FigureOptions;

/// [rotation]: exactly one form of the foundation's item 8, then the check that it is one.
Eigen::Matrix3d read_rotation(SceneReader r) {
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
  if (nearest) a = core::nearest_rotation(a);
  if (const auto why = why_not_a_rotation(a, tolerance)) r.fail(form, *why);
  return a;
}

void read_show(SceneReader r, render::FigureElements& s) {
  const std::pair<const char*, bool*> keys[] = {
      {"frame", &s.frame},     {"fixed_point", &s.fixed_point}, {"body", &s.body},
      {"ghost", &s.ghost},     {"axis", &s.axis},               {"point", &s.point},
      {"v0", &s.v0},           {"v1", &s.v1},                   {"path", &s.path},
      {"rhombus", &s.rhombus}, {"d_plus", &s.d_plus},           {"d_minus", &s.d_minus},
      {"right_angle", &s.right_angle}, {"plane", &s.plane},     {"projections", &s.projections},
      {"arc", &s.arc},         {"eigenbasis", &s.eigenbasis},   {"labels", &s.labels}};
  for (const auto& [key, flag] : keys) *flag = r.boolean(key).value_or(*flag);
  r.finish();
}

void read_body(SceneReader r, render::BodyOptions& b, const fs::path& base_dir) {
  if (const auto kind = r.choice<render::BodyKind>(
          "kind", {{"standard", render::BodyKind::standard}, {"reference_box", render::BodyKind::reference_box}})) {
    b.kind = *kind;
  }
  if (const auto mesh = r.string("mesh")) {
    if (r.has("kind")) r.fail("mesh", "give either body.kind or body.mesh");
    b.mesh = load_obj_mesh(resolve_inside(base_dir, *mesh, r.where("mesh")), r.where("mesh"));
    b.kind = render::BodyKind::mesh;
  }
  b.scale = static_cast<float>(r.number("scale", 1e-3, 1e3).value_or(b.scale));
  b.opacity = static_cast<float>(r.number("opacity", 0.01, 1.0).value_or(b.opacity));
  b.ghost_opacity = static_cast<float>(r.number("ghost_opacity", 0.01, 1.0).value_or(b.ghost_opacity));
  b.edges = r.boolean("edges").value_or(b.edges);
  r.finish();
}

void read_camera(SceneReader r, render::CameraOptions& c) {
  c.azimuth_deg = r.number("azimuth", -360.0, 360.0).value_or(c.azimuth_deg);
  c.elevation_deg = r.number("elevation", -90.0, 90.0).value_or(c.elevation_deg);
  if (const auto* n = r.node("distance"); n && !(n->is_string() && n->as_string()->get() == "auto")) {
    c.distance = r.number("distance", 1e-3, 1e6);
  }
  if (const auto p = r.choice<render::Projection>(
          "projection", {{"orthographic", render::Projection::orthographic}, {"perspective", render::Projection::perspective}})) {
    c.projection = *p;
  }
  c.fov_deg = r.number("fov", 1.0, 119.0).value_or(c.fov_deg);
  c.margin = r.number("margin", 0.0, 0.45).value_or(c.margin);
  r.finish();
}

void read_style(SceneReader r, render::StyleOptions& s) {
  if (const auto t = r.choice<render::Theme>("theme", {{"light", render::Theme::light}, {"dark", render::Theme::dark}})) {
    s.theme = *t;
  }
  s.transparent_background = r.boolean("transparent_background").value_or(s.transparent_background);
  s.colorblind_safe = r.boolean("colorblind_safe").value_or(s.colorblind_safe);
  if (const auto w = r.number("line_width", 0.25, 64.0)) s.line_width_px = static_cast<float>(*w);
  if (const auto f = r.number("label_font", 4.0, 256.0)) s.label_font_px = static_cast<float>(*f);
  r.finish();
}

void read_overlay(SceneReader r, render::OverlayOptions& o) {
  o.enabled = r.boolean("enabled").value_or(o.enabled);
  if (const auto c = r.choice<render::Corner>("corner", {{"top-left", render::Corner::top_left},
                                                        {"top-right", render::Corner::top_right},
                                                        {"bottom-left", render::Corner::bottom_left},
                                                        {"bottom-right", render::Corner::bottom_right}})) {
    o.corner = *c;
  }
  o.scale = static_cast<float>(r.number("scale", 0.1, 10.0).value_or(o.scale));
  r.finish();
}

void read_output(SceneReader r, render::OutputOptions& o) {
  o.width = r.integer("width", 1, 8192).value_or(o.width);
  o.height = r.integer("height", 1, 8192).value_or(o.height);
  o.supersample = r.integer("supersample", 1, 4).value_or(o.supersample);
  if (o.width * o.supersample > 8192 || o.height * o.supersample > 8192) {
    r.fail("supersample", "width and height × supersample must be at most 8192, got " +
                              std::to_string(o.width * o.supersample) + "×" + std::to_string(o.height * o.supersample));
  }
  r.finish();
}

/// [animation]: frames, or duration × fps; path; easing.
void read_animation(SceneReader r, AnimationSettings& a) {
  const auto frames = r.integer("frames", 1, AnimationSettings::kMaxFrames);
  const auto fps = r.number("fps", 1.0, 1000.0);
  const auto duration = r.number("duration", 1e-3, 1e6);
  if (frames && duration) r.fail("duration", "give either animation.frames or animation.duration (× fps), not both");
  if (fps) a.fps = *fps;
  if (frames) a.frames = *frames;
  if (duration) {
    const double n = std::round(*duration * a.fps);
    if (n < 1 || n > AnimationSettings::kMaxFrames) {
      char text[160];
      std::snprintf(text, sizeof text, "duration × fps = %g frames; must be in [1, %d]", n, AnimationSettings::kMaxFrames);
      r.fail("duration", text);
    }
    a.frames = static_cast<int>(n);
  }
  if (const auto p = r.choice<AnimationPath>("path", {{"geodesic", AnimationPath::geodesic}, {"cayley", AnimationPath::cayley}})) {
    a.path = *p;
  }
  if (const auto e = r.choice<Easing>("easing", {{"linear", Easing::linear}, {"ease-in-out", Easing::ease_in_out}})) {
    a.easing = *e;
  }
  r.finish();
}

}  // namespace

std::optional<std::string> why_not_a_rotation(const Eigen::Matrix3d& a, const core::OrthogonalityTolerance& tolerance) {
  const auto kind = core::classify(a, tolerance);
  if (kind == core::Classification::rotation) return std::nullopt;
  char text[200];
  std::snprintf(text, sizeof text, "not a rotation (det = %.3f, ‖AᵀA − I‖ = %.2e): %s", core::determinant(a),
                core::orthogonality_residual(a),
                kind == core::Classification::reflection ? "it is a reflection"
                                                         : "it is not orthogonal (nearest_rotation = true projects it)");
  return text;
}

Scene default_scene() {
  // Every key at its default. This text is what the PNG records, and rendering it remakes the figure.
  static const std::string kText =
      "# The built-in default figure of rotviz: every key at its default\n"
      "# (rotation 100 deg about (0.3, 0.5, 0.81), point [1.0, 0.6, 0.3]).\n";
  return parse_scene(kText, "default", ".");
}

Scene parse_scene(const std::string& text, const std::string& file, const fs::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw UsageError(file + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  Scene scene;
  scene.rotation = default_rotation();
  scene.point = default_point();
  scene.name = fs::path(file).stem().string();
  scene.source_text = text;
  SceneReader r(root, file, "");
  r.string("title");  // free text for people; not drawn
  if (auto t = r.table("rotation")) scene.rotation = read_rotation(*t);
  if (const auto p = r.vector3("point")) scene.point = *p;
  if (auto t = r.table("show")) read_show(*t, scene.figure.show);
  if (auto t = r.table("body")) read_body(*t, scene.figure.body, base_dir);
  if (auto t = r.table("camera")) read_camera(*t, scene.figure.camera);
  if (auto t = r.table("style")) read_style(*t, scene.figure.style);
  if (auto t = r.table("overlay")) read_overlay(*t, scene.figure.overlay);
  if (auto t = r.table("output")) read_output(*t, scene.figure.output);
  if (auto t = r.table("animation")) read_animation(*t, scene.animation);
  r.finish();
  return scene;
}

Scene load_scene(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError(path.string() + ": is a directory, not a scene file");
  if (!in) throw UsageError(path.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  if (content.find('\0') != std::string::npos) throw UsageError(path.string() + ": is a binary file, not a TOML scene");
  return parse_scene(content, path.string(), path.parent_path().empty() ? fs::path(".") : path.parent_path());
}

}  // namespace rotviz::app
