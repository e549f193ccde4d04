// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/tessellate.hpp"

#include "rotviz/render/figure/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>
#include <vector>

#include "rotviz/render/gl/outline_visibility.hpp"

namespace rotviz::render::gl {

namespace {

int tube_sides(figure::Element e) { return e == figure::Element::rhombus || e == figure::Element::arc || e == figure::Element::projections ? 8 : 6; }

int arc_segments(const figure::Arc& a) {
  const bool path = a.element == figure::Element::path;
  const float per_turn = path ? 160.0f : 128.0f;
  return std::max(path ? 4 : 8, static_cast<int>((a.t1 - a.t0) / 6.2831853f * per_turn));
}

float radius_of(const figure::Pen& pen) { return 0.5f * pen.width.world; }

class Tessellator {
 public:
  Tessellator(RasterMeshes& out, const OutlineVisibility* visibility) : out_(out), visibility_(visibility) {}
  TriangleMesh bodies;  ///< opaque closed surfaces, put before the rest of `opaque` at the end

  void operator()(const figure::Surface& s) {
    TriangleMesh& m = s.translucent() ? out_.translucent : s.closed ? bodies : out_.opaque_two_sided;
    if (&m == &out_.translucent) out_.back_alpha = s.back_alpha;
    for (TriangleMesh* to : {&m, &out_.body_depth}) {
      const auto first = static_cast<std::uint32_t>(to->vertices.size());
      for (std::size_t i = 0; i < s.positions.size(); ++i)
        to->add_vertex(s.positions[i], s.normals[i], s.colors[i], s.lit ? 1.0f : 0.0f);
      for (std::uint32_t i : s.indices) to->indices.push_back(first + i);
    }
  }

  void operator()(const figure::Polyline& l) {
    if (l.hidden && visibility_ && !l.hidden->dash) {
      place(l);
    } else if (l.hidden) {
      stroke(out_.outline, l, l.pen);
      stroke(out_.outline_hidden, l, *l.hidden);
    } else {
      const std::size_t first = out_.opaque.vertices.size();
      stroke(out_.opaque, l, l.pen);
      if (!l.lit)  // Polyline::lit: a flat halo
        for (std::size_t i = first; i < out_.opaque.vertices.size(); ++i) out_.opaque.vertices[i].lit = 0.0f;
    }
  }

  void operator()(const figure::Arc& a) {
    const float r = radius_of(a.pen);
    const int n = arc_segments(a);
    if (!a.head) {
      add_tube(out_.opaque, figure::arc_points(a.centre, a.u, a.v, a.radius, a.t0, a.t1, n), r, a.pen.color, a.closed,
               tube_sides(a.element));
      return;
    }
    // The stroke runs into the cone a fifth of the head's length (no seam); the cone's tip is at t1.
    const float head = a.head->length.world;
    const float t_head = a.t1 - head / a.radius;
    add_tube(out_.opaque, figure::arc_points(a.centre, a.u, a.v, a.radius, a.t0, t_head + 0.2f * head / a.radius, n), r,
             a.pen.color, false, tube_sides(a.element));
    const glm::vec3 tip = a.centre + a.radius * (std::cos(a.t1) * a.u + std::sin(a.t1) * a.v);
    const glm::vec3 base = a.centre + a.radius * (std::cos(t_head) * a.u + std::sin(t_head) * a.v);
    add_cone(out_.opaque, base, tip, a.head->radius.world, a.pen.color, 20);
  }

  void operator()(const figure::Arrow& a) {
    add_arrow(out_.opaque, a.from, a.to, ArrowStyle{radius_of(a.pen), a.head_radius.world, a.head_length.world},
              a.pen.color);
  }

  void operator()(const figure::Dot& d) {
    const bool big = d.element == figure::Element::fixed_point;
    add_sphere(out_.opaque, d.centre, d.radius.world, d.color, big ? 12 : 10, big ? 24 : 20);
  }

  void operator()(const figure::Disc& d) {
    // One ring, 128 segments as its rim: a flat layer that depth peeling orders per sample.
    add_disc(out_.plane_disc, d.centre, d.normal, d.radius, d.color, d.lit ? 1.0f : 0.0f, 1, 128);
    out_.plane_normal = d.normal;
  }

 private:
  /// An outline cut where a body surface starts or stops hiding it (outline_visibility.hpp):
  /// its seen runs to outline_front, its hidden runs' hidden pen to outline_hidden_flat, laid
  /// onto the surface hiding them. A run is drawn as add_tube draws a polyline.
  void place(const figure::Polyline& l) {
    struct Run {
      std::vector<glm::vec3> points;
      int plane;
    };
    std::vector<glm::vec3> pts = l.points;
    if (l.closed && pts.size() > 2) pts.push_back(pts.front());
    std::vector<Run> runs;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      for (const OutlineVisibility::Part& part : visibility_->split(pts[i], pts[i + 1], l.pen.width.world)) {
        if (!runs.empty() && runs.back().plane == part.plane) runs.back().points.push_back(part.b);
        else runs.push_back({{part.a, part.b}, part.plane});
      }
    const int sides = tube_sides(l.element);
    if (runs.size() == 1) {  // seen or hidden whole: the polyline as it is, closed or not
      emit(runs.front().plane, l.points, l.closed, l, sides);
      return;
    }
    if (l.closed && runs.front().plane == runs.back().plane) {  // the loop's start is no cut
      runs.back().points.insert(runs.back().points.end(), runs.front().points.begin() + 1, runs.front().points.end());
      runs.erase(runs.begin());
    }
    for (const Run& run : runs) emit(run.plane, run.points, false, l, sides);
  }

  void emit(int plane, std::span<const glm::vec3> points, bool closed, const figure::Polyline& l, int sides) {
    if (plane < 0) {
      add_tube(out_.outline_front, points, radius_of(l.pen), l.pen.color, closed, sides);
      return;
    }
    const auto first = out_.outline_hidden_flat.vertices.size();
    add_tube(out_.outline_hidden_flat, points, radius_of(*l.hidden), l.hidden->color, closed, sides);
    for (auto i = first; i < out_.outline_hidden_flat.vertices.size(); ++i) {
      Vertex& v = out_.outline_hidden_flat.vertices[i];
      v.position = visibility_->onto(plane, v.position);
    }
  }

  void stroke(TriangleMesh& m, const figure::Polyline& l, const figure::Pen& pen) {
    const float r = radius_of(pen);
    if (pen.dash) {  // each segment dashed on its own
      for (std::size_t i = 0; i + 1 < l.points.size(); ++i)
        add_dashed_tube(m, l.points[i], l.points[i + 1], r, pen.dash->on.world, pen.dash->off.world, pen.color,
                        tube_sides(l.element));
      return;
    }
    add_tube(m, l.points, r, pen.color, l.closed, tube_sides(l.element));
  }

  RasterMeshes& out_;
  const OutlineVisibility* visibility_;
};

}  // namespace

RasterMeshes tessellate(const figure::Figure& figure, bool place_outlines) {
  RasterMeshes out;
  // Outlines are cut on the CPU only where the hidden-line shader would run: with a
  // translucent body (opaque ones mark their front-most samples in the stencil instead).
  std::optional<OutlineVisibility> visibility;
  if (place_outlines &&
      std::any_of(figure.primitives.begin(), figure.primitives.end(), [](const figure::Primitive& p) {
        const auto* s = std::get_if<figure::Surface>(&p);
        return s && s->translucent();
      }))
    visibility.emplace(figure);
  if (visibility && !visibility->usable()) visibility.reset();
  Tessellator t(out, visibility ? &*visibility : nullptr);
  for (const figure::Primitive& p : figure.primitives) std::visit(t, p);
  // Line art shaded flat, as the vector backend strokes and fills it: every tube,
  // arrowhead and point in the colour its pen has lit as facing the eye (lighting.hpp
  // eye_facing_shade; vector/from_figure.cpp lit_line), one colour across it — a PNG's d⁻ is the
  // PDF's purple, P₀'s point the PDF's disc, with no bright ridge or dark rim; only surfaces
  // (bodies, a lit D) keep their shading. (Normals stay: the meshes stay closed and outward.)
  for (TriangleMesh* lines : {&out.opaque, &out.outline, &out.outline_front})
    for (Vertex& v : lines->vertices)
      if (v.lit > 0.0f) v.color = glm::vec4(figure::eye_facing_shade(figure.camera, v.position, glm::vec3(v.color)), v.color.a), v.lit = 0.0f;
  // Body surfaces first in `opaque` (the stencil marks them: renderer.cpp's hidden lines).
  out.opaque_body_indices = t.bodies.indices.size();
  const auto shift = static_cast<std::uint32_t>(t.bodies.vertices.size());
  for (std::uint32_t i : out.opaque.indices) t.bodies.indices.push_back(i + shift);
  t.bodies.vertices.insert(t.bodies.vertices.end(), out.opaque.vertices.begin(), out.opaque.vertices.end());
  out.opaque = std::move(t.bodies);
  if (out.outline.indices.empty() && out.outline_hidden.indices.empty()) out.body_depth.clear();  // nothing asks for it
  // Hidden lines flat, unlit: a thin tube's shading (dark rims, a bright ridge) sampled by 4×
  // MSAA at ~1 px comes out dotted.
  for (TriangleMesh* m : {&out.outline_hidden, &out.outline_hidden_flat})
    for (Vertex& v : m->vertices) v.lit = 0.0f;
  return out;
}

}  // namespace rotviz::render::gl
