// SPDX-License-Identifier: MIT
#pragma once
// The layout report of `rotviz render --layout FILE.json` as JSON text.

#include <string>

#include "rotviz/render/figure/layout.hpp"

namespace rotviz::app {

/// {"width", "height", "content_box": [x0, y0, x1, y1], "panel": {"box": [...]} or null,
///  "labels": [{"text", "element", "box" (null when not drawn), "anchor": [x, y],
///  "anchor_visible", "drawn", "contrast" (null when not measured)}]}. Output pixels, origin at
/// the top left, x1/y1 exclusive.
std::string layout_json(const render::figure::LayoutReport& report);

}  // namespace rotviz::app
