// SPDX-License-Identifier: MIT
#pragma once
/// A figure as the bytes of a file, whatever the backend: the figure model's input (the analysis,
/// the pose and motion, the options, the panel's extras) and a format in; PNG, PDF, SVG or EPS
/// bytes out. PNG is drawn by the GL backend (rotviz/render/gl), the vector formats by the vector
/// backend (rotviz/render/vector). Callers such as the explorer (rotviz/app/explore_*.cpp) use
/// only this and the figure model, never a backend's header (tests/render/include_rules.sh).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rotviz/app/output/output_format.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/image/image.hpp"

namespace rotviz::app {

/// One figure, as the figure model describes it.
struct FigureRequest {
  core::RotationAnalysis analysis;  ///< the panel's numbers (and the still's construction)
  render::FigureInput input;        ///< pose, A, motion (render::figure_input, plus a frame's motion)
  render::FigureOptions options;
  render::PanelExtras extras;       ///< a frame's additions to the panel (t, φ(t), A(t))
  // What the file records, so that it can be remade (`rotviz scene`):
  std::string title;       ///< the scene's name
  std::string scene_text;  ///< the scene TOML
  std::string flags;       ///< the flags line (recorded_flags.hpp); empty: none recorded
  /// The alt text (rotviz/render/figure/alt_text.hpp): the PNG's Description, the SVG's <desc>,
  /// the PDF's Subject; empty: none.
  std::string alt_text;
};

/// The figure in a vector format (PDF, SVG, EPS): hidden-surface removal on the CPU, no GL
/// context. Thread-safe. Throws std::invalid_argument for OutputFormat::png.
std::vector<std::uint8_t> vector_figure_bytes(const FigureRequest& request, OutputFormat format);

/// Draws figures in any format. Holds a GL context (made on first use, or by start_raster())
/// for PNG: use one object on one thread only. Vector formats never make the context.
class FigureRenderer {
 public:
  FigureRenderer();
  ~FigureRenderer();
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;

  /// Makes the GL context now, so that a failure shows at once (throws what the backend throws).
  void start_raster();
  /// The pixels of the PNG (GL).
  render::Image draw(const FigureRequest& request);
  /// The file's bytes: PNG (RGBA when the background is transparent; text chunks Software,
  /// Description, rotviz:scene and, when set, rotviz:flags) or vector_figure_bytes().
  std::vector<std::uint8_t> bytes(const FigureRequest& request, OutputFormat format);

 private:
  struct Raster;
  std::unique_ptr<Raster> raster_;
};

}  // namespace rotviz::app
