// SPDX-License-Identifier: MIT
#pragma once
/// What the eye sees of a figure's points: a label whose anchor an opaque body hides is moved to
/// a visible point of its element, or left out: printed over the body, it would be read as naming the body.

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"

namespace rotviz::render::figure {

/// True when no opaque Surface of the figure (a body with every alpha 1) lies between `world`
/// and the eye. Hits within half a pixel of `world` do not count (a point on the body's face is
/// seen). Translucent surfaces and the disc D hide nothing.
bool anchor_visible(const Figure& figure, glm::vec3 world);

/// True when any Surface of the figure, opaque or translucent, lies between `world` and the eye
/// (where a line with a hidden pen is drawn with it: primitives.hpp Polyline::hidden).
bool behind_surface(const Figure& figure, glm::vec3 world);

/// Each label whose anchor is hidden moves to the visible point of its element (sampled along
/// its arrows, lines, arcs, dots, disc rim) nearest to the anchor; with none, it is marked
/// hidden (LabelAnchor::hidden: not drawn, reported as drawn = false).
void move_hidden_anchors(Figure& figure);

/// True when every point sampled along `e` (move_hidden_anchors' samples: its arrows, lines,
/// arcs, dots and disc rim; a body's surface has none, so it is never hidden) lies behind an
/// opaque body: the element is not seen at all, and the alt text does not claim it.
bool element_hidden(const Figure& figure, Element e);

}  // namespace rotviz::render::figure
