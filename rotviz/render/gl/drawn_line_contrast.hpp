// SPDX-License-Identifier: MIT
#pragma once
/// The layout report's line contrast (rotviz/render/figure/line_contrast.hpp) measured on the
/// framebuffer an overlay pass sees: the resolved figure, before labels and panel.

#include <vector>

#include "rotviz/render/figure/line_contrast.hpp"
#include "rotviz/render/gl/renderer.hpp"

namespace rotviz::render::gl {

/// Reads the bound framebuffer once and measures each line-like element of `frame.figure`.
std::vector<figure::ElementLayoutReport> drawn_line_contrast(const OverlayFrame& frame);

}  // namespace rotviz::render::gl
