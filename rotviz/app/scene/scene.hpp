// SPDX-License-Identifier: MIT
#pragma once
/// A scene: one figure (and later its animation) as a lecturer writes it in a TOML file.
/// Every key is documented in assets/scenes/README.md. Loading validates everything: an unknown
/// key, a wrong type, a value out of range or a non-rotation is a UsageError that reads like a
/// compiler error — `fig.toml:12: rotation.matrix: not a rotation (det = -1.000): a reflection`.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/app/base/output_target.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/tolerance.hpp"

#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/text/name_table.hpp"

namespace rotviz::app {

/// [animation]: how `rotviz animate` moves the body from I to A.
enum class AnimationPath { geodesic, cayley };   ///< rotviz/core/path.hpp: GeodesicPath, CayleyLinearPath
enum class Easing { linear, ease_in_out };         ///< rotviz/app/scene/animation.hpp: ease()
/// [animation] path and easing, --path and --easing, the explorer's request, the manifest.
inline constexpr text::Named<AnimationPath> kPathNames[] = {{"geodesic", AnimationPath::geodesic},
                                                            {"cayley", AnimationPath::cayley}};
inline constexpr text::Named<Easing> kEasingNames[] = {{"linear", Easing::linear}, {"ease-in-out", Easing::ease_in_out}};

/// One step of a staged animation ([[animation.stages]]): the derivation of the notes told in
/// order. Its elements fade in when it begins and stay; the body turns only in `motion` stages.
struct AnimationStage {
  std::string caption;                                 ///< printed under the panel's timeline
  double seconds = 1;                                  ///< its length
  std::vector<bool render::figure::FigureElements::*> show;    ///< what appears when it begins
  bool motion = false;                                 ///< the body turns I → A during it
};

struct AnimationSettings {
  int frames = 60;    ///< N ∈ [1, limits::kFrames]: `frames`, or round(duration × fps), or the stages' length
  double fps = 30;    ///< frames per second of the video (and of `duration`, stage seconds, `fade`)
  AnimationPath path = AnimationPath::geodesic;
  Easing easing = Easing::linear;
  bool compare = false;    ///< also draw the other path's body at the same t (overlaid comparison)
  double orbit_deg = 0;    ///< the camera's azimuth turns by this much over the animation
  double fade_s = 0.5;     ///< staged: how long an element takes to fade in
  std::vector<AnimationStage> stages;  ///< empty: not staged (everything shown, the body turns throughout)
  /// euler_steps = true: the rotation's three elementary turns in the order they act
  /// (core::euler_turns_in_order); the four motion stages play R₁, then R₂ onto R₁, then R₃ onto
  /// R₂R₁ (ending at A), then, from I again, the single turn about ω. Empty: one motion I → A.
  std::vector<core::ElementaryTurn> euler_steps;
};

/// [explore]: what `rotviz explore --export` varies besides t along the path.
struct ExploreSettings {
  static constexpr int kMaxAngles = 64;
  std::vector<double> angles_rad;  ///< φ variations about the scene's own axis (empty: the scene's A only)
  int steps = 11;                  ///< t = k/(steps − 1), k = 0 … steps − 1 (2..201)
};

struct Scene {
  std::string name;              ///< for messages and default output names ("reference")
  std::string source_text;       ///< the TOML text (recorded in the PNG, so a figure can be remade)
  Eigen::Matrix3d rotation;      ///< A, a rotation
  Eigen::Vector3d point;         ///< v₀
  render::figure::FigureOptions figure;  ///< what to draw and how
  AnimationSettings animation;   ///< [animation], read by `rotviz animate` only
  std::vector<InputFile> inputs; ///< the files read (the scene file, its mesh): no output may replace them
  ExploreSettings explore;       ///< [explore], read by `rotviz explore --export` only
  /// rotation.euler: its elementary turns in the order they act (A = R₃R₂R₁), else empty.
  std::vector<core::ElementaryTurn> euler_turns;
};

/// Why `a` cannot be drawn as a rotation ("not a rotation (det = -1.000, ‖AᵀA − I‖ = 0.00e+00):
/// it is a reflection"), or nullopt when it is one. A non-orthogonal A's message names
/// `projection` as the way to project it ("nearest_rotation = true" in a scene, a flag's
/// "--nearest-rotation").
std::optional<std::string> why_not_a_rotation(const Eigen::Matrix3d& a, const core::OrthogonalityTolerance& tolerance = {},
                                              const char* projection = "nearest_rotation = true");

/// The built-in default scene (the reference rotation, default FigureOptions).
Scene default_scene();

/// Parses scene text; `file` names it in messages, `base_dir` resolves relative paths in it
/// (a mesh) and is the folder those paths may not leave, except into the `allowed` folders
/// (--allow-path; canonical, see rotviz/app/scene/mesh_file.hpp).
Scene parse_scene(const std::string& text, const std::string& file, const std::filesystem::path& base_dir,
                  const std::vector<std::filesystem::path>& allowed = {});

/// Reads and parses a scene file. A missing, unreadable, empty, binary or too large file
/// (ROTVIZ_MAX_SCENE_BYTES) is a UsageError naming it.
Scene load_scene(const std::filesystem::path& path, const std::vector<std::filesystem::path>& allowed = {});

}  // namespace rotviz::app
