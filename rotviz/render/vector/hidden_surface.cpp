// SPDX-License-Identifier: MIT
// BSP hidden-surface removal in window space (see hidden_surface.hpp).
#include "rotviz/render/vector/hidden_surface.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "rotviz/render/figure/bsp.hpp"
#include "rotviz/render/figure/hidden_lines.hpp"
#include "rotviz/render/vector/fill_outline.hpp"

namespace rotviz::render::vector {
namespace {

using glm::dvec3;
using namespace rotviz::render::figure::bsp;

/// World → window space, z scaled so that depth differences are of the size of pixels (the
/// splitting tolerance is one for all three axes).
struct Projector {
  const figure::Camera& cam;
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


/// The hidden-line convention (Polyline::hidden) in window space, by the rule the raster
/// backend applies too (rotviz/render/figure/hidden_lines.hpp): each piece of a stroke with a
/// hidden pen is cut where it crosses the outline of a body's face (occludes_lines) or passes
/// through it; a part whose middle lies behind such a face by more than `tol` (the stroke's own
/// width in depth: an edge lying on its face is not behind it) is marked hidden and moved onto
/// the nearest face in front of it, so that the BSP paints it right after that face — over it,
/// under anything in front of it — as the raster backend draws it just in front of the surface.
void mark_hidden(const VectorScene& scene, const std::vector<Poly>& polys, const Projector& project,
                 std::vector<Seg>& segs) {
  std::vector<figure::LineOccluder> occ;
  for (const Poly& p : polys)
    if (scene.polygons[p.source].occludes_lines)
      if (std::optional<figure::LineOccluder> o = figure::line_occluder(p.p)) occ.push_back(std::move(*o));
  if (occ.empty()) return;
  const figure::Camera& cam = scene.camera;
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
    const std::vector<figure::LineSpan> spans = figure::split_hidden_line(g.a, g.b, occ, tol);
    for (std::size_t k = 0; k < spans.size(); ++k) {
      const figure::LineSpan& span = spans[k];
      const dvec3 p0 = g.a + span.t0 * (g.b - g.a), p1 = g.a + span.t1 * (g.b - g.a);
      Seg piece{p0, p1, g.source, k == 0 && g.round_a, k + 1 == spans.size() && g.round_b, false};
      if (span.front >= 0) {
        const figure::LineOccluder& front = occ[static_cast<std::size_t>(span.front)];
        piece.hidden = true;
        piece.a.z = front.z_at(glm::dvec2(p0));
        piece.b.z = front.z_at(glm::dvec2(p1));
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

/// What an item covers in the picture, for the reordering below: convex pieces (a fill's rings'
/// hulls, a line's rectangle with its ends) and their bounding box.
struct Footprint {
  std::vector<std::vector<glm::dvec2>> hulls;
  glm::dvec2 lo{0}, hi{0};
};

std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> p) {  // Andrew's monotone chain
  std::sort(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<glm::dvec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

Footprint footprint(const DrawItem& item) {
  Footprint f;
  if (const Fill* fill = std::get_if<Fill>(&item)) {
    const double grow = 0.5 * fill->seam_px;  // the hairline outline reaches that far out
    for (const auto& ring : fill->rings) {
      std::vector<glm::dvec2> h = convex_hull(ring);
      if (grow > 0) {  // the hull's corners pushed out along both diagonals: a conservative cover
        std::vector<glm::dvec2> g;
        for (glm::dvec2 q : h)
          for (glm::dvec2 d : {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)}) g.push_back(q + grow * d);
        h = convex_hull(std::move(g));
      }
      f.hulls.push_back(std::move(h));
    }
  } else {
    const Line& l = std::get<Line>(item);
    const double r = 0.5 * l.width_px;
    glm::dvec2 d = l.b - l.a;
    const double len = glm::length(d);
    d = len > 0 ? d / len : glm::dvec2(1, 0);
    const glm::dvec2 n(-d.y, d.x), a = l.a - r * d, b = l.b + r * d;  // round or butt: ends covered either way
    f.hulls.push_back({a - r * n, b - r * n, b + r * n, a + r * n});
  }
  f.lo = glm::dvec2(1e300);
  f.hi = glm::dvec2(-1e300);
  for (const auto& h : f.hulls)
    for (glm::dvec2 q : h) f.lo = glm::min(f.lo, q), f.hi = glm::max(f.hi, q);
  return f;
}

/// Whether two convex polygons share interior (separating axes; sharing an edge is not overlap).
bool convex_overlap(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b) {
  if (a.size() < 3 || b.size() < 3) return false;
  for (const auto* poly : {&a, &b})
    for (std::size_t i = 0, j = poly->size() - 1; i < poly->size(); j = i++) {
      const glm::dvec2 e = (*poly)[i] - (*poly)[j], n(-e.y, e.x);
      const double len = glm::length(n);
      if (!(len > 0)) continue;
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (glm::dvec2 q : a) amin = std::min(amin, glm::dot(q, n)), amax = std::max(amax, glm::dot(q, n));
      for (glm::dvec2 q : b) bmin = std::min(bmin, glm::dot(q, n)), bmax = std::max(bmax, glm::dot(q, n));
      const double tol = 1e-6 * len;  // 1e-6 px
      if (amax <= bmin + tol || bmax <= amin + tol) return false;
    }
  return true;
}

bool overlap(const Footprint& x, const Footprint& y) {
  if (x.hi.x <= y.lo.x || y.hi.x <= x.lo.x || x.hi.y <= y.lo.y || y.hi.y <= x.lo.y) return false;
  for (const auto& a : x.hulls)
    for (const auto& b : y.hulls)
      if (convex_overlap(a, b)) return true;
  return false;
}


using Ring = std::vector<glm::dvec2>;

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

/// The part of `ring` on one side of the line through a and b: `sign` · cross(b − a, p − a) ≥ 0
/// (Sutherland–Hodgman, one edge).
Ring clip(const Ring& ring, glm::dvec2 a, glm::dvec2 b, double sign) {
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const glm::dvec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    const double dp = sign * cross(b - a, p - a), dq = sign * cross(b - a, q - a);
    if (dp >= 0) out.push_back(p);
    if ((dp >= 0) != (dq >= 0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  return out;
}

bool has_area(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) a += cross(r[i], r[(i + 1) % r.size()]);
  return std::abs(a) > 1e-4;  // twice the area, px²: slivers of rounding are dropped
}

/// `ring` cut by the convex `hull` (counter-clockwise as convex_hull makes it): the part inside
/// goes to `inside`, the parts outside (one per edge, each convex where the ring is) to `outside`.
void cut(const Ring& ring, const Ring& hull, std::vector<Ring>& inside, std::vector<Ring>& outside) {
  Ring rest = ring;
  for (std::size_t i = 0; i < hull.size() && rest.size() >= 3; ++i) {
    const glm::dvec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    if (Ring out = clip(rest, a, b, -1.0); out.size() >= 3 && has_area(out)) outside.push_back(std::move(out));
    rest = clip(rest, a, b, 1.0);
  }
  if (rest.size() >= 3 && has_area(rest)) inside.push_back(std::move(rest));
}

std::pair<glm::dvec2, glm::dvec2> bounds(const Ring& r) {
  glm::dvec2 lo(1e300), hi(-1e300);
  for (glm::dvec2 q : r) lo = glm::min(lo, q), hi = glm::max(hi, q);
  return {lo, hi};
}

double area(const Ring& r) {
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) a += cross(r[i], r[(i + 1) % r.size()]);
  return 0.5 * std::abs(a);
}

/// Leaves out what nothing shows: a fill's ring, or a line, that the opaque items painted after
/// it cover entirely (D's pieces behind an opaque body, the slivers of a box's sides seen edge
/// on under their edges' strokes). What is tested is the item's footprint (a fill's hairline,
/// a line's ends included); what covers, an opaque fill's convex ring or an opaque line's
/// rectangle between its ends. The picture is unchanged; a writer has less to write. A line's
/// butt end that they cover is marked (Line::covered_a/b).
void drop_hidden(std::vector<DrawItem>& items) {
  struct Cover {
    Ring hull;
    glm::dvec2 lo, hi;
  };
  std::vector<Cover> covers;  // of the items after the current one
  auto covered = [&](const Ring& hull) {
    const auto [lo, hi] = bounds(hull);
    std::vector<Ring> rest{hull};
    std::vector<std::pair<glm::dvec2, glm::dvec2>> rest_bounds{{lo, hi}};
    for (const Cover& c : covers) {
      if (c.hi.x <= lo.x || hi.x <= c.lo.x || c.hi.y <= lo.y || hi.y <= c.lo.y) continue;
      std::vector<Ring> inside, outside;
      std::vector<std::pair<glm::dvec2, glm::dvec2>> outside_bounds;
      for (std::size_t k = 0; k < rest.size(); ++k) {
        const auto [rlo, rhi] = rest_bounds[k];
        if (c.hi.x <= rlo.x || rhi.x <= c.lo.x || c.hi.y <= rlo.y || rhi.y <= c.lo.y) {
          outside.push_back(std::move(rest[k]));
          outside_bounds.push_back(rest_bounds[k]);
          continue;
        }
        const std::size_t before = outside.size();
        cut(rest[k], c.hull, inside, outside);
        for (std::size_t m = before; m < outside.size(); ++m) outside_bounds.push_back(bounds(outside[m]));
      }
      rest = std::move(outside);
      rest_bounds = std::move(outside_bounds);
      if (rest.empty()) return true;
      if (rest.size() > 32) return false;  // shattered by many partial covers: kept, as it may show
    }
    double left = 0;
    for (const Ring& r : rest) left += area(r);
    return left < 1e-3;  // px²: what rounding leaves along shared edges
  };
  auto add_cover = [&](Ring hull) {
    if (hull.size() < 3 || !has_area(hull)) return;
    const auto [lo, hi] = bounds(hull);
    covers.push_back({std::move(hull), lo, hi});
  };
  std::vector<bool> hidden(items.size(), false);
  for (std::size_t i = items.size(); i-- > 0;) {
    if (Fill* fill = std::get_if<Fill>(&items[i])) {
      const Footprint print = footprint(items[i]);
      std::vector<Ring> keep;
      for (std::size_t k = 0; k < fill->rings.size(); ++k)
        if (!covered(print.hulls[k])) keep.push_back(std::move(fill->rings[k]));
      fill->rings = std::move(keep);
      hidden[i] = fill->rings.empty();
      if (fill->color.a >= 1.0f)
        for (const Ring& r : fill->rings)
          if (Ring h = convex_hull(r); std::abs(area(h) - area(r)) <= 1e-6 * area(h)) add_cover(std::move(h));  // convex rings only
      continue;
    }
    Line& line = std::get<Line>(items[i]);
    if (covered(footprint(items[i]).hulls[0])) {
      hidden[i] = true;
      continue;
    }
    const double len = glm::length(line.b - line.a);
    if (line.color.a < 1.0f || !(len > 0)) continue;
    const glm::dvec2 d = (line.b - line.a) / len, n = 0.5 * line.width_px * glm::dvec2(-d.y, d.x);
    add_cover(convex_hull({line.a - n, line.b - n, line.b + n, line.a + n}));
    auto cap_covered = [&](glm::dvec2 end, glm::dvec2 out) {
      Ring octagon;  // about the round cap's disc, a side across the line's end
      const double r = 0.5 * line.width_px / std::cos(M_PI / 8.0);
      for (int k = 0; k < 8; ++k) {
        const double a = M_PI / 8.0 + k * M_PI / 4.0;
        octagon.push_back(end + r * (std::cos(a) * out + std::sin(a) * glm::dvec2(-out.y, out.x)));
      }
      return covered(convex_hull(std::move(octagon)));
    };
    line.covered_a = !line.round_a && cap_covered(line.a, -d);
    line.covered_b = !line.round_b && cap_covered(line.b, d);
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (!hidden[i] && n++ != i) items[n - 1] = std::move(items[i]);
  items.resize(n);
}

/// Whether two fills share a stretch of boundary (edges on one line, overlapping by more than
/// a hundredth of a pixel): pieces of one face on either side of a BSP cut.
bool adjacent(const Fill& a, const Fill& b, const Footprint& pa, const Footprint& pb) {
  constexpr double tol = 1e-6;  // px, as convex_overlap's
  if (pa.hi.x < pb.lo.x - tol || pb.hi.x < pa.lo.x - tol || pa.hi.y < pb.lo.y - tol || pb.hi.y < pa.lo.y - tol) return false;
  for (const Ring& ra : a.rings)
    for (const Ring& rb : b.rings)
      for (std::size_t i = 0; i < ra.size(); ++i) {
        const glm::dvec2 p = ra[i], d = ra[(i + 1) % ra.size()] - p;
        const double len = glm::length(d);
        if (!(len > 1e-2)) continue;
        for (std::size_t k = 0; k < rb.size(); ++k) {
          const glm::dvec2 r = rb[k], s = rb[(k + 1) % rb.size()];
          if (std::abs(cross(d, r - p)) > tol * len * 1e3 || std::abs(cross(d, s - p)) > tol * len * 1e3) continue;
          const double tr = glm::dot(r - p, d) / (len * len), ts = glm::dot(s - p, d) / (len * len);
          const double lo = std::max(0.0, std::min(tr, ts)), hi = std::min(1.0, std::max(tr, ts));
          if ((hi - lo) * len > 1e-2) return true;
        }
      }
  return false;
}

/// Moves what of item j (a later piece of item i's face) can be painted at i: the part that
/// overlaps no item between them. It is cut along the outline of the faces each item it
/// overlaps belongs to (`outline(k)`: every piece of item k's colour), not along k's own: a
/// face's outline is an edge in the picture, a piece's may be a BSP cut of its own (or a flat
/// box's edge between two sides of one colour), and cutting j along it doubled that seam (17
/// levels off in tests/render/gl/translucency_test.cpp's crossing boxes). Whether anything moved.
template <class Outline>
bool move_back(std::vector<DrawItem>& items, std::vector<Footprint>& prints, std::size_t i, std::size_t j,
               const Outline& outline) {
  Fill& fill = std::get<Fill>(items[j]);
  std::vector<Ring> outside = fill.rings, stay;
  for (std::size_t k = i + 1; k < j && !outside.empty(); ++k) {
    if (!overlap(prints[j], prints[k])) continue;
    for (const Ring* h : outline(k, prints[j])) {
      const Ring& hull = *h;
      const auto [hlo, hhi] = bounds(hull);
      std::vector<Ring> next;
      for (Ring& r : outside) {
        const auto [rlo, rhi] = bounds(r);
        if (rlo.x < hhi.x && hlo.x < rhi.x && rlo.y < hhi.y && hlo.y < rhi.y && convex_overlap(convex_hull(r), hull))
          cut(r, hull, stay, next);
        else
          next.push_back(std::move(r));
      }
      outside = std::move(next);
    }
  }
  if (outside.empty()) return false;  // j uncut
  Fill& into = std::get<Fill>(items[i]);
  const Footprint add = footprint(DrawItem(Fill{outside, fill.color, fill.seam_px}));
  for (auto& r : outside) into.rings.push_back(std::move(r));
  prints[i].hulls.insert(prints[i].hulls.end(), add.hulls.begin(), add.hulls.end());
  prints[i].lo = glm::min(prints[i].lo, add.lo);
  prints[i].hi = glm::max(prints[i].hi, add.hi);
  fill.rings = std::move(stay);
  prints[j] = footprint(items[j]);
  return true;
}

/// The pieces of each face merged back where the layering allows. Painting order matters only
/// where items overlap, so a later piece moves back to an earlier piece of its face over every
/// item between that it does not overlap (move_back). Pieces in one path leave no seam (a
/// translucent face's cut, anti-aliased twice, shows as a lighter line); the cuts made here run
/// along the outline of the faces painted between the pieces, an edge in the picture.
/// First every piece moves what it can into its face's first piece (D's pieces around a body
/// all meet there); then what stayed moves into the latest earlier piece it shares a cut with,
/// until nothing moves (two pieces that stayed behind the same item meet each other).
void merge_pieces(std::vector<DrawItem>& items) {
  std::vector<Footprint> prints;
  prints.reserve(items.size());
  for (const DrawItem& item : items) prints.push_back(footprint(item));
  struct Face {
    std::uint32_t group;
    glm::vec4 color;
    float seam_px;
    bool operator<(const Face& o) const {
      return std::tie(group, color.r, color.g, color.b, color.a, seam_px) <
             std::tie(o.group, o.color.r, o.color.g, o.color.b, o.color.a, o.seam_px);
    }
  };
  std::map<Face, std::vector<std::size_t>> faces;  // each face's items, in painting order
  // Faces of one colour (a flat-shaded box's sides): their shared edges show no more than a cut.
  std::map<Face, std::vector<std::size_t>> colours;
  std::vector<const std::vector<std::size_t>*> colour_of(items.size(), nullptr);
  for (std::size_t j = 0; j < items.size(); ++j)
    if (const Fill* fill = std::get_if<Fill>(&items[j])) {
      faces[Face{fill->group, fill->color, fill->seam_px}].push_back(j);
      colours[Face{0, fill->color, fill->seam_px}].push_back(j);
    }
  for (const auto& [colour, members] : colours)
    for (std::size_t k : members) colour_of[k] = &members;
  auto alive = [&](std::size_t k) { return !std::get<Fill>(items[k]).rings.empty(); };
  // What item k hides of a later piece: every fill of its colour (the outline of the faces it
  // is a piece of, not its own cuts), or a line's own footprint.
  std::vector<const Ring*> hulls;
  auto outline = [&](std::size_t k, const Footprint& near) -> const std::vector<const Ring*>& {
    hulls.clear();
    auto add = [&](std::size_t m) {
      if (prints[m].lo.x < near.hi.x && near.lo.x < prints[m].hi.x && prints[m].lo.y < near.hi.y && near.lo.y < prints[m].hi.y)
        for (const Ring& h : prints[m].hulls) hulls.push_back(&h);
    };
    const bool opaque = std::visit([](const auto& x) { return x.color.a >= 1.0f; }, items[k]);
    if (!colour_of[k] || opaque) add(k);
    else for (std::size_t m : *colour_of[k]) add(m);
    return hulls;
  };
  // Face by face (a second round over all faces moved < 2 % more of the crossing boxes' seams
  // and doubled the time).
  for (auto& [face, pieces] : faces) {
    for (std::size_t n = 1; n < pieces.size(); ++n) move_back(items, prints, pieces[0], pieces[n], outline);
    for (bool moved = true; moved;) {  // ends: each move takes area to an earlier item
      moved = false;
      for (std::size_t n = 1; n < pieces.size(); ++n) {
        if (!alive(pieces[n])) continue;
        for (std::size_t m = n; m-- > 0;)
          if (alive(pieces[m]) && adjacent(std::get<Fill>(items[pieces[m]]), std::get<Fill>(items[pieces[n]]),
                                           prints[pieces[m]], prints[pieces[n]])) {
            moved |= move_back(items, prints, pieces[m], pieces[n], outline);
            break;
          }
      }
    }
  }
  // A fill's rings as the loops around them: no edge left inside a face, in fewer points.
  for (DrawItem& item : items)
    if (Fill* fill = std::get_if<Fill>(&item); fill && fill->rings.size() > 1) fill->rings = fill_outline(fill->rings);
  // The pieces that moved away entirely leave no item.
  items.erase(std::remove_if(items.begin(), items.end(),
                             [](const DrawItem& item) {
                               const Fill* f = std::get_if<Fill>(&item);
                               return f && f->rings.empty();
                             }),
              items.end());
}

/// A stroke's pieces back in one run where the layering allows: a piece that starts where an
/// earlier piece of its pen ends moves to just after it when it overlaps no item between, so
/// that a writer can draw the run as one path (TikZ: one \\draw, no butt ends meeting at a cut).
void join_lines(std::vector<DrawItem>& items) {
  std::vector<Footprint> prints;
  prints.reserve(items.size());
  for (const DrawItem& item : items) prints.push_back(footprint(item));
  for (std::size_t j = 1; j < items.size(); ++j) {
    const Line* b = std::get_if<Line>(&items[j]);
    if (!b) continue;
    for (std::size_t i = j; i-- > 0;) {  // back over the items between, up to one it overlaps
      const Line* a = std::get_if<Line>(&items[i]);
      if (a && a->b == b->a && a->color == b->color && a->width_px == b->width_px && a->element == b->element) {
        const auto at = [i, j](auto& v) { std::rotate(v.begin() + static_cast<std::ptrdiff_t>(i + 1),
                                                      v.begin() + static_cast<std::ptrdiff_t>(j),
                                                      v.begin() + static_cast<std::ptrdiff_t>(j + 1)); };
        at(items), at(prints);
        break;
      }
      if (overlap(prints[i], prints[j])) break;
    }
  }
}

}  // namespace

DrawList hidden_surface_removal(const VectorScene& scene, HsrStats* stats) {
  const figure::Camera& cam = scene.camera;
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
        out.items.emplace_back(Fill{{std::move(ring)}, src.color, src.seam_px, src.group, src.element});
      },
      [&](const Seg& g) {
        ++lines;
        const Stroke& src = scene.strokes[g.source];
        if (g.hidden)
          out.items.emplace_back(
              Line{{g.a.x, g.a.y}, {g.b.x, g.b.y}, src.hidden->color, src.hidden->width_px, g.round_a, g.round_b,
                   src.element});
        else
          out.items.emplace_back(Line{{g.a.x, g.a.y}, {g.b.x, g.b.y}, src.color, src.width_px, g.round_a, g.round_b, src.element});
      });
  drop_hidden(out.items);
  merge_pieces(out.items);
  join_lines(out.items);
  if (stats) {
    stats->fragments_out = fragments;
    stats->lines_out = lines;
  }
  return out;
}

}  // namespace rotviz::render::vector
