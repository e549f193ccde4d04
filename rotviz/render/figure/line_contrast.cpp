// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/line_contrast.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "rotviz/render/figure/geometry.hpp"
#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/figure/visibility.hpp"

namespace rotviz::render::figure {

namespace {

/// Samples every this many framebuffer pixels along a line (at a supersample of 1).
constexpr float kSampleStepPx = 4.0f;
/// The background pixels beside a line: this far past its edge, output pixels.
constexpr float kBesideNearPx = 1.5f, kBesideFarPx = 3.0f;

/// One line-like primitive's part to sample: world segments, its pens.
struct LinePart {
  std::vector<std::pair<glm::vec3, glm::vec3>> segments;
  const Pen* pen = nullptr;
  const Pen* hidden = nullptr;  ///< Polyline::hidden: drawn where the line is behind a surface
};

std::optional<LinePart> line_part(const Primitive& p) {
  LinePart part;
  if (const auto* a = std::get_if<Arrow>(&p)) {
    const glm::vec3 d = a->to - a->from;
    const float len = glm::length(d);
    if (!(len > 0.0f)) return std::nullopt;
    const float head = std::min(a->head_length.world, 0.4f * len);
    part.segments.emplace_back(a->from, a->to - (head / len) * d);  // the shaft: beside a head is the head
    part.pen = &a->pen;
  } else if (const auto* l = std::get_if<Polyline>(&p)) {
    if (!l->lit) return std::nullopt;  // a flat halo (the right-angle mark's): background, not a line
    for (std::size_t i = 0; i + 1 < l->points.size(); ++i) part.segments.emplace_back(l->points[i], l->points[i + 1]);
    if (l->closed && l->points.size() > 2) part.segments.emplace_back(l->points.back(), l->points.front());
    part.pen = &l->pen;
    if (l->hidden) part.hidden = &*l->hidden;
  } else if (const auto* a = std::get_if<Arc>(&p)) {
    float t1 = a->t1;
    if (a->head && a->radius > 0.0f) t1 = std::max(a->t0, t1 - a->head->length.world / a->radius);
    const int n = std::max(2, static_cast<int>(std::ceil((t1 - a->t0) / 0.05f)));
    const auto pts = arc_points(a->centre, a->u, a->v, a->radius, a->t0, t1, n);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) part.segments.emplace_back(pts[i], pts[i + 1]);
    part.pen = &a->pen;
  } else {
    return std::nullopt;  // surfaces, dots and the disc are areas, not lines
  }
  return part;
}

/// The samples of one element in one colour: drawn or not, and the luminances beside and of it.
struct Pool {
  Element element;
  glm::vec3 color;
  bool drawn = false;
  double sum_bg = 0.0;
  std::size_t n_bg = 0;
};

Pool& pool_of(std::vector<Pool>& pools, Element e, glm::vec3 color) {
  for (Pool& p : pools)
    if (p.element == e && p.color == color) return p;
  return pools.emplace_back(Pool{e, color});
}

/// One primitive's visible samples into the pools of its element (one per pen colour).
void sample(const Figure& fig, Element e, const LinePart& part, const PixelAt* pixel, std::vector<Pool>& pools) {
  const Camera& cam = fig.camera;
  const float ss = static_cast<float>(std::max(1, fig.supersample));
  const glm::vec3 bg = fig.palette.background;
  for (const auto& [a, b] : part.segments) {
    const glm::vec3 pa = cam.to_pixel(a), pb = cam.to_pixel(b);
    const glm::vec2 d2 = glm::vec2(pb) - glm::vec2(pa);
    const float len = glm::length(d2);
    if (!(len > 0.5f)) continue;  // seen end-on
    const glm::vec2 dir = d2 / len, normal(-dir.y, dir.x);
    const int n = std::max(1, static_cast<int>(std::ceil(len / (kSampleStepPx * ss))));
    for (int k = 0; k < n; ++k) {
      const float t = (static_cast<float>(k) + 0.5f) / static_cast<float>(n);
      const glm::vec3 w = a + t * (b - a);
      const glm::vec2 at = glm::mix(glm::vec2(pa), glm::vec2(pb), t);
      if (at.x < 0.0f || at.y < 0.0f || at.x >= static_cast<float>(cam.width) || at.y >= static_cast<float>(cam.height))
        continue;
      const Pen* pen = part.pen;
      if (part.hidden) {
        if (behind_surface(fig, w)) pen = part.hidden;
      } else if (!anchor_visible(fig, w)) {
        continue;  // hidden by an opaque body: not drawn here
      }
      Pool& pool = pool_of(pools, e, glm::vec3(pen->color));
      pool.drawn = true;
      if (!pixel) continue;
      const float half = 0.5f * pen->width.px;
      for (const float off : {kBesideNearPx, kBesideFarPx})
        for (const float side : {-1.0f, 1.0f}) {
          const glm::vec2 q = at + side * (half + off * ss) * normal;
          const int x = static_cast<int>(std::floor(q.x)), y = static_cast<int>(std::floor(q.y));
          if (x < 0 || y < 0 || x >= cam.width || y >= cam.height) continue;
          const glm::vec4 c = (*pixel)(x, y);  // premultiplied
          pool.sum_bg += relative_luminance(glm::clamp(glm::vec3(c) + (1.0f - c.a) * bg, 0.0f, 1.0f));
          ++pool.n_bg;
        }
    }
  }
}

std::vector<ElementLayoutReport> measure_all(const Figure& fig, const PixelAt* pixel) {
  std::vector<Pool> pools;
  std::vector<ElementLayoutReport> out;
  for (const Primitive& p : fig.primitives) {
    const auto part = line_part(p);
    if (!part) continue;
    const Element e = element_of(p);
    if (std::none_of(out.begin(), out.end(), [&](const ElementLayoutReport& r) { return r.element == e; }))
      out.push_back(ElementLayoutReport{e, false, std::nullopt});
    sample(fig, e, *part, pixel, pools);
  }
  for (const Pool& p : pools) {
    auto it = std::find_if(out.begin(), out.end(), [&](const ElementLayoutReport& r) { return r.element == p.element; });
    it->drawn = it->drawn || p.drawn;
    if (p.n_bg == 0) continue;
    const double l_bg = p.sum_bg / static_cast<double>(p.n_bg), l_line = relative_luminance(p.color);
    const double c = (std::max(l_bg, l_line) + 0.05) / (std::min(l_bg, l_line) + 0.05);
    it->contrast = it->contrast ? std::min(*it->contrast, c) : c;
  }
  return out;
}

}  // namespace

std::vector<ElementLayoutReport> line_elements(const Figure& figure) { return measure_all(figure, nullptr); }

std::vector<ElementLayoutReport> measure_line_contrast(const Figure& figure, const PixelAt& pixel) {
  return measure_all(figure, &pixel);
}

}  // namespace rotviz::render::figure
