// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "rotviz/render/figure/geometry.hpp"

namespace rotviz::render::figure {

namespace {

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

/// Grows a box by the projection of points, each with a margin in pixels.
struct BoxGrower {
  const Camera& cam;
  glm::vec2 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
  void add(glm::vec3 world, float margin_px = 0.0f) {
    const glm::vec3 p = cam.to_pixel(world);
    lo = glm::min(lo, glm::vec2(p.x, p.y) - margin_px);
    hi = glm::max(hi, glm::vec2(p.x, p.y) + margin_px);
  }
  void operator()(const Surface& s) {
    for (const glm::vec3& p : s.positions) add(p);
  }
  void operator()(const Polyline& l) {
    for (const glm::vec3& p : l.points) add(p, 0.5f * l.pen.width.px);
  }
  void operator()(const Arc& a) {
    for (const glm::vec3& p : arc_points(a.centre, a.u, a.v, a.radius, a.t0, a.t1, 64))
      add(p, std::max(0.5f * a.pen.width.px, a.head ? a.head->radius.px : 0.0f));
  }
  void operator()(const Arrow& a) {
    add(a.from, 0.5f * a.pen.width.px);
    add(a.to, a.head_radius.px);
  }
  void operator()(const Dot& d) { add(d.centre, d.radius.px); }
  void operator()(const Disc& d) {
    const glm::vec3 u = any_perpendicular(d.normal), v = glm::cross(d.normal, u);
    for (const glm::vec3& p : arc_points(d.centre, u, v, d.radius, 0.0f, 6.2831853f, 128)) add(p);
  }
};

}  // namespace

double relative_luminance(glm::vec3 c) {
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

double contrast_ratio(glm::vec3 a, glm::vec3 b) {
  const double la = relative_luminance(a), lb = relative_luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Rect content_box(const Figure& fig) {
  BoxGrower g{fig.camera};
  for (const Primitive& p : fig.primitives) std::visit(g, p);
  const Rect picture{{0.0f, 0.0f}, {static_cast<float>(fig.camera.width), static_cast<float>(fig.camera.height)}};
  if (!(g.hi.x > g.lo.x && g.hi.y > g.lo.y)) return Rect{};
  Rect r{glm::floor(glm::max(g.lo, picture.min)), glm::ceil(glm::min(g.hi, picture.max))};
  return r.empty() ? Rect{} : r;
}

LayoutReport figure_layout(const Figure& fig) {
  LayoutReport r;
  r.width = fig.camera.width;
  r.height = fig.camera.height;
  r.content_box = content_box(fig);
  for (const LabelAnchor& l : fig.labels) {
    LabelLayoutReport e;
    e.text = l.text;
    e.element = l.element;
    const glm::vec3 p = fig.camera.to_pixel(l.world);
    e.anchor = glm::vec2(p.x, p.y);
    e.anchor_visible = !l.hidden && anchor_visible(fig, l.world);
    e.drawn = !l.hidden;
    if (l.hidden) e.reason = "hidden";
    r.labels.push_back(std::move(e));
  }
  r.elements = line_elements(fig);
  return r;
}

LayoutReport scaled(const LayoutReport& in, int factor) {
  if (factor <= 1) return in;
  const float f = static_cast<float>(factor);
  auto box = [&](const Rect& b) { return Rect{glm::floor(b.min / f), glm::ceil(b.max / f)}; };
  LayoutReport r = in;
  r.width = in.width / factor;
  r.height = in.height / factor;
  r.content_box = box(in.content_box);
  if (in.panel) r.panel = box(*in.panel);
  for (LabelLayoutReport& l : r.labels) {
    if (!l.box.empty()) l.box = box(l.box);
    l.anchor /= f;
    if (l.leader) l.leader = LabelLine{l.leader->a / f, l.leader->b / f, l.leader->width_px / f};
  }
  return r;
}

}  // namespace rotviz::render::figure
