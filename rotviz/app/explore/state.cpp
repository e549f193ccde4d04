// SPDX-License-Identifier: MIT
// The explorer's view state: query parameters → CLI flags → Scene, its analysis JSON and scene TOML.
#include "rotviz/app/explore/state.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "rotviz/app/analyze/json.hpp"
#include "rotviz/app/scene/animation.hpp"
#include "rotviz/app/scene/toml_writer.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/figure/option_names.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/core/path.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kKnown =
    " (the flags of rotviz render without their dashes, and scene, t, path, show, client, seq)";

constexpr std::array kSwitches = {"no-overlay", "no-labels", "transparent", "colorblind"};

bool is_switch(const std::string& key) {
  return std::find(kSwitches.begin(), kSwitches.end(), key) != kSwitches.end();
}

/// "1"/"true"/"on"/"" → true, "0"/"false"/"off" → false.
bool switch_value(const std::string& key, const std::string& value) {
  if (value.empty() || value == "1" || value == "true" || value == "on") return true;
  if (value == "0" || value == "false" || value == "off") return false;
  throw UsageError("--" + key + ": a switch takes 1 or 0, got \"" + value + "\"");
}

std::vector<bool render::figure::FigureElements::*> parse_show(const std::string& text) {
  std::vector<bool render::figure::FigureElements::*> shown;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    const auto it = std::find_if(std::begin(render::figure::kElementNames), std::end(render::figure::kElementNames),
                                 [&](const auto& e) { return name == e.name; });
    if (it == std::end(render::figure::kElementNames)) {
      std::string known;
      for (const auto& e : render::figure::kElementNames) known += (known.empty() ? "" : ", ") + std::string(e.name);
      throw UsageError("show: unknown element \"" + name + "\" (one of: " + known + ")");
    }
    shown.push_back(it->member);
  }
  return shown;
}

/// A parameter as the message shows it: at most 40 bytes, control characters escaped, bad
/// UTF-8 as U+FFFD (a request is written by anyone).
std::string printable(const std::string& text) { return rotviz::text::printable(rotviz::text::shortened(text, 40, 40)); }

toml::array numbers(const double* values, std::size_t count) {
  toml::array a;
  for (std::size_t i = 0; i < count; ++i) a.push_back(values[i]);
  return a;
}

}  // namespace

const Scene* SceneLibrary::find(const std::string& name) const {
  for (const auto& s : scenes) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

bool is_font_family_name(std::string_view name) {
  if (name.empty() || name.size() > 100) return false;
  if (name.find_first_of("/\\:") != std::string_view::npos) return false;  // a path, or a fontconfig pattern
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* ext : {".otf", ".ttf", ".ttc", ".pfb", ".pfa", ".woff", ".woff2"}) {
    const std::string_view e(ext);
    if (lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0) return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x20 && c != 0x7F; });
}

namespace {

/// What a request's parameters say besides what they set in the state directly (client, seq,
/// t, path): the figure flags as CLI arguments, the scene, `show`, and the sorted cache key.
struct RequestParams {
  std::vector<std::string> args, flag_keys;
  std::optional<std::string> scene_name, show;
  std::vector<std::pair<std::string, std::string>> shape;  // what shapes the picture: the cache key
};

RequestParams read_params(const QueryParams& params, ExploreState& state) {
  RequestParams r;
  std::set<std::string> seen;
  for (const auto& [key, value] : params) {
    if (!seen.insert(key).second) throw UsageError(printable(key) + ": given twice");
    if (key != "client" && key != "seq") r.shape.emplace_back(key, value);
    if (key == "client") {
      if (value.size() > 64) throw UsageError("client: at most 64 characters");
      state.client = value;
    } else if (key == "seq") {
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), state.seq);
      if (value.empty() || ec != std::errc() || end != value.data() + value.size()) {
        throw UsageError("seq: expected a whole number ≥ 0, got \"" + printable(value) + "\"");
      }
    } else if (key == "scene") {
      r.scene_name = value;
    } else if (key == "t") {
      const double t = parse_number(value, "t");
      if (!(t >= 0 && t <= 1)) throw UsageError("t: must be in [0, 1], got " + printable(value));
      state.t = t;
    } else if (key == "path") {
      const auto path = text::value_named(kPathNames, value);
      if (!path) throw UsageError("path: unknown path \"" + printable(value) + "\" (" + text::names(kPathNames, ", ", " or ") + ")");
      state.path = *path;
    } else if (key == "show") {
      r.show = value;
    } else if (key == "label-font" && !is_font_family_name(value)) {
      // Requests never name files: a path would tell a web page which files exist.
      throw UsageError("label-font: the explorer takes a font family name such as STIXGeneral, not a file");
    } else if (key == "allow-path") {
      throw UsageError("allow-path: not accepted by the explorer (scenes come only from the folder given at start)");
    } else if (is_switch(key)) {
      if (switch_value(key, value)) r.args.push_back("--" + key);
    } else {
      const bool name_ok = !key.empty() && key.size() <= 40 &&
                           std::all_of(key.begin(), key.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; }) &&
                           key.front() != '-';
      if (!name_ok) throw UsageError("unknown parameter \"" + printable(key) + "\"" + kKnown);
      r.flag_keys.push_back(key);
      r.args.push_back("--" + key + "=" + value);
    }
  }
  return r;
}

const Scene& base_scene(const SceneLibrary& library, const std::optional<std::string>& scene_name) {
  const Scene* base = scene_name ? library.find(*scene_name) : &library.scenes.front();
  if (base == nullptr) {
    std::string known;
    for (const auto& s : library.scenes) known += (known.empty() ? "" : ", ") + s.name;
    throw UsageError("scene: no scene named \"" + printable(*scene_name) + "\" (one of: " + known + ")");
  }
  return *base;
}

/// The figure flags onto the scene, through the same parser as `rotviz render`'s flags.
void apply_flag_params(const RequestParams& r, Scene& scene) {
  CLI::App cli{"explore"};
  cli.set_help_flag();  // no help=1: CLI11 would answer it with an exception meant for main()
  FigureFlags flags;
  add_figure_flags(cli, flags);
  for (const auto& key : r.flag_keys) {
    if (cli.get_option_no_throw("--" + key) == nullptr) throw UsageError("unknown parameter \"" + key + "\"" + kKnown);
  }
  std::vector<std::string> args = r.args;
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  try {
    cli.parse(args);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  apply_figure_flags(flags, scene);
}

}  // namespace

ExploreState parse_explore_state(const QueryParams& params, const SceneLibrary& library) {
  ExploreState state;
  const RequestParams r = read_params(params, state);
  state.scene = base_scene(library, r.scene_name);
  apply_flag_params(r, state.scene);
  if (std::any_of(params.begin(), params.end(), [](const auto& p) { return p.first == "label-font"; })) {
    try {
      (void)render::figure::LabelFont::find(state.scene.figure.style.label_typeface);
    } catch (const render::figure::LabelFontError&) {  // its message names files and folders: not for a web page
      throw UsageError("label-font: \"" + printable(state.scene.figure.style.label_typeface) +
                       "\" is not a font family this machine has (fc-list : family lists them)");
    }
  }
  if (r.show) {
    render::figure::FigureElements none;
    for (const auto& e : render::figure::kElementNames) none.*(e.member) = false;
    for (const auto member : parse_show(*r.show)) none.*member = true;
    state.scene.figure.show = none;
  }
  try {
    render::figure::validate(state.scene.figure);
  } catch (const std::invalid_argument& e) {
    throw UsageError(state.scene.name + ": " + e.what());
  }
  check_explore_pose(state);
  std::vector<std::pair<std::string, std::string>> shape = r.shape;
  std::sort(shape.begin(), shape.end());
  for (const auto& [k, v] : shape) state.canonical += k + "=" + v + "&";
  return state;
}

void check_explore_pose(const ExploreState& state) {
  explore_pose(state);
  if (state.t && state.scene.animation.compare) {  // the compared body follows the other path
    ExploreState other = state;
    other.path = state.path == AnimationPath::geodesic ? AnimationPath::cayley : AnimationPath::geodesic;
    explore_pose(other);
  }
}

Eigen::Matrix3d explore_pose(const ExploreState& state, double* angle_t_rad) {
  const Eigen::Matrix3d& a = state.scene.rotation;
  if (!state.t) {
    if (angle_t_rad) *angle_t_rad = core::GeodesicPath(a).angle_at(1);
    return a;
  }
  if (state.path == AnimationPath::cayley) {
    const auto path = core::CayleyLinearPath::from_rotation(a);
    if (!path) throw UsageError("path: the Cayley path does not exist at a half turn (b = tan(φ/2) ω is infinite at φ = 180°)");
    if (angle_t_rad) *angle_t_rad = path->angle_at(*state.t);
    return path->at(*state.t);
  }
  const core::GeodesicPath path(a);
  if (angle_t_rad) *angle_t_rad = path.angle_at(*state.t);
  return path.at(*state.t);
}

json explore_analysis_json(const ExploreState& state) {
  const auto analysis = core::analyze(state.scene.rotation, state.scene.point);
  json out = analysis_to_json(analysis);
  constexpr double deg = 180.0 / std::numbers::pi;
  json forms;
  forms["matrix"] = matrix_to_json(analysis.matrix);
  const double phi = analysis.angle_rad.value_or(0);
  forms["axis"] = analysis.axis ? json::array({analysis.axis->x(), analysis.axis->y(), analysis.axis->z()}) : json(nullptr);
  forms["angle_deg"] = phi * deg;
  if (analysis.quaternion) {
    const auto& q = *analysis.quaternion;
    forms["quaternion"] = json::array({q.w, q.x, q.y, q.z});
  }
  forms["gibbs"] = analysis.gibbs ? json::array({analysis.gibbs->x(), analysis.gibbs->y(), analysis.gibbs->z()})
                                  : json(nullptr);
  const Eigen::Vector3d r = analysis.axis ? Eigen::Vector3d(*analysis.axis * phi * deg) : Eigen::Vector3d::Zero();
  forms["rotvec_deg"] = json::array({r.x(), r.y(), r.z()});
  double angle_t = 0;
  const Eigen::Matrix3d pose = explore_pose(state, &angle_t);
  json explore;
  explore["scene"] = state.scene.name;
  explore["forms"] = forms;
  explore["t"] = state.t ? json(*state.t) : json(nullptr);
  explore["path"] = path_name(state.path);
  explore["angle_t_deg"] = angle_t * deg;
  explore["pose"] = matrix_to_json(pose);
  explore["point"] = json::array({state.scene.point.x(), state.scene.point.y(), state.scene.point.z()});
  explore["width"] = state.scene.figure.output.width;
  explore["height"] = state.scene.figure.output.height;
  explore["supersample"] = state.scene.figure.output.supersample;
  explore["azimuth"] = state.scene.figure.camera.azimuth_deg;
  explore["elevation"] = state.scene.figure.camera.elevation_deg;
  const auto& f = state.scene.figure;  // the page's controls follow the scene's own style
  explore["theme"] = text::name_of(render::figure::kThemeNames, f.style.theme);
  explore["projection"] = text::name_of(render::figure::kProjectionNames, f.camera.projection);
  explore["overlay"] = f.overlay.enabled;
  explore["colorblind"] = f.style.colorblind_safe;
  explore["transparent"] = f.style.transparent_background;
  json shown = json::object();
  for (const auto& e : render::figure::kElementNames) shown[e.name] = state.scene.figure.show.*(e.member);
  explore["show"] = shown;
  out["explore"] = explore;
  return out;
}

std::string explore_scene_toml(const ExploreState& state) {
  const Scene& s = state.scene;
  toml::table root;
  try {
    root = toml::parse(s.source_text, s.name);
  } catch (const toml::parse_error&) {
    // Every scene in the library parsed once already; reaching this is a bug.
    throw std::logic_error("explore: the scene text of " + s.name + " no longer parses");
  }
  // The rotation as the matrix itself: 17 significant digits give back the same doubles.
  toml::table rotation;
  std::array<double, 9> m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[static_cast<std::size_t>(3 * r + c)] = s.rotation(r, c);
  }
  rotation.insert("matrix", numbers(m.data(), 9));
  if (const auto* old = root["rotation"].as_table()) {
    if (const auto* tol = old->get("tolerance")) rotation.insert("tolerance", *tol);
  }
  root.insert_or_assign("rotation", std::move(rotation));
  root.insert_or_assign("point", numbers(s.point.data(), 3));

  toml::table show;
  for (const auto& e : render::figure::kElementNames) show.insert(e.name, s.figure.show.*(e.member));
  root.insert_or_assign("show", std::move(show));

  const auto table = [&root](const char* name) -> toml::table& {
    if (!root[name].is_table()) root.insert_or_assign(name, toml::table{});
    return *root[name].as_table();
  };
  const auto& f = s.figure;
  auto& camera = table("camera");
  camera.insert_or_assign("azimuth", f.camera.azimuth_deg);
  camera.insert_or_assign("elevation", f.camera.elevation_deg);
  camera.insert_or_assign("projection", text::name_of(render::figure::kProjectionNames, f.camera.projection));
  auto& style = table("style");
  style.insert_or_assign("theme", text::name_of(render::figure::kThemeNames, f.style.theme));
  style.insert_or_assign("transparent_background", f.style.transparent_background);
  style.insert_or_assign("colorblind_safe", f.style.colorblind_safe);
  table("overlay").insert_or_assign("enabled", f.overlay.enabled);
  auto& output = table("output");
  output.insert_or_assign("width", f.output.width);
  output.insert_or_assign("height", f.output.height);
  output.insert_or_assign("supersample", f.output.supersample);
  if (f.body.kind != render::figure::BodyKind::mesh) {
    table("body").insert_or_assign("kind", text::name_of(render::figure::kBodyKindNames, f.body.kind));
  }

  std::ostringstream text;
  // The name in a comment line: escaped, so that a line break in it cannot end the comment.
  text << "# Written by `rotviz explore` from the scene \"" << rotviz::text::printable(s.name) << "\": `rotviz render` of this file\n"
       << "# draws the view the page showed";
  if (state.t) {
    text << " at t = 1 (the page showed t = " << *state.t << " on the " << path_name(state.path)
         << " path; `rotviz animate` draws the whole path)";
  }
  text << ".\n\n";
  text << toml_text(root);
  return text.str();
}

}  // namespace rotviz::app
