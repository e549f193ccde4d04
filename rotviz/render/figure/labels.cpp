// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/labels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <variant>

#include "rotviz/render/figure/geometry.hpp"
#include "rotviz/render/figure/visibility.hpp"

namespace rotviz::render::figure {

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

/// Distance of point p from segment ab.
float point_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float l2 = glm::dot(d, d);
  const float t = l2 > 0.0f ? std::clamp(glm::dot(p - a, d) / l2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}

/// Distance between segments pq and ab (0 when they cross).
float segment_distance(glm::vec2 p, glm::vec2 q, glm::vec2 a, glm::vec2 b) {
  auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
  const float d1 = cross(q - p, a - p), d2 = cross(q - p, b - p), d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0) return 0.0f;
  return std::min({point_segment(p, a, b), point_segment(q, a, b), point_segment(a, p, q), point_segment(b, p, q)});
}

}  // namespace

std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         const LabelLayout& layout) {
  return place_labels(requests, obstacles, {}, layout);
}

namespace {

// Turns of the preferred direction, nearest first, and distances in label heights: the first
// ring touches the anchor, the last stays within a leader's reach.
constexpr float kTurns[] = {0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180};
constexpr float kRings[] = {0.0f, 0.4f, 0.8f};
// Spots beside an arrow's shaft, as fractions of the way from its tip to its tail.
constexpr float kAlong[] = {0.2f, 0.35f, 0.5f};

using Leader = std::array<glm::vec2, 2>;

/// A place a label may take: its box, the element's point it belongs to (its leader starts there)
/// and that leader, if the box is away from the point.
struct Candidate {
  Rect box;
  glm::vec2 from;
  std::optional<Leader> leader;
};

/// The labels placed one by one in priority order, each against the obstacles, the figure's
/// lines and the labels and leaders placed before it.
class Placer {
 public:
  Placer(std::span<const Rect> obstacles, std::span<const ScreenSegment> lines, const LabelLayout& layout)
      : obstacles_(obstacles), lines_(lines), layout_(layout) {}

  LabelPlacement place(const LabelRequest& r) {
    LabelPlacement p;
    std::vector<Candidate> candidates = candidates_for(r);
    const std::optional<std::size_t> best = choose(r, candidates);
    if (!best) {  // nowhere free within a leader's reach: a less important label than those placed
      p.dropped = true;
      p.clear = false;
      p.reason = "no_room";
      return p;
    }
    std::size_t chosen = *best;
    if (r.previous && chosen != 0) chosen = step_toward(r, candidates, chosen);
    p.box = candidates[chosen].box;
    p.clear = line_cost(p.box) <= 0.0f;
    p.leader = candidates[chosen].leader;
    if (p.leader) leaders_.push_back(*p.leader);
    placed_.push_back(p.box);
    return p;
  }

 private:
  /// Overlap with labels placed before, their leaders and the obstacles (areas).
  float label_cost(const Rect& box) const {
    const Rect padded = box.expanded(0.5f * layout_.spacing_px);
    float c = 0.0f;
    for (const Rect& p : placed_) c += padded.overlap_area(p.expanded(0.5f * layout_.spacing_px));
    for (const Rect& o : obstacles_) c += padded.overlap_area(o);
    for (const auto& l : leaders_) c += clipped_length(l[0], l[1], padded);
    return c;
  }

  /// Overlap with the figure's lines (length inside the box × the line's width, an area too).
  float line_cost(const Rect& box) const {
    float c = 0.0f;
    for (const ScreenSegment& s : lines_) {
      const Rect grown = box.expanded(s.half_width + 0.5f * layout_.spacing_px);
      if (std::max(s.a.x, s.b.x) < grown.min.x || std::min(s.a.x, s.b.x) > grown.max.x ||
          std::max(s.a.y, s.b.y) < grown.min.y || std::min(s.a.y, s.b.y) > grown.max.y)
        continue;
      c += clipped_length(s.a, s.b, grown) * 2.0f * s.half_width;
    }
    return c;
  }

  /// On or next to another element's arrowhead (within kHeadClearanceHeights of the label's
  /// height): the head would read as this label's (the reference's v₁ by d⁻'s head, which ends
  /// at v₁'s tip).
  bool on_foreign_head(const LabelRequest& r, const Rect& box) const {
    const float clearance = kHeadClearanceHeights * r.size.y;
    for (const ScreenSegment& s : lines_)
      if (s.head && s.owner != r.owner && clipped_length(s.a, s.b, box.expanded(s.half_width + clearance)) > 0.0f)
        return true;
    return false;
  }

  /// The leader from `from` (a point of the element) to `box` into `leader`, none when the box
  /// is at the point; false when that leader is not allowed (too long, crossing, along an arrow).
  bool leader_for(const LabelRequest& r, glm::vec2 from, const Rect& box, std::optional<Leader>& leader) const {
    leader.reset();
    const glm::vec2 near = glm::clamp(from, box.min, box.max);
    const float away = glm::length(near - from);
    if (!(away > layout_.gap_px + 0.6f * r.size.y)) return true;
    const glm::vec2 d = (near - from) / away;
    const Leader seg{from + 0.5f * layout_.gap_px * d, near};
    if (glm::length(seg[1] - seg[0]) > kMaxLeaderHeights * r.size.y) return false;
    // Crossing: tested from past the anchor's own crowd (lines meeting at C) to the box.
    const glm::vec2 test_from = from + 1.5f * layout_.gap_px * d;
    for (const ScreenSegment& s : lines_) {
      const glm::vec2 sd = s.b - s.a;
      const float sl = glm::length(sd);
      if (s.arrow && sl > 1e-3f) {  // never along an arrow that passes the anchor
        if (point_segment(from, s.a, s.b) < layout_.gap_px + s.half_width && std::abs(glm::dot(sd / sl, d)) > 0.94f)
          return false;
      }
      if (s.owner >= 0 && s.owner == r.owner) continue;
      if (segment_distance(test_from, seg[1], s.a, s.b) < s.half_width + 0.5f) return false;
    }
    for (const auto& l : leaders_)
      if (segment_distance(seg[0], seg[1], l[0], l[1]) < 1.0f) return false;
    leader = seg;
    return true;
  }

  /// The places in order of preference: last frame's place, then rings of turns round the
  /// anchor, and spots beside an arrow's shaft.
  std::vector<Candidate> candidates_for(const LabelRequest& r) const {
    const glm::vec2 pref = glm::length(r.away) > 1e-6f ? glm::normalize(r.away) : glm::normalize(glm::vec2(1, -1));
    std::vector<Candidate> candidates;
    auto add = [&](glm::vec2 from, glm::vec2 dir, float distance) {
      candidates.push_back({clamped(box_towards(from, dir, distance, r.size), layout_.bounds), from, {}});
    };
    if (r.previous) {
      const glm::vec2 c = r.anchor + *r.previous;
      candidates.push_back({clamped(Rect{c - 0.5f * r.size, c + 0.5f * r.size}, layout_.bounds), r.anchor, {}});
    }
    for (float ring : kRings) {
      for (float turn : kTurns) add(r.anchor, rotated(pref, turn), layout_.gap_px + ring * r.size.y);
      if (ring == 0.0f && r.along && glm::length(*r.along - r.anchor) > 2.0f * r.size.y) {
        const glm::vec2 shaft = glm::normalize(*r.along - r.anchor);
        glm::vec2 side(-shaft.y, shaft.x);
        if (glm::dot(side, pref) < 0.0f || (glm::dot(side, pref) == 0.0f && side.y > 0.0f)) side = -side;
        for (float t : kAlong)
          for (const glm::vec2 n : {side, -side}) add(glm::mix(r.anchor, *r.along, t), n, layout_.gap_px);
      }
    }
    return candidates;
  }

  /// Without a previous place: the first free candidate in order. With one: of the freest, the
  /// nearest to where the label was (it keeps its side when it can). Off another element's
  /// arrowhead first: a place on one is taken only when no place is off them. Fills in the
  /// candidates' leaders as it tests them.
  std::optional<std::size_t> choose(const LabelRequest& r, std::vector<Candidate>& candidates) const {
    std::optional<std::size_t> best;
    float best_cost = std::numeric_limits<float>::infinity();
    float best_distance = std::numeric_limits<float>::infinity();
    bool best_on_head = true;
    const glm::vec2 was = r.previous ? r.anchor + *r.previous : r.anchor;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      Candidate& c = candidates[k];
      if (!leader_for(r, c.from, c.box, c.leader) || label_cost(c.box) > 0.0f) continue;
      const bool on_head = on_foreign_head(r, c.box);
      const float cost = line_cost(c.box);
      const float distance = glm::length(0.5f * (c.box.min + c.box.max) - was);
      const bool better = on_head != best_on_head
                              ? !on_head
                              : cost < best_cost || (r.previous && cost == best_cost && distance < best_distance);
      if (!best || better) best_on_head = on_head, best_cost = cost, best_distance = distance, best = k;
      if (cost <= 0.0f && !on_head && !r.previous) break;
    }
    return best;
  }

  /// An animation's label that changes its place moves there in steps of layout.max_step_px: the
  /// index of the step's candidate (appended), or `chosen` when the jump is short or the step is
  /// not allowed. On the way it may cross a line for a few frames, never a label or the leader rules.
  std::size_t step_toward(const LabelRequest& r, std::vector<Candidate>& candidates, std::size_t chosen) const {
    const glm::vec2 was = r.anchor + *r.previous;
    const glm::vec2 to = 0.5f * (candidates[chosen].box.min + candidates[chosen].box.max);
    const float jump = glm::length(to - was);
    if (jump <= layout_.max_step_px) return chosen;
    const glm::vec2 c = was + (to - was) * (layout_.max_step_px / jump);
    Candidate step{clamped(Rect{c - 0.5f * r.size, c + 0.5f * r.size}, layout_.bounds), r.anchor, {}};
    if (!leader_for(r, step.from, step.box, step.leader) || label_cost(step.box) > 0.0f) return chosen;
    candidates.push_back(step);
    return candidates.size() - 1;
  }

  std::span<const Rect> obstacles_;
  std::span<const ScreenSegment> lines_;
  const LabelLayout& layout_;
  std::vector<Rect> placed_;
  std::vector<Leader> leaders_;  // drawn so far: no leader crosses another
};

}  // namespace

std::vector<LabelPlacement> place_labels(std::span<const LabelRequest> requests, std::span<const Rect> obstacles,
                                         std::span<const ScreenSegment> lines, const LabelLayout& layout) {
  std::vector<std::size_t> order(requests.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return requests[a].priority < requests[b].priority; });
  std::vector<LabelPlacement> out(requests.size());
  Placer placer(obstacles, lines, layout);
  for (std::size_t index : order) out[index] = placer.place(requests[index]);
  return out;
}

std::vector<ScreenSegment> label_obstacle_lines(const Figure& fig) {
  std::vector<ScreenSegment> out;
  const Camera& cam = fig.camera;
  auto px = [&](glm::vec3 w) {
    const glm::vec3 p = cam.to_pixel(w);
    return glm::vec2(p.x, p.y);
  };
  int owner = -1;
  auto chain = [&](const std::vector<glm::vec3>& pts, float half, bool closed) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) out.push_back({px(pts[i]), px(pts[i + 1]), half, owner});
    if (closed && pts.size() > 2) out.push_back({px(pts.back()), px(pts.front()), half, owner});
  };
  for (const Primitive& p : fig.primitives) {
    owner = static_cast<int>(element_of(p));
    if (const auto* l = std::get_if<Polyline>(&p)) chain(l->points, 0.5f * l->pen.width.px, l->closed);
    if (const auto* a = std::get_if<Arc>(&p))
      chain(arc_points(a->centre, a->u, a->v, a->radius, a->t0, a->t1, a->closed ? 48 : 24), 0.5f * a->pen.width.px,
            false);
    if (const auto* a = std::get_if<Arrow>(&p)) {
      out.push_back({px(a->from), px(a->to), 0.5f * a->pen.width.px, owner, true});
      // The head: its last head_length as a segment as wide as the head.
      const float len = glm::length(a->to - a->from);
      if (len > 0.0f) {
        const float head = std::min(a->head_length.world, 0.4f * len);
        out.push_back({px(a->to - (a->to - a->from) * (head / len)), px(a->to),
                       a->head_radius.px * head / std::max(a->head_length.world, 1e-12f), owner, false, true});
      }
    }
  }
  return out;
}

namespace {

/// label_requests for the labels `which` (indices into Figure::labels, in that order).
std::vector<LabelRequest> requests_for(const Figure& fig, std::span<const std::size_t> which,
                                       const std::function<glm::vec2(const LabelAnchor&)>& box_size) {
  std::vector<LabelRequest> requests;
  requests.reserve(which.size());
  auto px = [&](glm::vec3 w) {
    const glm::vec3 p = fig.camera.to_pixel(w);
    return glm::vec2(p.x, p.y);
  };
  for (const std::size_t i : which) {
    const LabelAnchor& l = fig.labels[i];
    LabelRequest r;
    r.anchor = px(l.world);
    r.away = screen_direction(fig.camera, l.world, l.away);
    r.size = box_size(l);
    r.priority = l.priority;
    r.owner = static_cast<int>(l.element);
    // An arrow of its element whose tip is the anchor: spots beside its shaft, where the shaft
    // is seen (beside a shaft an opaque body hides, the label would sit on the body's face).
    for (const Primitive& p : fig.primitives)
      if (const auto* a = std::get_if<Arrow>(&p); a && a->element == l.element && glm::length(px(a->to) - r.anchor) < 1.0f &&
                                                  std::all_of(std::begin(kAlong), std::end(kAlong), [&](float t) {
                                                    return anchor_visible(fig, glm::mix(a->to, a->from, t));
                                                  }))
        r.along = px(a->from);
    if (fig.label_memory) r.previous = fig.label_memory->offset[static_cast<std::size_t>(l.id)];
    requests.push_back(r);
  }
  return requests;
}

}  // namespace

std::vector<LabelRequest> label_requests(const Figure& fig,
                                         const std::function<glm::vec2(const LabelAnchor&)>& box_size) {
  std::vector<std::size_t> all(fig.labels.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return requests_for(fig, all, box_size);
}

std::vector<LabelPlacement> place_figure_labels(const Figure& fig,
                                                const std::function<glm::vec2(const LabelAnchor&)>& box_size,
                                                std::span<const Rect> obstacles, const LabelLayout& layout) {
  // Hidden labels are not placed: the others are placed as if they did not exist.
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < fig.labels.size(); ++i)
    if (!fig.labels[i].hidden) shown.push_back(i);
  const std::vector<LabelRequest> requests = requests_for(fig, shown, box_size);
  const std::vector<ScreenSegment> lines = label_obstacle_lines(fig);
  const std::vector<LabelPlacement> placed = place_labels(requests, obstacles, lines, layout);
  LabelPlacement hidden;
  hidden.clear = false;
  hidden.dropped = true;
  hidden.reason = "hidden";
  std::vector<LabelPlacement> out(fig.labels.size(), hidden);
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

}  // namespace rotviz::render::figure
