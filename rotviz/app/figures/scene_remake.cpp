// SPDX-License-Identifier: MIT
#include "rotviz/app/figures/scene_remake.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <toml++/toml.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/app/flags/recorded.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/app/scene/toml_writer.hpp"

namespace rotviz::app {
namespace {

/// The sub-table `name` of `root`, created when missing (replacing a value of another type).
toml::table& sub_table(toml::table& root, std::string_view name) {
  if (auto* t = root[name].as_table()) return *t;
  return *root.insert_or_assign(name, toml::table{}).first->second.as_table();
}

toml::array numbers(const std::vector<double>& values) {
  toml::array a;
  for (const double v : values) a.push_back(v);
  return a;
}

}  // namespace

std::string remake_scene_text(const std::string& scene_text, const std::string& flags_text) {
  // Read the recorded flags back as `render` parsed them; the others (-o, --times, …) are not figure flags.
  std::vector<std::string> figure_args;
  for (const auto& arg : split_recorded_flags(flags_text)) {
    const std::string name = arg.substr(0, arg.find('='));
    if (name.rfind("--", 0) != 0 || name == "--output" || name == "--times" || name == "--quiet" || name == "--allow-path") {
      continue;  // not figure flags (--allow-path only lets the scene reach a mesh)
    }
    figure_args.push_back(arg);
  }
  if (figure_args.empty()) return scene_text;

  FigureFlags f;
  CLI::App parser{"recorded flags"};
  add_figure_flags(parser, f);
  parser.allow_extras();  // flags that choose no pixels (--format, --latex, …) are left as they were
  try {
    std::vector<std::string> reversed(figure_args.rbegin(), figure_args.rend());  // CLI11 parses a reversed vector
    parser.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError(std::string("the recorded flags: ") + e.what());
  }
  const auto extras = parser.remaining();
  std::erase_if(figure_args, [&](const std::string& a) { return std::find(extras.begin(), extras.end(), a) != extras.end(); });
  if (figure_args.empty()) return scene_text;
  // Check them as render would (a rotation, sizes in range, known names).
  Scene check = parse_scene(scene_text, "the recorded scene", ".");
  apply_figure_flags(f, check);

  toml::table root = toml::parse(scene_text);
  const auto spec = rotation_spec_from_flags(f.rotation);
  if (const auto* euler = spec ? std::get_if<core::EulerSpec>(&*spec) : nullptr) {
    // Kept as Euler angles: the panel's euler section prints them (rotviz/render/figure/panel.hpp).
    std::vector<double> deg;
    for (const double r : euler->angles_rad) {
      // 60, not 59.99999999999999, when 60 gives back the same radians.
      const double d = r * 180.0 / M_PI, rounded = std::round(d * 1e9) / 1e9;
      deg.push_back(rounded * M_PI / 180.0 == r ? rounded : d);
    }
    root.insert_or_assign("rotation",
                          toml::table{{"euler", toml::table{{"order", euler->order}, {"angles", numbers(deg)}}}});
  } else if (auto a = rotation_matrix_from_flags(f.rotation)) {
    if (f.nearest_rotation) a = nearest_rotation_for_flag(*a);
    std::vector<double> m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m.push_back((*a)(r, c));
    }
    root.insert_or_assign("rotation", toml::table{{"matrix", numbers(m)}});  // the flag's form replaces the scene's
  }
  if (f.point) root.insert_or_assign("point", numbers(parse_numbers(*f.point, 3, "--point")));
  if (f.width) sub_table(root, "output").insert_or_assign("width", *f.width);
  if (f.height) sub_table(root, "output").insert_or_assign("height", *f.height);
  if (f.supersample) sub_table(root, "output").insert_or_assign("supersample", *f.supersample);
  if (f.theme) sub_table(root, "style").insert_or_assign("theme", *f.theme);
  if (f.transparent) sub_table(root, "style").insert_or_assign("transparent_background", true);
  if (f.colorblind) sub_table(root, "style").insert_or_assign("colorblind_safe", true);
  if (f.azimuth) sub_table(root, "camera").insert_or_assign("azimuth", *f.azimuth);
  if (f.elevation) sub_table(root, "camera").insert_or_assign("elevation", *f.elevation);
  if (f.projection) sub_table(root, "camera").insert_or_assign("projection", *f.projection);
  if (f.body) sub_table(root, "body").insert_or_assign("kind", *f.body);
  if (f.no_overlay) sub_table(root, "overlay").insert_or_assign("enabled", false);
  if (f.no_labels) sub_table(root, "show").insert_or_assign("labels", false);
  if (f.label_font) {  // a file as an absolute path: the re-written scene may live elsewhere
    const bool file = f.label_font->find('/') != std::string::npos || f.label_font->ends_with(".otf") ||
                      f.label_font->ends_with(".ttf") || f.label_font->ends_with(".ttc");
    sub_table(root, "style").insert_or_assign(
        "label_typeface", file ? std::filesystem::absolute(*f.label_font).lexically_normal().string() : *f.label_font);
  }
  if (f.vector_decoration) sub_table(root, "style").insert_or_assign("vector_decoration", *f.vector_decoration);

  std::ostringstream out;
  out << "# The recorded scene with the flags " << record_flags(figure_args) << " written into it (rotviz scene)\n";
  out << toml_text(root);
  return out.str();
}

}  // namespace rotviz::app
