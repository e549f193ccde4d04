// SPDX-License-Identifier: MIT
#pragma once
/// Label placement: where each of a figure's labels (Figure::labels) goes on the picture.
///
/// A label sits at the screen projection of its anchor, pushed off the element along the screen
/// projection of `away`, with a gap. Greedy, in priority order (the named vectors first, the
/// triad letters last): each label tries candidate boxes — the side it had in the previous
/// frame of an animation (LabelRequest::previous), spots beside its arrow's shaft
/// (LabelRequest::along), then its preferred direction turned by ±30°, ±60°, … up to 180°, at
/// growing distances — and takes the first that is inside the picture, overlaps neither a label
/// placed before it nor an obstacle (the panel), and crosses no projected line of the figure;
/// with none, the one that crosses the least line. A label never sits on or next to another
/// element's arrowhead (kHeadClearanceHeights; it would name that arrow: ScreenSegment::head)
/// while any allowed place keeps clear of the heads; only when none does is the least crossing
/// taken as before. A box away from its anchor gets a leader:
/// a short line back to it, at most kMaxLeaderHeights × the label's height long, that crosses
/// no line of another element and no other leader, and never runs along an arrow (it would read
/// as the arrow's continuation). A label with no such place is dropped (`reason`: "no_room"),
/// so the less important labels give way first. An animation's label keeps its side while that
/// stays free, and moves at most LabelLayout::max_step_px a frame when it must change.
/// Pure CPU, no GL, no fonts (label_layout.hpp measures the text): tested directly
/// (tests/render/overlay_labels_test.cpp, tests/render/figure/).

#include <array>
#include <cstddef>
#include <optional>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"

namespace rotviz::render::figure {

/// Label boxes are pixel rectangles (pixel_rect.hpp): y down, min inclusive, max exclusive.
using Rect = PixelRect;

/// One label to place, in pixels: the anchor point, the preferred unit direction to push the
/// label towards (zero: no preference, up-right is taken), and the label's box size.
struct LabelRequest {
  glm::vec2 anchor{0.0f};
  glm::vec2 away{0.0f};
  glm::vec2 size{0.0f};
  int priority = 0;  ///< lower is placed first
  /// The element's other end (an arrow's tail, pixels) when the anchor is its tip: spots beside
  /// the shaft are tried before a leader.
  std::optional<glm::vec2> along = std::nullopt;
  /// The box centre's offset from the anchor in the previous frame (pixels): tried first, and
  /// the new place is reached in steps of LabelLayout::max_step_px.
  std::optional<glm::vec2> previous = std::nullopt;
  int owner = -1;  ///< the element it names (ScreenSegment::owner): its own lines may touch its leader
};

struct LabelPlacement {
  Rect box;           ///< where the label's box goes (inside `bounds`); empty when dropped
  bool clear = true;  ///< false when every candidate overlapped something (least overlap taken)
  /// Left out: no candidate kept clear of the labels placed before it and the obstacles, and
  /// its priority is kDroppablePriority or more (a less important label gives way).
  bool dropped = false;
  /// From near the anchor to the box's nearest point, when the box had to move away from the
  /// anchor (farther than the gap plus 0.6 of the label's height): a short leader line.
  std::optional<std::array<glm::vec2, 2>> leader;
  /// Why it is not drawn (dropped): "hidden" (its element is behind an opaque body) or
  /// "no_room" (no free place within a leader's reach); null when drawn.
  const char* reason = nullptr;
};

/// The longest leader, in label heights (the label's box: its line and halo).
inline constexpr float kMaxLeaderHeights = 1.25f;

/// The space a label keeps from another element's arrowhead, in label heights (its box's).
inline constexpr float kHeadClearanceHeights = 0.4f;

/// Labels of this priority or more (D, C, c₂, c₃, v₀*, v₁*, x, y, z) are dropped rather than
/// printed over another label or the panel; the named vectors and φ, ω never are.
inline constexpr int kDroppablePriority = 6;

/// A projected line of the figure that labels keep off: pixels, with its half width.
struct ScreenSegment {
  glm::vec2 a{0.0f}, b{0.0f};
  float half_width = 0.5f;
  int owner = -1;      ///< the element it draws (static_cast<int>(Element)), -1: none
  bool arrow = false;  ///< an arrow's shaft: no leader runs along it
  bool head = false;   ///< an arrow's head: no other element's label sits on it
};

struct LabelLayout {
  Rect bounds;          ///< the picture, usually inset by a margin
  float gap_px = 4.0f;  ///< free space between the anchor and the nearest edge of the box
  /// Extra space kept between two boxes (the halo around the glyphs).
  float spacing_px = 2.0f;
  /// How far a label moves from one animation frame to the next when it changes its place.
  float max_step_px = 6.0f;
};

/// Places `requests` (result in the same order). Deterministic: ties go to the earlier
/// candidate, equal priorities keep the input order. `lines`: projected lines a label keeps
/// off too (a crossing costs its length inside the box × its width, as an overlapped area).
std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         const LabelLayout& layout);
std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         std::span<const ScreenSegment> lines, const LabelLayout& layout);

/// Every projected line and arrow of the figure — polylines (body outlines, the section, the
/// rhombus, drop lines, the right-angle mark), arrow shafts and heads, arcs (P's path, D's
/// rim, φ) — as pixel segments with their half widths: what labels keep off.
std::vector<ScreenSegment> label_obstacle_lines(const Figure& figure);

/// The requests for a figure's labels (Figure::labels, same order): each anchor projected by
/// the figure's camera, pushed along the screen direction of its `away`, with its priority;
/// `box_size` gives each label's box in pixels (the backend's font metrics, halo included).
std::vector<LabelRequest> label_requests(const Figure& figure,
                                         const std::function<glm::vec2(const LabelAnchor&)>& box_size);

/// Places a figure's labels (result in Figure::labels order) around `obstacles` (the panel) and
/// off the figure's projected lines (label_obstacle_lines). Hidden labels (LabelAnchor::hidden)
/// are not placed: their placement is dropped.
std::vector<LabelPlacement> place_figure_labels(const Figure& figure,
                                                const std::function<glm::vec2(const LabelAnchor&)>& box_size,
                                                std::span<const Rect> obstacles, const LabelLayout& layout);

/// Screen direction of `away` at `world` through the camera (unit, y down), zero when `away`
/// is zero or points (nearly) along the line of sight.
glm::vec2 screen_direction(const Camera& camera, glm::vec3 world, glm::vec3 away);

/// Placement priority of a label (lower first): v₀, v₁, d⁺, d⁻, φ, ω, then D, C, c₂, c₃,
/// v₀*, v₁*, and the triad letters x, y, z last.
int label_priority(LabelId id);

}  // namespace rotviz::render::figure
