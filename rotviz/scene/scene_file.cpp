// SPDX-License-Identifier: MIT
// rotviz::scene over the programs' scene code (rotviz/app/scene): the same reader, checks and
// TOML writer, behind types that hold no app/ header.
#include "rotviz/scene/scene_file.hpp"

#include <toml++/toml.h>

#include <stdexcept>
#include <utility>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/scene/default_scene.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/app/scene/toml_writer.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_text.hpp"
#include "rotviz/render/figure/option_names.hpp"

namespace rotviz::scene {
namespace {

namespace fs = std::filesystem;

/// The checks `rotviz render` adds to a parsed scene (rotviz/app/flags/figure.cpp: prepare_still).
Scene checked(app::Scene parsed, const fs::path& folder) {
  try {
    render::figure::validate(parsed.figure);
  } catch (const std::invalid_argument& e) {
    throw SceneError(parsed.name + ": " + e.what());
  }
  Scene s;
  s.name = std::move(parsed.name);
  s.rotation = parsed.rotation;
  s.point = parsed.point;
  s.figure = std::move(parsed.figure);
  s.source_text = std::move(parsed.source_text);
  s.folder = folder;
  return s;
}

toml::array numbers(const double* values, int count) {
  toml::array a;
  for (int i = 0; i < count; ++i) a.push_back(values[i]);
  return a;
}

toml::table& sub_table(toml::table& root, std::string_view name) {
  if (auto* t = root[name].as_table()) return *t;
  return *root.insert_or_assign(name, toml::table{}).first->second.as_table();
}

template <class T>
void set_or_erase(toml::table& table, std::string_view key, const std::optional<T>& value) {
  if (value) table.insert_or_assign(key, static_cast<double>(*value));
  else table.erase(key);
}

/// The scene's values written over the tables of its source text (or an empty one).
toml::table scene_table(const Scene& s) {
  toml::table root;
  std::optional<app::Scene> source;
  if (!s.source_text.empty()) {
    source = app::parse_scene(s.source_text, s.name + " (its source text)", s.folder);
    root = toml::parse(s.source_text);
  }
  // The rotation: the source's own form while A is unchanged (Euler angles keep the panel's euler
  // section), else the matrix itself, whose 17 significant digits give back the same doubles.
  if (!source || source->rotation != s.rotation) {
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> m = s.rotation;
    root.insert_or_assign("rotation", toml::table{{"matrix", numbers(m.data(), 9)}});
  }
  root.insert_or_assign("point", numbers(s.point.data(), 3));
  const render::figure::FigureOptions& f = s.figure;

  auto& show = sub_table(root, "show");
  for (const auto& e : render::figure::kElementNames) show.insert_or_assign(e.name, f.show.*(e.member));

  auto& body = sub_table(root, "body");
  if (f.body.kind == render::figure::BodyKind::mesh) {
    if (!body.contains("mesh")) {
      throw SceneError(s.name + ": body: a mesh body is written as the file it was read from (body.mesh of "
                                "source_text), and this scene has none");
    }
  } else {
    body.erase("mesh");
    body.insert_or_assign("kind", text::name_of(render::figure::kBodyKindNames, f.body.kind));
  }
  body.insert_or_assign("scale", static_cast<double>(f.body.scale));
  body.insert_or_assign("opacity", static_cast<double>(f.body.opacity));
  body.insert_or_assign("ghost_opacity", static_cast<double>(f.body.ghost_opacity));
  body.insert_or_assign("edges", f.body.edges);

  auto& camera = sub_table(root, "camera");
  camera.insert_or_assign("azimuth", f.camera.azimuth_deg);
  camera.insert_or_assign("elevation", f.camera.elevation_deg);
  if (f.camera.distance) camera.insert_or_assign("distance", *f.camera.distance);
  else camera.insert_or_assign("distance", "auto");
  camera.insert_or_assign("projection", text::name_of(render::figure::kProjectionNames, f.camera.projection));
  camera.insert_or_assign("fov", f.camera.fov_deg);
  camera.insert_or_assign("margin", f.camera.margin);

  auto& style = sub_table(root, "style");
  style.insert_or_assign("theme", text::name_of(render::figure::kThemeNames, f.style.theme));
  style.insert_or_assign("transparent_background", f.style.transparent_background);
  style.insert_or_assign("colorblind_safe", f.style.colorblind_safe);
  set_or_erase(style, "line_width", f.style.line_width_px);
  set_or_erase(style, "label_font", f.style.label_font_px);
  style.insert_or_assign("label_typeface", f.style.label_typeface);
  style.insert_or_assign("vector_decoration", render::figure::vector_decoration_name(f.style.vector_decoration));

  auto& overlay = sub_table(root, "overlay");
  overlay.insert_or_assign("enabled", f.overlay.enabled);
  overlay.insert_or_assign("corner", text::name_of(render::figure::kCornerNames, f.overlay.corner));
  overlay.insert_or_assign("scale", static_cast<double>(f.overlay.scale));
  toml::array rows;
  for (const render::figure::PanelSection row : f.overlay.rows) {
    for (const auto& n : render::figure::kPanelSectionNames)
      if (n.section == row) rows.push_back(n.name);
  }
  overlay.insert_or_assign("rows", std::move(rows));

  auto& output = sub_table(root, "output");
  output.insert_or_assign("width", f.output.width);
  output.insert_or_assign("height", f.output.height);
  output.insert_or_assign("supersample", f.output.supersample);
  return root;
}

}  // namespace

Scene::Scene() : rotation(app::default_rotation()), point(app::default_point()) {}

Scene parse(const std::string& text, const std::string& file, const fs::path& folder) {
  try {
    return checked(app::parse_scene(text, file, folder), folder);
  } catch (const app::UsageError& e) {
    throw SceneError(e.what());
  }
}

Scene load(const fs::path& path) {
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  try {
    return checked(app::load_scene(path), folder);
  } catch (const app::UsageError& e) {
    throw SceneError(e.what());
  } catch (const app::EnvironmentError& e) {
    throw SceneError(e.what());
  }
}

std::optional<std::string> validate(const std::string& text, const std::string& file, const fs::path& folder) {
  try {
    parse(text, file, folder);
  } catch (const SceneError& e) {
    return e.what();
  }
  return std::nullopt;
}

std::string write(const Scene& scene) {
  std::string text;
  try {
    text = app::toml_text(scene_table(scene));
  } catch (const app::UsageError& e) {
    throw SceneError(e.what());
  }
  // Read back as rotviz will read it: a value out of range is refused here, naming its key.
  parse(text, scene.name + " (as written)", scene.folder);
  return text;
}

}  // namespace rotviz::scene
