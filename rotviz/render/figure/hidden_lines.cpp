// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/hidden_lines.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz::render::figure {

namespace {
/// Pixels: the shortest part a line is cut into.
constexpr double kMinSpanPx = 1.0;

/// Seen both, or hidden behind one plane (a face's triangles: no cut along their diagonal).
bool same_side(std::span<const LineOccluder> occ, int i, int j) {
  if (i < 0 || j < 0) return i == j;
  const LineOccluder &a = occ[static_cast<std::size_t>(i)], &b = occ[static_cast<std::size_t>(j)];
  return glm::length(a.n - b.n) < 1e-9 && std::abs(a.d - b.d) < 1e-9 * (1.0 + std::abs(a.d));
}
}  // namespace

bool LineOccluder::contains(glm::dvec2 p) const {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
        p.x < ring[j].x + (p.y - ring[j].y) * (ring[i].x - ring[j].x) / (ring[i].y - ring[j].y))
      in = !in;
  return in;
}

std::optional<LineOccluder> line_occluder(std::span<const glm::dvec3> window_polygon) {
  if (window_polygon.size() < 3) return std::nullopt;
  glm::dvec3 n(0.0), c(0.0);  // Newell's normal: any planar polygon
  for (std::size_t i = 0; i < window_polygon.size(); ++i) {
    const glm::dvec3 &p = window_polygon[i], &q = window_polygon[(i + 1) % window_polygon.size()];
    n += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y));
    c += p;
  }
  const double len = glm::length(n);
  if (!(len > 0)) return std::nullopt;
  LineOccluder o;
  o.n = n / len;
  if (std::abs(o.n.z) < 1e-9) return std::nullopt;  // edge-on
  o.d = glm::dot(o.n, c / static_cast<double>(window_polygon.size()));
  o.lo = o.hi = glm::dvec2(window_polygon[0]);
  for (const glm::dvec3& q : window_polygon) {
    o.ring.emplace_back(q.x, q.y);
    o.lo = glm::min(o.lo, glm::dvec2(q));
    o.hi = glm::max(o.hi, glm::dvec2(q));
  }
  return o;
}

std::vector<LineSpan> split_hidden_line(glm::dvec3 a, glm::dvec3 b, std::span<const LineOccluder> occluders,
                                        double tolerance) {
  const glm::dvec2 a2(a), d = glm::dvec2(b) - a2;
  const glm::dvec2 lo = glm::min(a2, glm::dvec2(b)), hi = glm::max(a2, glm::dvec2(b));
  std::vector<double> cuts{0.0, 1.0};
  for (const LineOccluder& o : occluders) {
    if (o.hi.x < lo.x || o.lo.x > hi.x || o.hi.y < lo.y || o.lo.y > hi.y) continue;
    for (std::size_t i = 0, j = o.ring.size() - 1; i < o.ring.size(); j = i++) {
      const glm::dvec2 p = o.ring[j], e = o.ring[i] - p;
      const double den = d.x * e.y - d.y * e.x;
      if (std::abs(den) < 1e-12) continue;
      const double t = ((p.x - a2.x) * e.y - (p.y - a2.y) * e.x) / den;
      const double u = ((p.x - a2.x) * d.y - (p.y - a2.y) * d.x) / den;
      if (t > 0 && t < 1 && u >= 0 && u <= 1) cuts.push_back(t);
    }
    // Where the piece passes through the occluder's plane (offset by the tolerance): a line
    // piercing a face changes sides there, inside the face's outline.
    const double f0 = a.z - tolerance - o.z_at(a2), f1 = b.z - tolerance - o.z_at(glm::dvec2(b));
    if ((f0 < 0) != (f1 < 0) && f0 != f1) {
      const double t = f0 / (f0 - f1);
      if (t > 0 && t < 1) cuts.push_back(t);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<LineSpan> spans;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double t0 = cuts[k], t1 = cuts[k + 1];
    if (t1 - t0 < 1e-9) continue;
    const glm::dvec3 m = a + (0.5 * (t0 + t1)) * (b - a);
    const glm::dvec2 m2(m);
    int front = -1;
    double front_z = 0;
    for (std::size_t i = 0; i < occluders.size(); ++i) {
      const LineOccluder& o = occluders[i];
      if (m2.x < o.lo.x || m2.x > o.hi.x || m2.y < o.lo.y || m2.y > o.hi.y || !o.contains(m2)) continue;
      const double z = o.z_at(m2);
      if (z < m.z - tolerance && (front < 0 || z < front_z)) front = static_cast<int>(i), front_z = z;
    }
    if (!spans.empty() && same_side(occluders, spans.back().front, front)) spans.back().t1 = t1;
    else spans.push_back({spans.empty() ? 0.0 : spans.back().t1, t1, front});
  }
  if (spans.empty()) spans.push_back({0.0, 1.0, -1});
  spans.back().t1 = 1.0;
  // A part shorter than kMinSpanPx takes its neighbour's side: where an edge leaves a corner
  // behind a face it is within the tolerance for a fraction of a pixel, a dot of the other pen.
  const double length = glm::length(d);
  for (std::size_t i = 0; spans.size() > 1 && i < spans.size();) {
    if ((spans[i].t1 - spans[i].t0) * length >= kMinSpanPx) {
      ++i;
      continue;
    }
    if (i > 0) spans[i - 1].t1 = spans[i].t1;
    else spans[1].t0 = spans[0].t0;
    spans.erase(spans.begin() + static_cast<std::ptrdiff_t>(i));
    if (i > 0 && i < spans.size() && same_side(occluders, spans[i - 1].front, spans[i].front)) {  // they join
      spans[i - 1].t1 = spans[i].t1;
      spans.erase(spans.begin() + static_cast<std::ptrdiff_t>(i));
    }
    i = i > 0 ? i - 1 : 0;
  }
  return spans;
}

}  // namespace rotviz::render::figure
