// SPDX-License-Identifier: MIT
#pragma once
/// The flags that override a scene, shared by `render` and `animate`: the rotation in any form
/// of `analyze`, the point, the output size, theme, background, camera and overlay; and
/// --allow-path DIR (repeatable), the folders outside its own that a scene's paths may reach.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/app/flags/rotation.hpp"
#include "rotviz/app/scene/scene.hpp"

namespace CLI {
class App;
}

namespace rotviz::app {

struct FigureFlags {
  RotationFlags rotation;
  std::optional<std::string> point;
  std::optional<int> width, height, supersample;
  std::optional<std::string> theme, projection, body;
  std::optional<std::string> label_font, vector_decoration;  ///< --label-font NAME|FILE, --vector-decoration
  std::optional<double> azimuth, elevation;
  bool transparent = false, colorblind = false, no_overlay = false, no_labels = false;
  bool nearest_rotation = false;  ///< --nearest-rotation: the flag's matrix is projected onto SO(3) first
  std::vector<std::string> allow_paths;  ///< --allow-path DIR…, as typed
};

void add_figure_flags(CLI::App& command, FigureFlags& flags);

/// Applies the flags that were given to `scene`, checking each (the rotation must be one), then
/// checks the output size against the pixel limit (rotviz/app/base/limits.hpp), naming the flags or the scene.
void apply_figure_flags(const FigureFlags& flags, Scene& scene);

/// Applies `flags` to `scene` and checks the result (figure options, the frame's memory) before
/// any drawing, as a still is prepared: a UsageError names the scene or the flag.
void prepare_still(Scene& scene, const FigureFlags& flags);

/// The --allow-path folders, each checked to exist (a UsageError naming the flag) and canonical.
std::vector<std::filesystem::path> allowed_folders(const FigureFlags& flags);

}  // namespace rotviz::app
