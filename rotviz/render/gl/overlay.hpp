// SPDX-License-Identifier: MIT
#pragma once
/// The overlay baked into a figure's pixels (not a window on top): the Dear ImGui panel of the analysis and the
/// labels beside the figure's elements, drawn in the Renderer's GL context, into its
/// single-sample framebuffer after the figure's MSAA resolve, through Renderer's OverlayPass hook.
///
/// Panel (when FigureOptions::overlay.enabled): the content of rotviz/render/figure/panel.hpp
///   (build_panel) laid out by the figure (rotviz/render/figure/panel_layout.hpp, place_panel)
///   and stamped here glyph by glyph with ImDrawList, as the vector backend draws the same layout.
/// Labels (when the figure has any: FigureElements::labels): see rotviz/render/figure/labels.hpp; text in the
///   element's colour with a halo in the background colour, Figure::label_font_px tall.
/// Fonts: the label font's files, one atlas with exactly the glyphs the laid-out runs print,
///   kept across frames (rotviz/render/gl/overlay_fonts.hpp).
/// Deterministic: one ImGui context per Overlay, fixed DeltaTime, no ini file, no mouse; each
///   draw stamps what the figure laid out in one ImGui frame, so the result never depends on
///   what was drawn before.
///
/// Lifetime: GL objects are created on the first draw (inside an OverlayPass, so the Renderer's
/// context is current) and deleted by ~Overlay, which must run while that context exists:
/// declare the Overlay after the Renderer.

#include <memory>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/render/figure/alt_text.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/labels.hpp"
#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/gl/label_contrast.hpp"
#include "rotviz/render/gl/overlay_fonts.hpp"
#include "rotviz/render/gl/renderer.hpp"

namespace rotviz::core {
struct RotationAnalysis;
}

namespace rotviz::render::gl {

struct PrintedText {
  OverlayFont font;
  std::string text;  ///< UTF-8
};

/// What the last draw() put on the picture (framebuffer pixels, y down): for tests and tools.
struct OverlayReport {
  std::optional<figure::Rect> panel;        ///< the panel's box, when drawn
  std::vector<figure::Rect> labels;         ///< each label's box (with its halo), figure order
  figure::FigureLabels label_layout;        ///< the labels as laid out (label_layout.hpp), figure order
  std::vector<PrintedText> texts;           ///< every string handed to ImGui, with its font
  /// The panel as the figure laid it out and this draw stamped it (place_panel), when drawn.
  std::optional<figure::PanelLayout> panel_layout;
  /// With set_layout_report(true): the figure's layout (rotviz/render/figure/layout.hpp) with
  /// the label boxes, the panel box and each label's contrast against the pixels under it.
  figure::LayoutReport layout;
  /// What the figure and this draw showed: the alt text's source (alt_text.hpp drawn_figure).
  figure::DrawnFigure drawn;
};

class Overlay {
 public:
  Overlay();
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  /// The hook for Renderer::render(..., overlay). `analysis`, `options` must outlive the
  /// render call (they are referenced, not copied); `extras` is copied.
  OverlayPass pass(const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                   const figure::PanelExtras& extras = {});

  /// Draws panel and labels for `frame` (called by the pass). Draws nothing at all — the
  /// framebuffer is untouched — when the panel is off and the figure has no labels.
  void draw(const OverlayFrame& frame, const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
            const figure::PanelExtras& extras = {});

  const OverlayReport& last_report() const { return report_; }
  /// On: each draw fills last_report().layout, reading back the pixels under the labels
  /// (which makes llvmpipe finish the figure first: off by default, as for animations).
  void set_layout_report(bool on) { layout_report_ = on; }

  /// True when the loaded `font` has a real glyph (not the fallback '?') for `cp`. Valid after
  /// a draw; the atlas holds the glyphs printed so far (since its last size change).
  bool has_glyph(char32_t cp, OverlayFont font) const;
  /// How many font atlases the draws built (OverlayFonts::builds): one for an animation whose
  /// frames print the same glyphs at the same sizes.
  int atlas_builds() const;

 private:
  struct State;
  void lay_out(const figure::Figure& fig, const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
               const figure::PanelExtras& extras, bool panel);
  void stamp(const OverlayFrame& frame);
  void render_passes(const OverlayFrame& frame);
  void read_label_backgrounds(const OverlayFrame& frame);
  void measure_labels(const OverlayFrame& frame);
  std::vector<std::optional<BoxPixels>> backgrounds_;  ///< each label's box before its text (measure only)
  float label_halo_px_ = 1.0f;

  std::unique_ptr<State> state_;
  OverlayReport report_;
  bool layout_report_ = false;
};

}  // namespace rotviz::render::gl
