// SPDX-License-Identifier: MIT
#pragma once
/// One figure to be written, whatever the backend and whoever asks (`rotviz render`, `animate`,
/// the explorer, the Python module): the figure model's input (the analysis, the pose and motion,
/// the options with the output size, a frame's panel extras), the file format, and what the file
/// records (provenance::Record: scene, flags, alt text, a frame's inputs). write_figure.hpp turns
/// it into bytes or a file; callers include no backend's header (tests/render/include_rules.sh).

#include <string>

#include "rotviz/app/output/format.hpp"
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/alt_text.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/panel.hpp"

namespace rotviz::app {

struct FigureRequest {
  core::RotationAnalysis analysis;  ///< the panel's numbers (and the still's construction)
  render::figure::FigureInput input;        ///< pose, A, motion (render::figure::figure_input, plus a frame's motion)
  render::figure::FigureOptions options;    ///< what is drawn, and the size (options.output)
  render::figure::PanelExtras extras;       ///< a frame's additions to the panel (t, φ(t), A(t))
  OutputFormat format = OutputFormat::png;
  std::string title;                ///< the scene's name (a vector document's title)
  /// What the file records. Its alt_text is made by the writer from what the backend drew
  /// (request_alt_text), not set here.
  provenance::Record record;
  /// An animation frame or a view along a path: what its alt text says of the animation
  /// (render::figure::frame_alt_text); nullopt: a still.
  std::optional<render::figure::AnimationAltText> animation;
};

/// The alt text of `request` drawn as `drawn` (a still's or a frame's).
std::string request_alt_text(const FigureRequest& request, const render::figure::DrawnFigure& drawn);

/// What the backends draw of `request`, found on the CPU (its figure built and its labels laid
/// out as both backends do, no GL): for the alt text of a figure not being written.
render::figure::DrawnFigure drawn_figure(const FigureRequest& request);

/// request_alt_text(request, drawn_figure(request)).
std::string request_alt_text(const FigureRequest& request);

/// The still of the prepared `scene` (prepare_still) as `rotviz render` writes it, in `format`,
/// recording `flags` (rotviz/app/flags/recorded.hpp). The rotation is analysed here, once: the drawing, the
/// panel and the alt text all read this analysis.
FigureRequest still_request(const Scene& scene, const std::string& flags = {}, OutputFormat format = OutputFormat::png);

}  // namespace rotviz::app
