// SPDX-License-Identifier: MIT
#pragma once
/// The analysis panel in a vector figure: the content of rotviz/render/figure/panel.hpp laid out
/// as rotviz/render/gl/overlay.cpp lays it out with Dear ImGui (its padding, spacing, value
/// column, pixel-snapped glyph advances, window size and corner), so that the file shows the
/// PNG's panel — but its box, matrix brackets and eigenvalue circle are paths and its text is
/// text (selectable, searchable), not pixels.

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/vector/draw_list.hpp"

namespace rotviz::render::vector {

/// Appends the panel of `content` to `list` (panel_items, panel_texts), at the corner and the
/// size (Figure::overlay_scale) the PNG draws it, in the theme's panel colours.
void add_panel(DrawList& list, const Figure& figure, const OverlayOptions& overlay, Theme theme,
               const PanelContent& content);

}  // namespace rotviz::render::vector
