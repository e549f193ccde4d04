// SPDX-License-Identifier: MIT
#pragma once
/// The analysis panel in a vector figure: the figure's panel layout (rotviz/render/figure/
/// panel_layout.hpp, place_panel) as it is, its box, rules, brackets and eigenvalue circle as
/// paths and its glyph runs as text (selectable, searchable) — the PNG's panel, laid out once.

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/vector/draw_list.hpp"

namespace rotviz::render::vector {

/// Appends the panel of `content` to `list` (panel_layout, panel_items), where and as the PNG
/// draws it (Figure::panel_style in the corner of Figure::panel_reserve). Nothing when the
/// figure has no panel.
void add_panel(DrawList& list, const figure::Figure& figure, const figure::PanelContent& content);

}  // namespace rotviz::render::vector
