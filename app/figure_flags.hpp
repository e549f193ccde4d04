#pragma once
/// The flags that override a scene, shared by `render` and (later) `animate`: the rotation in
/// any form of `analyze`, the point, the output size, theme, background, camera and overlay.

#include <optional>
#include <string>
#include <vector>

#include "app/rotation_flags.hpp"
#include "app/scene.hpp"

namespace CLI {
class App;
}

namespace rotviz::app {

struct FigureFlags {
  RotationFlags rotation;
  std::optional<std::string> point;
  std::optional<int> width, height, supersample;
  std::optional<std::string> theme, projection, body;
  std::optional<double> azimuth, elevation;
  bool transparent = false, colorblind = false, no_overlay = false, no_labels = false;
};

void add_figure_flags(CLI::App& command, FigureFlags& flags);

/// Applies the flags that were given to `scene`, checking each (the rotation must be one).
void apply_figure_flags(const FigureFlags& flags, Scene& scene);

}  // namespace rotviz::app
