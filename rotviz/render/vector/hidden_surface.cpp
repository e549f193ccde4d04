// SPDX-License-Identifier: MIT
// BSP hidden-surface removal in window space (see hidden_surface.hpp).
#include "rotviz/render/vector/hidden_surface.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "rotviz/render/figure/bsp.hpp"

namespace rotviz::render::vector {
namespace {

using glm::dvec3;
using namespace rotviz::render::bsp;

/// World → window space, z scaled so that depth differences are of the size of pixels (the
/// splitting tolerance is one for all three axes).
struct Projector {
  const Camera& cam;
  double z_scale;
  dvec3 operator()(glm::vec3 w) const {
    const glm::vec3 p = cam.to_pixel(w);
    return {p.x, p.y, static_cast<double>(p.z) * z_scale};
  }
};

/// A stroke's straight pieces, dashes cut out in world space.
void stroke_pieces(const Stroke& s, std::uint32_t source, const Projector& project, std::vector<Seg>& out) {
  std::vector<glm::vec3> pts = s.points;
  if (s.closed && pts.size() > 2) pts.push_back(pts.front());
  const bool dashed = !s.dash_world.empty();
  double pattern = 0;
  for (float d : s.dash_world) pattern += d;
  if (dashed && !(pattern > 0)) return;
  double along = 0;  // arc length at the start of the current segment
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const glm::vec3 a = pts[i], b = pts[i + 1];
    const double len = glm::length(b - a);
    if (!(len > 0)) continue;
    if (!dashed) {
      out.push_back({project(a), project(b), source, s.round_caps, s.round_caps});
      continue;
    }
    // Walk the dash pattern over [along, along + len].
    double t = 0;
    while (t < len) {
      double phase = std::fmod(along + t, pattern);
      std::size_t k = 0;
      double acc = 0;
      while (k < s.dash_world.size() && acc + s.dash_world[k] <= phase) acc += s.dash_world[k++];
      if (k == s.dash_world.size()) k = 0, acc = 0;
      const double end = std::min(len, t + (acc + s.dash_world[k] - phase));
      if (k % 2 == 0 && end > t) {
        const glm::vec3 p = a + static_cast<float>(t / len) * (b - a), q = a + static_cast<float>(end / len) * (b - a);
        out.push_back({project(p), project(q), source, false, false});
      }
      t = std::max(end, t + 1e-9 * len);
    }
    along += len;
  }
}


/// The hidden-line convention (Polyline::hidden) in window space: each piece of a stroke with a
/// hidden pen is cut where it crosses the outline of a body's face (occludes_lines); a part
/// whose middle lies behind such a face by more than `tol` (the stroke's own width in depth: an
/// edge lying on its face is not behind it) is marked hidden and moved onto the nearest face
/// in front of it, so that the BSP paints it right after that face — over it, under anything
/// in front of it — as the raster backend draws it just in front of the surface.
struct Occluder {
  std::vector<glm::dvec2> ring;
  glm::dvec2 lo, hi;
  Plane plane;
  double z_at(glm::dvec2 p) const { return (plane.d - plane.n.x * p.x - plane.n.y * p.y) / plane.n.z; }
  bool contains(glm::dvec2 p) const {  // crossing number
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
          p.x < ring[j].x + (p.y - ring[j].y) * (ring[i].x - ring[j].x) / (ring[i].y - ring[j].y))
        in = !in;
    return in;
  }
};

void mark_hidden(const VectorScene& scene, const std::vector<Poly>& polys, const Projector& project,
                 std::vector<Seg>& segs) {
  std::vector<Occluder> occ;
  for (const Poly& p : polys) {
    if (!scene.polygons[p.source].occludes_lines) continue;
    Occluder o;
    o.plane = plane_of(p);
    if (std::abs(o.plane.n.z) < 1e-9) continue;  // edge-on: hides nothing
    o.lo = o.hi = glm::dvec2(p.p[0]);
    for (const dvec3& q : p.p) {
      o.ring.emplace_back(q.x, q.y);
      o.lo = glm::min(o.lo, glm::dvec2(q));
      o.hi = glm::max(o.hi, glm::dvec2(q));
    }
    occ.push_back(std::move(o));
  }
  if (occ.empty()) return;
  const Camera& cam = scene.camera;
  const double depth_per_px =
      std::abs(project(cam.target + cam.world_per_pixel * cam.to_eye).z - project(cam.target).z);
  std::vector<Seg> out;
  out.reserve(segs.size());
  for (const Seg& g : segs) {
    const Stroke& st = scene.strokes[g.source];
    if (!st.hidden) {
      out.push_back(g);
      continue;
    }
    const double tol = 2.0 * st.width_px * depth_per_px;
    const glm::dvec2 a(g.a), b(g.b), d = b - a;
    const glm::dvec2 lo = glm::min(a, b), hi = glm::max(a, b);
    std::vector<double> cuts{0.0, 1.0};
    for (const Occluder& o : occ) {
      if (o.hi.x < lo.x || o.lo.x > hi.x || o.hi.y < lo.y || o.lo.y > hi.y) continue;
      for (std::size_t i = 0, j = o.ring.size() - 1; i < o.ring.size(); j = i++) {
        const glm::dvec2 p = o.ring[j], e = o.ring[i] - p;
        const double den = d.x * e.y - d.y * e.x;
        if (std::abs(den) < 1e-12) continue;
        const double t = ((p.x - a.x) * e.y - (p.y - a.y) * e.x) / den;
        const double u = ((p.x - a.x) * d.y - (p.y - a.y) * d.x) / den;
        if (t > 0 && t < 1 && u >= 0 && u <= 1) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double t0 = cuts[k], t1 = cuts[k + 1];
      if (t1 - t0 < 1e-9) continue;
      const dvec3 p0 = g.a + t0 * (g.b - g.a), p1 = g.a + t1 * (g.b - g.a), m = 0.5 * (p0 + p1);
      const Occluder* front = nullptr;
      double front_z = 0;
      for (const Occluder& o : occ) {
        const glm::dvec2 mm(m);
        if (mm.x < o.lo.x || mm.x > o.hi.x || mm.y < o.lo.y || mm.y > o.hi.y || !o.contains(mm)) continue;
        const double z = o.z_at(mm);
        if (z < m.z - tol && (!front || z < front_z)) front = &o, front_z = z;
      }
      Seg piece{p0, p1, g.source, k == 0 && g.round_a, k + 2 == cuts.size() && g.round_b, false};
      if (front) {
        piece.hidden = true;
        piece.a.z = front->z_at(glm::dvec2(p0));
        piece.b.z = front->z_at(glm::dvec2(p1));
      }
      // Neighbours of the same kind join again (fewer pieces, no butt ends between them).
      if (!out.empty() && out.back().source == g.source && out.back().hidden == piece.hidden &&
          out.back().b == piece.a && k > 0) {
        out.back().b = piece.b;
        out.back().round_b = piece.round_b;
      } else {
        out.push_back(piece);
      }
    }
  }
  segs = std::move(out);
}

}  // namespace

DrawList hidden_surface_removal(const VectorScene& scene, HsrStats* stats) {
  const Camera& cam = scene.camera;
  DrawList out;
  out.width = cam.width;
  out.height = cam.height;
  out.background = scene.background;
  out.transparent_background = scene.transparent_background;
  out.labels = scene.labels;
  const double size = std::max(cam.width, cam.height);
  const Projector project{cam, 4.0 * size};
  const double eps = 2e-5 * size;

  std::vector<Poly> polys;
  polys.reserve(scene.polygons.size());
  for (std::uint32_t i = 0; i < scene.polygons.size(); ++i) {
    Poly p{{}, i};
    for (const glm::vec3& w : scene.polygons[i].points) p.p.push_back(project(w));
    if (p.p.size() >= 3 && glm::length(newell(p.p)) > eps * eps) polys.push_back(std::move(p));
  }
  std::vector<Seg> segs;
  for (std::uint32_t i = 0; i < scene.strokes.size(); ++i) stroke_pieces(scene.strokes[i], i, project, segs);
  mark_hidden(scene, polys, project, segs);
  if (stats) {
    stats->polygons_in = polys.size();
    stats->lines_in = segs.size();
  }

  const Bsp bsp(eps, std::move(polys), std::move(segs));
  std::size_t fragments = 0, lines = 0;
  bsp.paint(
      [&](const Poly& p) {
        ++fragments;
        const Polygon& src = scene.polygons[p.source];
        std::vector<glm::dvec2> ring;
        ring.reserve(p.p.size());
        for (const dvec3& q : p.p) ring.emplace_back(q.x, q.y);
        // Consecutive fragments of one surface in one colour: one path, no seam between them.
        if (!out.items.empty())
          if (auto* last = std::get_if<Fill>(&out.items.back());
              last && last->group == src.group && last->color == src.color && last->seam_px == src.seam_px) {
            last->rings.push_back(std::move(ring));
            return;
          }
        out.items.emplace_back(Fill{{std::move(ring)}, src.color, src.seam_px, src.group});
      },
      [&](const Seg& g) {
        ++lines;
        const Stroke& src = scene.strokes[g.source];
        if (g.hidden)
          out.items.emplace_back(
              Line{{g.a.x, g.a.y}, {g.b.x, g.b.y}, src.hidden->color, src.hidden->width_px, g.round_a, g.round_b});
        else
          out.items.emplace_back(Line{{g.a.x, g.a.y}, {g.b.x, g.b.y}, src.color, src.width_px, g.round_a, g.round_b});
      });
  if (stats) {
    stats->fragments_out = fragments;
    stats->lines_out = lines;
  }
  return out;
}

}  // namespace rotviz::render::vector
