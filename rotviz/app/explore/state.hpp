// SPDX-License-Identifier: MIT
#pragma once
/// The state of one explorer view (`rotviz explore`), read from an HTTP query string.
///
/// Query parameters are named like the flags of `rotviz render` without their dashes
/// (axis=0,0,1&angle=30&theme=dark&no-overlay=1) and are parsed by the very code that parses
/// those flags (rotviz/app/flags/figure.cpp through CLI11), so a bad value gets the CLI's one-line
/// message. A switch (no-overlay, no-labels, transparent, colorblind) takes 1/true/on or
/// 0/false/off. The explorer adds:
///   scene=NAME       a scene of the folder given at start (by name, never a path)
///   t=0..1, path=geodesic|cayley   the body at A(t) on that path, drawn as an animation frame
///   show=a,b,...     exactly these elements of [show] (render/figure/figure_options.hpp names)
///   client=ID, seq=N the newest-state-wins key of the render queue (rotviz/app/explore/server.hpp)
/// Anything else — allow-path too: requests never name files — is an error naming the parameter.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotviz/app/scene/scene.hpp"

namespace rotviz::app {

/// The scenes a server may show: the built-in default plus every *.toml of one folder, loaded
/// once at start (a scene that fails to load is reported then and left out).
struct SceneLibrary {
  std::vector<Scene> scenes;       ///< scenes[0] is the one shown when a request names none
  const Scene* find(const std::string& name) const;
};

using QueryParams = std::vector<std::pair<std::string, std::string>>;

struct ExploreState {
  Scene scene;                       ///< the scene with every parameter applied, validated
  std::optional<double> t;           ///< set: an animation frame at A(t)
  AnimationPath path = AnimationPath::geodesic;
  std::string client;                ///< empty: an anonymous request (never superseded)
  std::uint64_t seq = 0;
  std::string canonical;             ///< the parameters that shape the picture, sorted: a cache key
};

/// True for a name the explorer accepts as label-font: a family, never a file or a fontconfig
/// pattern (no '/', '\\', ':', font-file extension or control character).
bool is_font_family_name(std::string_view name);

/// Parses the parameters against `library`. Throws UsageError with the CLI's one-line message.
ExploreState parse_explore_state(const QueryParams& params, const SceneLibrary& library);

/// The pose drawn: A(t) on the path, or A when t is unset. Throws UsageError for the Cayley path
/// at a half turn.
Eigen::Matrix3d explore_pose(const ExploreState& state, double* angle_t_rad = nullptr);

/// Throws that UsageError now, for the state's path and, when the scene compares paths
/// ([animation] compare), for the other one too.
void check_explore_pose(const ExploreState& state);

/// `analyze --json` of the state's rotation and point, plus "explore": the rotation in every
/// form the page's inputs take (to keep them in sync), t, path, φ(t) and A(t).
nlohmann::ordered_json explore_analysis_json(const ExploreState& state);

/// A scene file that remakes the view with `rotviz render`: the scene's own text with the
/// rotation (as a matrix, 17 digits: the same doubles), point and every overridden key replaced.
std::string explore_scene_toml(const ExploreState& state);

}  // namespace rotviz::app
