// SPDX-License-Identifier: MIT
// `rotviz explore --export DIR`: pre-rendered frames, their analyses and the page, as one folder.
#include "rotviz/app/explore/export.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "rotviz/app/scene/animation.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/folder_swap.hpp"
#include "rotviz/app/explore/frame.hpp"
#include "rotviz/app/explore/page.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/image/atomic_file.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr const char* kMarker = ".rotviz-export";  // names a folder rotviz may replace

void write(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw EnvironmentError("--export: cannot write " + path.string());
}

/// `<` and `>` escaped so that JSON text cannot end the <script> block it sits in.
std::string script_safe(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else out += c;
  }
  return out;
}


/// The export's folder (a trailing / dropped): new, empty or an earlier export (kMarker), in a
/// folder that exists.
fs::path export_target(const fs::path& dir_arg) {
  const fs::path dir = fs::absolute(dir_arg).lexically_normal();
  const fs::path target = dir.filename().empty() ? dir.parent_path() : dir;
  const fs::path parent = target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) throw UsageError("--export: the folder " + parent.string() + " does not exist");
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec)) throw UsageError("--export: " + target.string() + " exists and is not a folder");
    const bool empty = fs::is_empty(target, ec);
    if (!empty && !fs::exists(target / kMarker, ec)) {
      throw UsageError("--export: " + target.string() + " is a folder that is not a rotviz export; give a new or empty one");
    }
  }
  return target;
}

struct Variation {
  std::string label;
  Eigen::Matrix3d rotation;
};

/// The variations: the scene's A, or φ = each [explore] angle about its axis.
std::vector<Variation> variations_of(const Scene& scene) {
  std::vector<Variation> variations;
  constexpr double deg = 180.0 / std::numbers::pi;
  if (scene.explore.angles_rad.empty()) {
    variations.push_back({"", scene.rotation});
    return variations;
  }
  const auto aa = core::axis_angle_from_rotation(scene.rotation);
  if (!aa.axis) throw UsageError(scene.name + ": explore.angles: the scene's rotation is the identity, which has no axis to vary the angle about");
  for (const double a : scene.explore.angles_rad) {
    char label[48];
    std::snprintf(label, sizeof label, "φ = %g°", a * deg);
    variations.push_back({label, core::rotation_from_axis_angle(*aa.axis, a)});
  }
  return variations;
}

/// Every state of every variation, checked before anything is drawn (a Cayley path at a half
/// turn, …).
std::vector<std::vector<ExploreState>> checked_states(const Scene& scene, const std::vector<Variation>& variations) {
  const int steps = scene.explore.steps;
  std::vector<std::vector<ExploreState>> states(variations.size());
  for (std::size_t v = 0; v < variations.size(); ++v) {
    for (int k = 0; k < steps; ++k) {
      ExploreState s;
      s.scene = scene;
      s.scene.rotation = variations[v].rotation;
      // Another φ about the same axis is not the rotation the scene's Euler angles gave.
      if (variations[v].rotation != scene.rotation) s.scene.figure.overlay.euler.reset();
      s.scene.figure.overlay.enabled = false;  // the page's HTML analysis is the panel
      s.t = static_cast<double>(k) / (steps - 1);
      s.path = scene.animation.path;
      check_explore_pose(s);
      states[v].push_back(std::move(s));
    }
  }
  return states;
}

/// Each frame's PNG and analysis JSON into `frames`, and the manifest's list of variations.
json write_frames(const std::vector<Variation>& variations, const std::vector<std::vector<ExploreState>>& states,
                  const fs::path& frames_dir, ExportSummary& summary) {
  ExploreFrameRenderer renderer;
  json vars = json::array();
  for (std::size_t v = 0; v < variations.size(); ++v) {
    const int steps = static_cast<int>(states[v].size());
    json frames = json::array();
    for (int k = 0; k < steps; ++k) {
      const ExploreState& s = states[v][static_cast<std::size_t>(k)];
      char stem_text[48];  // fV_tKK (snprintf: GCC 12 warns falsely on the string concatenation)
      std::snprintf(stem_text, sizeof stem_text, "f%zu_t%0*d", v, steps > 100 ? 3 : 2, k);
      const std::string stem = stem_text;
      std::string alt;
      const auto png = renderer.png(s, &alt);
      const json analysis = explore_analysis_json(s);
      const std::string analysis_text = analysis.dump(1, ' ', false, nlohmann::json::error_handler_t::replace);
      write(frames_dir / (stem + ".png"), {reinterpret_cast<const char*>(png.data()), png.size()});
      write(frames_dir / (stem + ".json"), analysis_text);
      summary.bytes += png.size() + analysis_text.size();
      ++summary.frames;
      frames.push_back({{"png", "frames/" + stem + ".png"}, {"t", *s.t}, {"alt", alt}, {"analysis", analysis}});
    }
    vars.push_back({{"label", variations[v].label}, {"frames", frames}});
  }
  return vars;
}

/// The explorer's page with the manifest in its <script id="rotviz-export"> block.
std::string export_page(const json& manifest) {
  std::string page(kExplorePage);
  const std::string block = "<script id=\"rotviz-export\" type=\"application/json\">" + script_safe(manifest.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) + "</script>\n";
  const auto at = page.find("</head>");
  page.insert(at == std::string::npos ? 0 : at, block);
  return page;
}

}  // namespace

ExportSummary export_explorer(const Scene& scene, const fs::path& dir_arg) {
  const fs::path target = export_target(dir_arg);
  const fs::path parent = target.parent_path();
  const std::vector<Variation> variations = variations_of(scene);
  const int steps = scene.explore.steps;
  const int count = steps * static_cast<int>(variations.size());
  if (count > kExportMaxFrames) {
    throw UsageError(scene.name + ": explore: " + std::to_string(count) + " frames (steps × angles) is more than the " +
                     std::to_string(kExportMaxFrames) + " an export may have");
  }
  limits::check_memory(scene.figure.output);
  const std::vector<std::vector<ExploreState>> states = checked_states(scene, variations);

  std::error_code ec;
  const fs::path temp = parent / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  fs::remove_all(temp, ec);
  if (!fs::create_directories(temp / "frames", ec)) {
    throw EnvironmentError("--export: cannot create " + (temp / "frames").string() + ": " + ec.message());
  }
  ExportSummary summary;
  try {
    json manifest;
    manifest["scene"] = scene.name;
    manifest["path"] = path_name(scene.animation.path);
    manifest["steps"] = steps;
    manifest["width"] = scene.figure.output.width;
    manifest["height"] = scene.figure.output.height;
    manifest["variations"] = write_frames(variations, states, temp / "frames", summary);
    const std::string page = export_page(manifest);
    write(temp / "index.html", page);
    write(temp / kMarker, "written by rotviz explore --export; rotviz may replace this folder\n");
    summary.bytes += page.size();
    swap_folder_into_place(temp, target, "--export");
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  return summary;
}

}  // namespace rotviz::app
