// SPDX-License-Identifier: MIT
// Figure → VectorScene (from_figure.hpp).
#include "rotviz/render/vector/from_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "rotviz/render/figure/geometry.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/label_text.hpp"
#include "rotviz/render/figure/labels.hpp"
#include "rotviz/render/figure/lighting.hpp"
#include "rotviz/render/vector/cairo_writer.hpp"

namespace rotviz::render::vector {
namespace {

// The raster backend's shading (figure/lighting.hpp), per vertex of a surface.
struct Shader {
  const figure::Camera& cam;
  glm::vec3 light;
  glm::vec3 to_eye(glm::vec3 p) const { return cam.perspective ? glm::normalize(cam.eye - p) : cam.to_eye; }
  glm::vec3 operator()(glm::vec3 position, glm::vec3 normal, glm::vec4 color, float lit_weight) const {
    const glm::vec3 e = to_eye(position);
    glm::vec3 n = glm::normalize(normal);
    if (glm::dot(n, e) < 0.0f) n = -n;
    const float lambert = std::max(glm::dot(n, light), 0.0f);
    const float x = std::max(glm::dot(n, glm::normalize(light + e)), 0.0f);
    const float spec = figure::kSpecular * std::pow(x, 48.0f);
    const glm::vec3 c(color);
    const glm::vec3 lit = c * (figure::kAmbient + figure::kDiffuse * lambert) + glm::vec3(spec);
    return glm::clamp(glm::mix(c, lit, lit_weight), 0.0f, 1.0f);
  }
};

/// A surface's triangle: corner indices into the welded positions, its lit colour, its plane.
struct Tri {
  std::array<std::uint32_t, 3> idx;
  glm::vec4 color;
  glm::vec3 normal;  // geometric, unit
};

/// 8-bit colour and alpha as one key: faces that a PNG cannot tell apart merge.
std::uint32_t color_key(glm::vec4 c) {
  auto b = [](float x) { return static_cast<std::uint32_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  return b(c.r) << 24 | b(c.g) << 16 | b(c.b) << 8 | b(c.a);
}

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// The surface's triangles as lit polygons; coplanar same-colour neighbours (sharing an edge:
/// corners at equal positions — a Surface has one vertex per corner) merge into one polygon
/// where their union is bounded by one loop.
void add_surface(const figure::Surface& m, const Shader& shade, float seam_px, VectorScene& out, std::uint32_t& next_group) {
  // Weld corners at equal positions, so that neighbours share indices.
  std::map<std::array<float, 3>, std::uint32_t> weld;
  std::vector<glm::vec3> pos;
  std::vector<std::uint32_t> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 p = m.positions[i];
    auto [it, fresh] = weld.emplace(std::array<float, 3>{p.x, p.y, p.z}, static_cast<std::uint32_t>(pos.size()));
    if (fresh) pos.push_back(p);
    id[i] = it->second;
  }
  const bool translucent = m.translucent();
  std::vector<Tri> tris;
  tris.reserve(m.triangle_count());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t c0 = m.indices[t], c1 = m.indices[t + 1], c2 = m.indices[t + 2];
    const glm::vec3 a = m.positions[c0], b = m.positions[c1], c = m.positions[c2];
    const glm::vec3 cr = glm::cross(b - a, c - a);
    if (!(glm::length(cr) > 0.0f)) continue;
    const glm::vec3 n = glm::normalize(cr);
    const glm::vec3 centre = (a + b + c) / 3.0f;
    const bool front = glm::dot(m.normals[c0], shade.to_eye(centre)) > 0.0f;
    if (m.closed && !translucent && glm::dot(n, shade.to_eye(centre)) <= 0.0f) continue;
    const float w = m.lit ? 1.0f : 0.0f;  // Surface::lit
    const glm::vec3 lit = (shade(a, m.normals[c0], m.colors[c0], w) + shade(b, m.normals[c1], m.colors[c1], w) +
                           shade(c, m.normals[c2], m.colors[c2], w)) / 3.0f;
    glm::vec4 col(lit, m.colors[c0].a);
    if (translucent && !front) col.a *= m.back_alpha;  // the far wall seen through a glass body
    tris.push_back({{id[c0], id[c1], id[c2]}, col, n});
  }
  std::vector<std::uint32_t> parent(tris.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::unordered_map<std::uint64_t, std::uint32_t> edge_owner;
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b); };
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = edge_owner.emplace(key(tris[t].idx[k], tris[t].idx[(k + 1) % 3]), t);
      if (fresh) continue;
      const Tri& o = tris[it->second];
      const glm::vec3 p = pos[tris[t].idx[0]];
      const float off = std::abs(glm::dot(o.normal, p - pos[o.idx[0]]));
      if (color_key(o.color) == color_key(tris[t].color) && glm::dot(o.normal, tris[t].normal) > 0.99999f &&
          off < 1e-5f * (1.0f + glm::length(p)))
        parent[find(parent, t)] = find(parent, it->second);
    }
  std::map<std::uint32_t, std::vector<std::uint32_t>> groups;  // ordered: the output is deterministic
  for (std::uint32_t t = 0; t < tris.size(); ++t) groups[find(parent, t)].push_back(t);
  auto emit = [&](std::vector<glm::vec3> pts, glm::vec4 color) {
    out.polygons.push_back(Polygon{std::move(pts), color, next_group++, color.a >= 1.0f ? seam_px : 0.0f});
  };
  for (const auto& group : groups) {
    const std::vector<std::uint32_t>& members = group.second;  // a named reference: clang 14 cannot capture bindings
    auto one_by_one = [&] {
      for (std::uint32_t t : members) emit({pos[tris[t].idx[0]], pos[tris[t].idx[1]], pos[tris[t].idx[2]]}, tris[t].color);
    };
    if (members.size() == 1) {
      one_by_one();
      continue;
    }
    // Boundary: directed edges whose reverse is not in the group; one loop → one polygon.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::uint32_t t : members)
      for (int k = 0; k < 3; ++k) ++directed[{tris[t].idx[k], tris[t].idx[(k + 1) % 3]}];
    std::unordered_map<std::uint32_t, std::uint32_t> next;
    bool simple = true;
    for (const auto& [e, count] : directed) {
      if (directed.count({e.second, e.first})) continue;
      if (count != 1 || !next.emplace(e.first, e.second).second) simple = false;
    }
    if (!simple || next.empty()) {
      one_by_one();
      continue;
    }
    std::vector<glm::vec3> loop;
    std::uint32_t v = next.begin()->first;
    const std::uint32_t start = v;
    do {
      loop.push_back(pos[v]);
      auto it = next.find(v);
      if (it == next.end()) break;
      v = it->second;
    } while (v != start && loop.size() <= next.size());
    if (loop.size() != next.size() || v != start) {
      one_by_one();  // several loops (a hole, or two pieces touching at a vertex)
      continue;
    }
    emit(std::move(loop), tris[members[0]].color);
  }
}

/// Unit vector ⟂ `d` and ⟂ the line of sight at `at`: the direction a cone's or a head's
/// outline spreads in the picture.
glm::vec3 across(const Shader& shade, glm::vec3 at, glm::vec3 d) {
  glm::vec3 w = glm::cross(d, shade.to_eye(at));
  if (glm::length(w) < 1e-12f) w = figure::any_perpendicular(d);
  return glm::normalize(w);
}

/// What the primitives become (see from_figure.hpp).
class Adapter {
 public:
  Adapter(const Shader& shade, float seam_px, VectorScene& out) : shade_(shade), seam_(seam_px), out_(out) {}

  void operator()(const figure::Surface& s) {
    const std::size_t first = out_.polygons.size();
    add_surface(s, shade_, seam_, out_, group_);
    for (std::size_t i = first; i < out_.polygons.size(); ++i) out_.polygons[i].occludes_lines = true;
  }

  void operator()(const figure::Polyline& l) {
    if (!l.pen.dash) {
      const std::size_t before = out_.strokes.size();
      stroke(l.points, l.pen, l.closed);
      if (!l.lit && out_.strokes.size() > before) out_.strokes.back().color = l.pen.color;  // Polyline::lit: flat
      // Hidden parts flat in the hidden pen's colour, as the raster backend draws them.
      if (l.hidden && out_.strokes.size() > before) out_.strokes.back().hidden = Stroke::Hidden{l.hidden->color, l.hidden->width.px};
      return;
    }
    // Dashes centred on each segment, both ends dashes of equal length (as Dash says).
    const float on = l.pen.dash->on.world, off = l.pen.dash->off.world, period = on + off;
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      const glm::vec3 a = l.points[i], b = l.points[i + 1];
      const float len = glm::length(b - a);
      if (!(len > 0.0f) || !(on > 0.0f)) continue;
      const glm::vec3 d = (b - a) / len;
      const int count = std::max(1, static_cast<int>(std::floor((len + off) / period)));
      float s = 0.5f * (len - (static_cast<float>(count) * period - off));
      for (int k = 0; k < count; ++k, s += period) {
        const float s0 = std::max(0.0f, s), s1 = std::min(len, s + on);
        out_.strokes.push_back(Stroke{{a + s0 * d, a + s1 * d}, lit_line(l.pen.color, a), l.pen.width.px, false, false, {}});
      }
    }
  }

  void operator()(const figure::Arc& a) {
    const int n = std::max(8, static_cast<int>((a.t1 - a.t0) / 6.2831853f * 128.0f));
    if (!a.head) {
      auto pts = figure::arc_points(a.centre, a.u, a.v, a.radius, a.t0, a.t1, n);
      if (a.closed) pts.pop_back();  // the first point again
      stroke(pts, a.pen, a.closed);
      return;
    }
    const float head = a.head->length.world;
    const float t_head = a.t1 - head / a.radius;
    stroke(figure::arc_points(a.centre, a.u, a.v, a.radius, a.t0, t_head + 0.2f * head / a.radius, n), a.pen, false);
    const glm::vec3 tip = a.centre + a.radius * (std::cos(a.t1) * a.u + std::sin(a.t1) * a.v);
    const glm::vec3 base = a.centre + a.radius * (std::cos(t_head) * a.u + std::sin(t_head) * a.v);
    head_triangle(base, tip, a.head->radius.world, a.pen.color);
  }

  void operator()(const figure::Arrow& a) {
    const float len = glm::length(a.to - a.from);
    if (!(len > 1e-6f)) return;
    const glm::vec3 d = (a.to - a.from) / len;
    const float head = std::min(a.head_length.world, 0.4f * len);  // as the raster backend shortens it
    const float head_r = a.head_radius.world * head / a.head_length.world;
    const glm::vec3 base = a.to - head * d;
    stroke({a.from, base + 0.2f * head * d}, a.pen, false);
    head_triangle(base, a.to, head_r, a.pen.color);
  }

  void operator()(const figure::Dot& d) {
    // A sphere's picture: a disc facing the eye, in the colour its centre is lit with.
    const glm::vec3 e = shade_.to_eye(d.centre);
    const glm::vec3 u = across(shade_, d.centre, figure::any_perpendicular(e)), v = glm::cross(e, u);
    Polygon p;
    constexpr int kSides = 48;
    for (int k = 0; k < kSides; ++k) {
      const float t = 6.2831853f * static_cast<float>(k) / kSides;
      p.points.push_back(d.centre + d.radius.world * (std::cos(t) * u + std::sin(t) * v));
    }
    p.color = glm::vec4(shade_(d.centre, e, d.color, 1.0f), d.color.a);
    p.group = group_++;
    out_.polygons.push_back(std::move(p));
  }

  void operator()(const figure::Disc& d) {
    const glm::vec3 u = figure::any_perpendicular(d.normal), v = glm::cross(d.normal, u);
    Polygon p;
    auto rim = figure::arc_points(d.centre, u, v, d.radius, 0.0f, 6.2831853f, 128);
    rim.pop_back();
    p.points = std::move(rim);
    p.color = glm::vec4(shade_(d.centre, d.normal, d.color, d.lit ? 1.0f : 0.0f), d.color.a);
    p.group = group_++;
    out_.polygons.push_back(std::move(p));
  }

 private:
  /// A tube's colour as a stroke: the tube lit where it faces the eye.
  glm::vec4 lit_line(glm::vec4 c, glm::vec3 at) const { return glm::vec4(shade_(at, shade_.to_eye(at), c, 1.0f), c.a); }

  void stroke(std::vector<glm::vec3> pts, const figure::Pen& pen, bool closed) {
    if (pts.size() < 2) return;
    out_.strokes.push_back(Stroke{std::move(pts), lit_line(pen.color, glm::vec3(0.0f)), pen.width.px, closed, true, {}});
  }

  /// A cone's picture: the triangle from the tip to the base's diameter across the view.
  void head_triangle(glm::vec3 base, glm::vec3 tip, float radius, glm::vec4 color) {
    const glm::vec3 w = across(shade_, base, glm::normalize(tip - base));
    Polygon p;
    p.points = {base - radius * w, tip, base + radius * w};
    p.color = lit_line(color, base);
    p.group = group_++;
    out_.polygons.push_back(std::move(p));
  }

  const Shader& shade_;
  float seam_;
  VectorScene& out_;
  std::uint32_t group_ = 0;
};

/// The figure's labels as laid out for every backend (rotviz/render/figure/label_layout.hpp).
void add_labels(const figure::Figure& fig, VectorScene& out) {
  if (fig.labels.empty()) return;
  const figure::LabelFont& font = figure::LabelFont::find(fig.label_typeface);
  const figure::FigureLabels laid = figure::lay_out_labels(fig);
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {
    const figure::LaidOutLabel& l = laid.labels[i];
    if (!l.drawn) continue;  // hidden behind a body, or no room: left out, as in the PNG
    Label t;
    t.text = fig.labels[i].text;
    t.origin = l.baseline;
    t.size_px = l.size_px;
    t.color = l.ink;
    t.halo_px = l.halo_px;
    t.halo_color = l.halo;
    t.box_min = l.box.min;
    t.box_max = l.box.max;
    t.element = fig.labels[i].element;
    for (const figure::LabelGlyphRun& r : l.runs) {
      TextPiece p;
      p.text = r.text;
      p.source = r.source;
      p.file = r.file;
      p.family = font.family();
      p.italic = r.face != figure::LabelFace::upright;
      p.bold = r.face == figure::LabelFace::bold_italic;
      p.size_px = r.size_px;
      p.origin = r.origin;
      t.pieces.push_back(std::move(p));
    }
    if (l.leader)  // thin, neutral, no halo: it crosses no line
      t.strokes.push_back({l.leader->a, l.leader->b, l.leader->width_px, 0.0f, true, l.leader_color});
    for (const figure::LabelLine& m : l.marks) t.strokes.push_back({m.a, m.b, m.width_px});
    out.labels.push_back(std::move(t));
  }
}

}  // namespace

VectorScene vector_scene(const figure::Figure& fig) {
  VectorScene out;
  out.camera = fig.camera;
  out.background = fig.palette.background;
  out.transparent_background = fig.transparent_background;
  const Shader shade{fig.camera, figure::light_direction(fig.camera)};
  // Half a pixel of same-colour outline closes the seams between a lit surface's facets of
  // different colours; it grows a face by a quarter pixel, which only faces painted after it cover.
  Adapter adapter(shade, 0.5f * static_cast<float>(fig.supersample), out);
  for (const figure::Primitive& p : fig.primitives) {
    const std::size_t polygons = out.polygons.size(), strokes = out.strokes.size();
    std::visit(adapter, p);
    for (std::size_t i = polygons; i < out.polygons.size(); ++i) out.polygons[i].element = figure::element_of(p);
    for (std::size_t i = strokes; i < out.strokes.size(); ++i) out.strokes[i].element = figure::element_of(p);
  }
  add_labels(fig, out);
  return out;
}

}  // namespace rotviz::render::vector
