// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <variant>

#include "rotviz/render/figure/geometry.hpp"

namespace rotviz::render {

float Rect::overlap_area(const Rect& o) const {
  const float w = std::min(max.x, o.max.x) - std::max(min.x, o.min.x);
  const float h = std::min(max.y, o.max.y) - std::max(min.y, o.min.y);
  return w > 0.0f && h > 0.0f ? w * h : 0.0f;
}

namespace {

/// The box of size `size` moved (as little as possible) to lie inside `bounds`; a box larger
/// than the bounds is aligned to their top-left corner.
Rect clamped(Rect box, const Rect& bounds) {
  const glm::vec2 size = box.max - box.min;
  glm::vec2 lo = box.min;
  lo.x = std::max(bounds.min.x, std::min(lo.x, bounds.max.x - size.x));
  lo.y = std::max(bounds.min.y, std::min(lo.y, bounds.max.y - size.y));
  return {lo, lo + size};
}

glm::vec2 rotated(glm::vec2 v, float deg) {
  const float a = deg * 3.14159265358979f / 180.0f;
  const float c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// The box whose nearest point to `anchor` along `dir` is `distance` away: the centre goes to
/// anchor + dir · (distance + support of the half-box in dir).
Rect box_towards(glm::vec2 anchor, glm::vec2 dir, float distance, glm::vec2 size) {
  const float support = 0.5f * (std::abs(dir.x) * size.x + std::abs(dir.y) * size.y);
  const glm::vec2 centre = anchor + dir * (distance + support);
  return {centre - 0.5f * size, centre + 0.5f * size};
}

/// Length of segment ab inside `box` (Liang–Barsky).
float clipped_length(glm::vec2 a, glm::vec2 b, const Rect& box) {
  const glm::vec2 d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  const float p[4] = {-d.x, d.x, -d.y, d.y};
  const float q[4] = {a.x - box.min.x, box.max.x - a.x, a.y - box.min.y, box.max.y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0f) {
      if (q[k] < 0.0f) return 0.0f;
      continue;
    }
    const float t = q[k] / p[k];
    if (p[k] < 0.0f) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return 0.0f;
  }
  return (t1 - t0) * glm::length(d);
}

}  // namespace

std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         const LabelLayout& layout) {
  return place_labels(requests, obstacles, {}, layout);
}

std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         std::span<const ScreenSegment> lines, const LabelLayout& layout) {
  std::vector<std::size_t> order(requests.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return requests[a].priority < requests[b].priority; });

  // Turns of the preferred direction, nearest first, and distances as multiples of the gap
  // plus of the label height (so crowded labels stack outwards).
  static constexpr float kTurns[] = {0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180};
  static constexpr float kRings[] = {0.0f, 0.75f, 1.75f, 3.0f, 4.5f, 6.5f};

  std::vector<LabelPlacement> out(requests.size());
  std::vector<Rect> placed;
  placed.reserve(requests.size());
  for (std::size_t index : order) {
    const LabelRequest& r = requests[index];
    const glm::vec2 pref = glm::length(r.away) > 1e-6f ? glm::normalize(r.away) : glm::normalize(glm::vec2(1, -1));
    // Overlap with labels placed before and with the obstacles (areas)…
    auto label_cost = [&](const Rect& box) {
      const Rect padded = box.expanded(0.5f * layout.spacing_px);
      float c = 0.0f;
      for (const Rect& p : placed) c += padded.overlap_area(p.expanded(0.5f * layout.spacing_px));
      for (const Rect& o : obstacles) c += padded.overlap_area(o);
      return c;
    };
    // … and with the figure's lines (length inside the box × the line's width, an area too).
    auto line_cost = [&](const Rect& box) {
      float c = 0.0f;
      for (const ScreenSegment& s : lines) {
        const Rect grown = box.expanded(s.half_width + 0.5f * layout.spacing_px);
        if (std::max(s.a.x, s.b.x) < grown.min.x || std::min(s.a.x, s.b.x) > grown.max.x ||
            std::max(s.a.y, s.b.y) < grown.min.y || std::min(s.a.y, s.b.y) > grown.max.y)
          continue;
        c += clipped_length(s.a, s.b, grown) * 2.0f * s.half_width;
      }
      return c;
    };
    Rect best{};
    float best_cost = std::numeric_limits<float>::infinity();
    bool found = false;
    for (float ring : kRings) {
      const float distance = layout.gap_px + ring * r.size.y;
      for (float turn : kTurns) {
        const Rect box = clamped(box_towards(r.anchor, rotated(pref, turn), distance, r.size), layout.bounds);
        const float c = label_cost(box) + line_cost(box);
        if (c < best_cost) best_cost = c, best = box;
        if (c <= 0.0f) {
          found = true;
          break;
        }
      }
      if (found) break;
    }
    LabelPlacement& p = out[index];
    if (!found && r.priority >= kDroppablePriority && label_cost(best) > 0.0f) {
      p.dropped = true;
      p.clear = false;
      continue;
    }
    p.box = best;
    p.clear = found;
    const glm::vec2 near = glm::clamp(r.anchor, best.min, best.max);
    const float away = glm::length(near - r.anchor);
    if (away > layout.gap_px + 0.6f * r.size.y) {
      const glm::vec2 d = (near - r.anchor) / away;
      p.leader = std::array<glm::vec2, 2>{r.anchor + 0.5f * layout.gap_px * d, near};
    }
    placed.push_back(best);
  }
  return out;
}

std::vector<ScreenSegment> label_obstacle_lines(const Figure& fig) {
  std::vector<ScreenSegment> out;
  const Camera& cam = fig.camera;
  auto px = [&](glm::vec3 w) {
    const glm::vec3 p = cam.to_pixel(w);
    return glm::vec2(p.x, p.y);
  };
  auto chain = [&](const std::vector<glm::vec3>& pts, float half, bool closed) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) out.push_back({px(pts[i]), px(pts[i + 1]), half});
    if (closed && pts.size() > 2) out.push_back({px(pts.back()), px(pts.front()), half});
  };
  for (const Primitive& p : fig.primitives) {
    if (const auto* l = std::get_if<Polyline>(&p)) chain(l->points, 0.5f * l->pen.width.px, l->closed);
    if (const auto* a = std::get_if<Arc>(&p))
      chain(arc_points(a->centre, a->u, a->v, a->radius, a->t0, a->t1, a->closed ? 48 : 24), 0.5f * a->pen.width.px,
            false);
    if (const auto* a = std::get_if<Arrow>(&p)) {
      out.push_back({px(a->from), px(a->to), 0.5f * a->pen.width.px});
      // The head: its last head_length as a segment as wide as the head.
      const float len = glm::length(a->to - a->from);
      if (len > 0.0f) {
        const float head = std::min(a->head_length.world, 0.4f * len);
        out.push_back({px(a->to - (a->to - a->from) * (head / len)), px(a->to), a->head_radius.px * head /
                                                                                  std::max(a->head_length.world, 1e-12f)});
      }
    }
  }
  return out;
}

std::vector<LabelRequest> label_requests(const Figure& fig,
                                         const std::function<glm::vec2(const LabelAnchor&)>& box_size) {
  std::vector<LabelRequest> requests;
  requests.reserve(fig.labels.size());
  for (const LabelAnchor& l : fig.labels) {
    const glm::vec3 p = fig.camera.to_pixel(l.world);
    LabelRequest r;
    r.anchor = glm::vec2(p.x, p.y);
    r.away = screen_direction(fig.camera, l.world, l.away);
    r.size = box_size(l);
    r.priority = l.priority;
    requests.push_back(r);
  }
  return requests;
}

std::vector<LabelPlacement> place_figure_labels(const Figure& fig,
                                                const std::function<glm::vec2(const LabelAnchor&)>& box_size,
                                                std::span<const Rect> obstacles, const LabelLayout& layout) {
  // Hidden labels are not placed: the others are placed as if they did not exist.
  std::vector<std::size_t> shown;
  Figure visible_only;  // labels only: label_requests reads nothing else but the camera
  visible_only.camera = fig.camera;
  for (std::size_t i = 0; i < fig.labels.size(); ++i)
    if (!fig.labels[i].hidden) shown.push_back(i), visible_only.labels.push_back(fig.labels[i]);
  const std::vector<LabelRequest> requests = label_requests(visible_only, box_size);
  const std::vector<ScreenSegment> lines = label_obstacle_lines(fig);
  const std::vector<LabelPlacement> placed = place_labels(requests, obstacles, lines, layout);
  std::vector<LabelPlacement> out(fig.labels.size(), LabelPlacement{Rect{}, false, true, std::nullopt});
  for (std::size_t k = 0; k < shown.size(); ++k) out[shown[k]] = placed[k];
  return out;
}

glm::vec2 screen_direction(const Camera& camera, glm::vec3 world, glm::vec3 away) {
  const float len = glm::length(away);
  if (!(len > 0.0f)) return glm::vec2(0.0f);
  // A step along `away` of one pixel's world length keeps the perspective divide well-conditioned.
  const float step = camera.world_per_pixel * 8.0f / len;
  const glm::vec3 a = camera.to_pixel(world), b = camera.to_pixel(world + away * step);
  const glm::vec2 d(b.x - a.x, b.y - a.y);
  const float l = glm::length(d);
  return l > 1.0f ? d / l : glm::vec2(0.0f);  // under 1/8 of the step: along the line of sight
}

int label_priority(LabelId id) {
  switch (id) {
    case LabelId::v0: return 0;
    case LabelId::v1: return 1;
    case LabelId::compare: return 2;
    case LabelId::d_plus: return 2;
    case LabelId::d_minus: return 3;
    case LabelId::phi: return 4;
    case LabelId::omega: return 5;
    case LabelId::plane: return 6;
    case LabelId::fixed_point: return 7;
    case LabelId::c2: return 8;
    case LabelId::c3: return 9;
    case LabelId::v0_star: return 10;
    case LabelId::v1_star: return 11;
    case LabelId::x: return 12;
    case LabelId::y: return 13;
    case LabelId::z: return 14;
    case LabelId::half_phi: return 15;
  }
  return 15;
}

}  // namespace rotviz::render
