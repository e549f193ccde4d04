// SPDX-License-Identifier: MIT
#pragma once
/// What the eye sees of a figure's points: a label whose anchor an opaque body hides is moved to
/// a visible point of its element, or left out: printed over the body, it would be read as naming the body.

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"

namespace rotviz::render {

/// True when no opaque Surface of the figure (a body with every alpha 1) lies between `world`
/// and the eye. Hits within half a pixel of `world` do not count (a point on the body's face is
/// seen). Translucent surfaces and the disc D hide nothing.
bool anchor_visible(const Figure& figure, glm::vec3 world);

/// Each label whose anchor is hidden moves to the visible point of its element (sampled along
/// its arrows, lines, arcs, dots, disc rim) nearest to the anchor; with none, it is marked
/// hidden (LabelAnchor::hidden: not drawn, reported as drawn = false).
void move_hidden_anchors(Figure& figure);

}  // namespace rotviz::render
