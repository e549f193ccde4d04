// SPDX-License-Identifier: MIT
// Figure → VectorScene (from_figure.hpp).
#include "rotviz/render/vector/from_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "rotviz/render/figure/labels.hpp"
#include "rotviz/render/vector/cairo_writer.hpp"

namespace rotviz::render::vector {
namespace {

// The raster backend's shading (rotviz/render/gl/renderer.cpp): the light fixed relative to
// the camera, s = 0.35 + 0.65 max(0, n·l) plus a faint highlight.
constexpr float kAmbient = 0.35f, kDiffuse = 0.65f, kSpecular = 0.10f;
constexpr float kBackFaceAlpha = 0.4f;  // translucent_in_draw_order's far-wall alpha
// The overlay's sizes (rotviz/render/gl/overlay.cpp), for the label layout to match.
constexpr float kPanelFontPx = 15.0f, kLabelMarginPx = 4.0f;

glm::vec3 light_for(const Camera& cam) {
  const glm::vec3 l = glm::normalize(glm::vec3(0.8f, -0.3f, 0.6f));
  const glm::vec3 e = view_direction(20.0, 15.0);
  const glm::vec3 r = glm::normalize(glm::cross(glm::vec3(0, 0, 1), e));
  const glm::vec3 u = glm::cross(e, r);
  const glm::vec3 in_camera(glm::dot(l, r), glm::dot(l, u), glm::dot(l, e));
  return glm::normalize(in_camera.x * cam.right + in_camera.y * cam.up + in_camera.z * cam.to_eye);
}

struct Shader {
  const Camera& cam;
  glm::vec3 light;
  glm::vec3 to_eye(glm::vec3 p) const { return cam.perspective ? glm::normalize(cam.eye - p) : cam.to_eye; }
  glm::vec3 operator()(const Vertex& v) const {
    const glm::vec3 e = to_eye(v.position);
    glm::vec3 n = glm::normalize(v.normal);
    if (glm::dot(n, e) < 0.0f) n = -n;
    const float lambert = std::max(glm::dot(n, light), 0.0f);
    const float x = std::max(glm::dot(n, glm::normalize(light + e)), 0.0f);
    const float spec = kSpecular * std::pow(x, 48.0f);
    const glm::vec3 c(v.color);
    const glm::vec3 lit = c * (kAmbient + kDiffuse * lambert) + glm::vec3(spec);
    return glm::clamp(glm::mix(c, lit, v.lit), 0.0f, 1.0f);
  }
};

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

/// Union-find over triangles.
std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

enum class Faces { cull_back, all, translucent };

/// The mesh's triangles as lit polygons, coplanar same-colour neighbours merged into one
/// polygon where their union is bounded by one loop.
void add_mesh(const TriangleMesh& m, Faces faces, const Shader& shade, float seam_px, VectorScene& out,
              std::uint32_t& next_group) {
  std::vector<glm::vec3> lit(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) lit[i] = shade(m.vertices[i]);
  std::vector<Tri> tris;
  tris.reserve(m.triangle_count());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> idx{m.indices[t], m.indices[t + 1], m.indices[t + 2]};
    const glm::vec3 a = m.vertices[idx[0]].position, b = m.vertices[idx[1]].position, c = m.vertices[idx[2]].position;
    const glm::vec3 cr = glm::cross(b - a, c - a);
    if (!(glm::length(cr) > 0.0f)) continue;
    const glm::vec3 n = glm::normalize(cr);
    const glm::vec3 centre = (a + b + c) / 3.0f;
    if (faces == Faces::cull_back && glm::dot(n, shade.to_eye(centre)) <= 0.0f) continue;
    glm::vec4 col((lit[idx[0]] + lit[idx[1]] + lit[idx[2]]) / 3.0f, m.vertices[idx[0]].color.a);
    if (faces == Faces::translucent && glm::dot(m.vertices[idx[0]].normal, shade.to_eye(centre)) <= 0.0f)
      col.a *= kBackFaceAlpha;
    tris.push_back({idx, col, n});
  }
  // Neighbours across an edge (by vertex index), same colour, same plane.
  std::vector<std::uint32_t> parent(tris.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::unordered_map<std::uint64_t, std::uint32_t> edge_owner;
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b); };
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t e = key(tris[t].idx[k], tris[t].idx[(k + 1) % 3]);
      auto [it, fresh] = edge_owner.emplace(e, t);
      if (fresh) continue;
      const Tri& o = tris[it->second];
      const glm::vec3 p = m.vertices[tris[t].idx[0]].position;
      const float off = std::abs(glm::dot(o.normal, p - m.vertices[o.idx[0]].position));
      if (color_key(o.color) == color_key(tris[t].color) && glm::dot(o.normal, tris[t].normal) > 0.99999f &&
          off < 1e-5f * (1.0f + glm::length(p)))
        parent[find(parent, t)] = find(parent, it->second);
    }
  std::map<std::uint32_t, std::vector<std::uint32_t>> groups;  // ordered: the output is deterministic
  for (std::uint32_t t = 0; t < tris.size(); ++t) groups[find(parent, t)].push_back(t);
  auto emit = [&](const std::vector<glm::vec3>& pts, glm::vec4 color) {
    Polygon p;
    p.points = pts;
    p.color = color;
    p.group = next_group++;
    p.seam_px = color.a >= 1.0f ? seam_px : 0.0f;
    out.polygons.push_back(std::move(p));
  };
  for (const auto& [root, members] : groups) {
    const glm::vec4 color = tris[members[0]].color;
    auto one_by_one = [&] {
      for (std::uint32_t t : members)
        emit({m.vertices[tris[t].idx[0]].position, m.vertices[tris[t].idx[1]].position,
              m.vertices[tris[t].idx[2]].position},
             tris[t].color);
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
      loop.push_back(m.vertices[v].position);
      auto it = next.find(v);
      if (it == next.end()) break;
      v = it->second;
    } while (v != start && loop.size() <= next.size());
    if (loop.size() != next.size() || v != start) {
      one_by_one();  // several loops (a hole, or two pieces touching at a vertex)
      continue;
    }
    emit(loop, color);
  }
}

void add_labels(const Figure& fig, VectorScene& out) {
  if (fig.labels.empty()) return;
  const float line_px = std::max(6.0f, std::round(fig.label_font_px));
  const LabelFontMetrics metrics = label_font_metrics(line_px);
  const float halo = std::max(1.0f, std::round(line_px * 0.08f));
  const float s = std::max(6.0f, std::round(kPanelFontPx * fig.overlay_scale)) / kPanelFontPx;
  std::vector<LabelRequest> requests;
  for (const LabelAnchor& l : fig.labels) {
    const glm::vec3 p = fig.camera.to_pixel(l.world);
    LabelRequest r;
    r.anchor = glm::vec2(p.x, p.y);
    r.away = screen_direction(fig.camera, l.world, l.away);
    r.size = glm::vec2(std::ceil(label_text_width(l.text, metrics.em_px)) + 2 * halo, std::ceil(line_px) + 2 * halo);
    r.priority = label_priority(l.id);
    requests.push_back(r);
  }
  std::vector<Rect> obstacles;
  if (fig.panel_reserve) obstacles.push_back(Rect{fig.panel_reserve->min, fig.panel_reserve->max});
  LabelLayout layout;
  const float inset = std::round(kLabelMarginPx * s);
  const float W = static_cast<float>(fig.camera.width), H = static_cast<float>(fig.camera.height);
  layout.bounds = Rect{{inset, inset}, {W - inset, H - inset}};
  layout.gap_px = std::round(0.25f * line_px);
  layout.spacing_px = std::round(0.1f * line_px);
  const auto placed = place_labels(requests, obstacles, layout);
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {
    const LabelAnchor& l = fig.labels[i];
    const Rect& box = placed[i].box;
    Label t;
    t.text = l.text;
    t.origin = glm::vec2(std::round(box.min.x + halo), std::round(box.min.y + halo) + metrics.ascent_px);
    t.size_px = metrics.em_px;
    t.color = glm::vec4(l.color, l.alpha);
    t.halo_px = halo;
    t.halo_color = glm::vec4(fig.palette.background, 0.92f * l.alpha * l.alpha);
    t.box_min = box.min;
    t.box_max = box.max;
    out.labels.push_back(std::move(t));
  }
}

}  // namespace

VectorScene vector_scene(const Figure& fig) {
  VectorScene out;
  out.camera = fig.camera;
  out.background = fig.palette.background;
  out.transparent_background = fig.transparent_background;
  const Shader shade{fig.camera, light_for(fig.camera)};
  // Half a pixel of same-colour outline closes the seams between a lit tube's facets; it grows a
  // face by a quarter pixel, which only faces painted after it cover.
  const float seam = 0.5f * static_cast<float>(fig.supersample);
  std::uint32_t group = 0;
  add_mesh(fig.opaque, Faces::cull_back, shade, seam, out, group);
  add_mesh(fig.opaque_two_sided, Faces::all, shade, seam, out, group);
  add_mesh(fig.translucent, Faces::translucent, shade, 0.0f, out, group);
  add_mesh(fig.plane_disc, Faces::all, shade, 0.0f, out, group);
  add_labels(fig, out);
  return out;
}

}  // namespace rotviz::render::vector
