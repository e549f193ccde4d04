// SPDX-License-Identifier: MIT
#pragma once
/// The scene-file API of the library (rotviz::scene, librotviz-dev): a scene file read, checked
/// and written exactly as `rotviz render` reads, checks and records it. Every key is documented
/// in assets/scenes/README.md (installed as /usr/share/rotviz/assets/scenes/README.md). A scene feeds the library's figure call:
///
///   const rotviz::scene::Scene s = rotviz::scene::load("reference.toml");
///   const auto image = rotviz::render::draw(rotviz::core::analyze(s.rotation, s.point), s.figure);
///
/// The programs' own scene code (rotviz/app/scene) is linked in but not installed: these types
/// are the whole interface.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::scene {

/// A scene that is not valid: what() is one line naming the file, line and key, as rotviz
/// prints it ("fig.toml:12: rotation.matrix: not a rotation (det = -1.000, …): it is a reflection").
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One still figure as a scene file gives it. Default-constructed: rotviz's built-in default
/// figure (100° about (0.3, 0.5, 0.81), v₀ = (1, 0.6, 0.3), default FigureOptions).
struct Scene {
  Scene();

  std::string name = "default";  ///< the file's stem: default output names, a vector file's title
  Eigen::Matrix3d rotation;      ///< A, a proper rotation
  Eigen::Vector3d point;         ///< v₀
  render::figure::FigureOptions figure;  ///< what is drawn and how, with the output size
  /// The TOML text it was read from ("" for a scene made in code). write() keeps from it what the
  /// fields above do not hold: title, [animation], [explore], a mesh body's file, the form of an
  /// unchanged rotation (Euler angles stay Euler angles).
  std::string source_text;
  /// The folder its relative paths (body.mesh, a label font file) are resolved in, and may not
  /// leave: the scene file's folder.
  std::filesystem::path folder = ".";
};

/// Parses scene `text`; `file` names it in messages (its stem becomes the name). Throws SceneError.
Scene parse(const std::string& text, const std::string& file = "<string>", const std::filesystem::path& folder = ".");

/// Reads and parses a scene file (relative paths in it resolved in its folder). A missing,
/// unreadable, empty, binary or too large file is a SceneError naming it.
Scene load(const std::filesystem::path& path);

/// The first thing wrong with scene `text`, as parse() would throw it, or nullopt when it is valid.
std::optional<std::string> validate(const std::string& text, const std::string& file = "<string>",
                                    const std::filesystem::path& folder = ".");

/// The TOML text of `scene`, which parse() (and `rotviz render`) reads back to the same scene:
/// the same doubles, the same options. Throws SceneError when the scene is not valid (a
/// matrix that is no rotation, a size out of range, a mesh body with no file in source_text),
/// naming the key as a scene file's error would.
std::string write(const Scene& scene);

}  // namespace rotviz::scene
