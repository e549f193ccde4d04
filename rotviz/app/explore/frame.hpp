// SPDX-License-Identifier: MIT
#pragma once
/// Drawing one explorer view (rotviz/app/explore/state.hpp): a still as `rotviz render` draws it,
/// or, with t set, the frame at A(t) as `rotviz animate` draws it (the panel adds t and φ(t)).
/// The view becomes a FigureRequest (rotviz/app/output/figure_request.hpp), written by
/// write_figure as `rotviz render` writes a still: the explorer includes no backend of its own.

#include <cstdint>
#include <vector>

#include "rotviz/app/explore/state.hpp"
#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/render/image/image.hpp"

namespace rotviz::app {

/// The figure of the view in `format`; it records explore_scene_toml(state) as its scene.
FigureRequest explore_figure(const ExploreState& state, OutputFormat format = OutputFormat::png);

/// The view as a PDF, the way `rotviz render -o x.pdf` of the downloaded scene writes it
/// (vector backend, no GL context: any thread).
std::vector<std::uint8_t> explore_pdf(const ExploreState& state);
/// The same as an SVG (as `rotviz render -o x.svg`).
std::vector<std::uint8_t> explore_svg(const ExploreState& state);

/// PNG views, drawn with the process's one GL session (rotviz/app/output/gl_session.hpp), which
/// the constructor makes, so that a failure shows there.
class ExploreFrameRenderer {
 public:
  ExploreFrameRenderer();

  render::image::Image draw(const ExploreState& state);
  /// draw() encoded as the PNG `rotviz render` writes (its text chunks record the scene TOML);
  /// `alt_text`, when given, gets the alt text of what was drawn, as `rotviz render --alt-text`
  /// (or a frame of `rotviz animate`) says it.
  std::vector<std::uint8_t> png(const ExploreState& state, std::string* alt_text = nullptr);
};

}  // namespace rotviz::app
