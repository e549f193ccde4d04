// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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

}  // namespace

std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         const LabelLayout& layout) {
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
    auto cost = [&](const Rect& box) {
      const Rect padded = box.expanded(0.5f * layout.spacing_px);
      float c = 0.0f;
      for (const Rect& p : placed) c += padded.overlap_area(p.expanded(0.5f * layout.spacing_px));
      for (const Rect& o : obstacles) c += padded.overlap_area(o);
      return c;
    };
    Rect best{};
    float best_cost = std::numeric_limits<float>::infinity();
    bool found = false;
    for (float ring : kRings) {
      const float distance = layout.gap_px + ring * r.size.y;
      for (float turn : kTurns) {
        const Rect box = clamped(box_towards(r.anchor, rotated(pref, turn), distance, r.size), layout.bounds);
        const float c = cost(box);
        if (c < best_cost) best_cost = c, best = box;
        if (c <= 0.0f) {
          found = true;
          break;
        }
      }
      if (found) break;
    }
    out[index] = LabelPlacement{best, found};
    placed.push_back(best);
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
  const std::vector<LabelRequest> requests = label_requests(fig, box_size);
  return place_labels(requests, obstacles, layout);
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
  }
  return 15;
}

}  // namespace rotviz::render
