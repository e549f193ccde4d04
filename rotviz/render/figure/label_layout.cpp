// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/label_layout.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "rotviz/render/figure/geometry.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/font_metrics.hpp"
#include "rotviz/render/figure/layout.hpp"

namespace rotviz::render::figure {

namespace {

/// Sizes, as fractions of the label's em, at the framebuffer's pixels.
constexpr float kHaloEm = 0.07f;      ///< the halo around each glyph (≥ 2 px)
constexpr float kGapEm = 0.25f;       ///< anchor ↔ box
constexpr float kSpacingEm = 0.1f;    ///< box ↔ box
constexpr float kLeaderEm = 0.05f;    ///< a leader's width (≥ 1 px)
constexpr float kStepEm = 0.3f;       ///< an animation's label moves at most this far a frame
constexpr float kPanelFontPx = 15.0f;  ///< the panel's font at overlay_scale 1 (the margins scale with it)
constexpr float kLabelMarginPx = 4.0f;  ///< label ↔ picture edge, at overlay_scale 1

glm::vec3 linear_mix(glm::vec3 a, glm::vec3 b, float t) { return a + (b - a) * t; }

/// `c` moved towards `towards` (the picture's background) until `ink` reads on it at `ratio`.
glm::vec3 readable_behind(glm::vec3 c, glm::vec3 towards, glm::vec3 ink, double ratio) {
  if (contrast_ratio(c, ink) >= ratio) return c;
  float lo = 0.0f, hi = 1.0f;
  for (int i = 0; i < 12; ++i) {
    const float mid = 0.5f * (lo + hi);
    (contrast_ratio(linear_mix(c, towards, mid), ink) >= ratio ? hi : lo) = mid;
  }
  return linear_mix(c, towards, hi);
}

}  // namespace

glm::vec3 label_background(const Figure& fig, const Rect& box) {
  const glm::vec2 at = 0.5f * (box.min + box.max);
  struct Layer {
    float depth;
    glm::vec4 color;
  };
  std::vector<Layer> layers;
  // The layer of triangle (a, b, c) at `at`, when its projection covers it.
  auto cover = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec4 color) {
    const glm::vec3 pa = fig.camera.to_pixel(a), pb = fig.camera.to_pixel(b), pc = fig.camera.to_pixel(c);
    const float det = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
    if (std::abs(det) < 1e-6f) return;
    const float u = ((at.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (at.y - pa.y)) / det;
    const float v = ((pb.x - pa.x) * (at.y - pa.y) - (at.x - pa.x) * (pb.y - pa.y)) / det;
    if (u < 0.0f || v < 0.0f || u + v > 1.0f) return;
    layers.push_back({pa.z + u * (pb.z - pa.z) + v * (pc.z - pa.z), color});
  };
  for (const Primitive& p : fig.primitives) {
    if (const auto* s = std::get_if<Surface>(&p)) {
      const bool glass = s->translucent();
      for (std::size_t t = 0; t + 2 < s->indices.size(); t += 3) {
        const std::uint32_t i0 = s->indices[t], i1 = s->indices[t + 1], i2 = s->indices[t + 2];
        glm::vec4 c = s->colors[i0];
        const glm::vec3 centre = (s->positions[i0] + s->positions[i1] + s->positions[i2]) / 3.0f;
        const glm::vec3 to_eye = fig.camera.perspective ? fig.camera.eye - centre : fig.camera.to_eye;
        if (glm::dot(s->normals[i0], to_eye) < 0.0f) {  // a back face: hidden, or seen through glass
          if (s->closed && !glass) continue;
          c.a *= s->back_alpha;
        }
        cover(s->positions[i0], s->positions[i1], s->positions[i2], c);
      }
    } else if (const auto* d = std::get_if<Disc>(&p)) {
      const glm::vec3 u = any_perpendicular(d->normal), v = glm::cross(d->normal, u);
      const auto rim = arc_points(d->centre, u, v, d->radius, 0.0f, 6.2831853f, 48);
      for (std::size_t k = 0; k + 1 < rim.size(); ++k) cover(d->centre, rim[k], rim[k + 1], d->color);
    }
  }
  std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) { return a.depth > b.depth; });
  glm::vec3 c = fig.palette.background;
  for (const Layer& l : layers) c = linear_mix(c, glm::vec3(l.color), l.color.a);  // back to front
  return c;
}

FigureLabels lay_out_labels(const Figure& fig) {
  FigureLabels out;
  if (fig.labels.empty()) return out;
  const float size = std::max(6.0f, std::round(fig.label_font_px));  // the labels' em, whole pixels
  const float halo = std::max(2.0f, std::round(kHaloEm * size));  // 2 px at least: one lets the figure through
  const float s = std::max(6.0f, std::round(kPanelFontPx * fig.overlay_scale)) / kPanelFontPx;
  const LabelFont& font = LabelFont::find(fig.label_typeface);
  const MeasureRun measure = [&](const LabelRun& r, float em) { return measure_run(font, r, em); };

  std::vector<SetLabel> set;
  set.reserve(fig.labels.size());
  for (const LabelAnchor& l : fig.labels)
    set.push_back(set_label(label_runs(l.text, fig.vector_decoration), size, kLabelAscent * size, kLabelDescent * size,
                            measure));
  std::size_t next = 0;  // place_figure_labels asks for the shown labels' sizes in order
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < fig.labels.size(); ++i)
    if (!fig.labels[i].hidden) shown.push_back(i);
  auto box_size = [&](const LabelAnchor&) {
    const SetLabel& t = set[shown.at(next++)];
    return glm::vec2(t.width + 2 * halo, t.above + t.below + 2 * halo);
  };
  std::vector<Rect> obstacles;
  if (fig.panel_reserve) obstacles.push_back(Rect{fig.panel_reserve->min, fig.panel_reserve->max});
  LabelLayout layout;
  const float inset = std::round(kLabelMarginPx * s);
  layout.bounds = Rect{{inset, inset}, {static_cast<float>(fig.camera.width) - inset, static_cast<float>(fig.camera.height) - inset}};
  layout.gap_px = std::round(kGapEm * size);
  layout.spacing_px = std::round(kSpacingEm * size);
  layout.max_step_px = std::max(2.0f, kStepEm * size);
  const std::vector<LabelPlacement> placed = place_figure_labels(fig, box_size, obstacles, layout);

  // Leaders: a neutral grey between the ink of the text and the page, never an element's colour.
  const glm::vec3 grey = linear_mix(fig.palette.ink, fig.palette.background, 0.45f);
  out.labels.resize(fig.labels.size());
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {
    const LabelAnchor& l = fig.labels[i];
    const LabelPlacement& p = placed[i];
    LaidOutLabel& o = out.labels[i];
    const glm::vec3 a = fig.camera.to_pixel(l.world);
    o.anchor = glm::vec2(a.x, a.y);
    o.size_px = size;
    o.halo_px = halo;
    o.ink = glm::vec4(l.color, l.alpha);
    o.drawn = !p.dropped;
    o.reason = p.reason;
    if (!o.drawn) continue;
    o.box = p.box;
    out.memory.offset[static_cast<std::size_t>(l.id)] = 0.5f * (p.box.min + p.box.max) - o.anchor;
    const glm::vec3 behind = readable_behind(label_background(fig, p.box), fig.palette.background, l.color, kHaloInkContrast);
    o.halo = glm::vec4(behind, l.alpha * l.alpha);  // its stamps overlap: a fading halo fades as alpha²
    o.baseline = glm::vec2(std::round(p.box.min.x + halo), std::round(p.box.min.y + halo + set[i].above));
    for (const SetRun& r : set[i].runs) {
      float x = o.baseline.x + r.x;
      for (const auto& [file, text] : font.pieces(r.run.face, r.run.text)) {
        LabelGlyphRun g;
        g.text = text;
        g.source = text == r.run.text ? r.run.source : text;
        g.file = file;
        g.face = r.run.face;
        g.script = r.run.script;
        g.size_px = r.size;
        g.origin = glm::vec2(x, o.baseline.y - r.rise_px);
        x += measure_piece(file, text, r.size).advance;
        o.runs.push_back(std::move(g));
      }
    }
    for (const OverArrow& m : set[i].arrows) {
      const float y = o.baseline.y - m.height;
      const glm::vec2 p0(o.baseline.x + m.x0, y), p1(o.baseline.x + m.x1, y);
      o.marks.push_back({p0, p1, m.thickness});
      o.marks.push_back({p1 + glm::vec2(-m.head, -0.45f * m.head), p1, m.thickness});
      o.marks.push_back({p1 + glm::vec2(-m.head, 0.45f * m.head), p1, m.thickness});
    }
    if (p.leader) {
      o.leader = LabelLine{(*p.leader)[0], (*p.leader)[1], std::max(1.0f, std::round(kLeaderEm * size))};
      o.leader_color = glm::vec4(grey, l.alpha);
    }
  }
  return out;
}

}  // namespace rotviz::render::figure
