// SPDX-License-Identifier: MIT
// Smooth runs of a polyline as cubic Bézier curves (curve_fit.hpp).
#include "rotviz/render/vector/curve_fit.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz::render::vector {
namespace {

using glm::dvec2;

dvec2 bezier(const dvec2& a, const dvec2& b, const dvec2& c, const dvec2& d, double u) {
  const double v = 1.0 - u;
  return v * v * v * a + 3.0 * v * v * u * b + 3.0 * v * u * u * c + u * u * u * d;
}

double segment_distance(const dvec2& p, const dvec2& a, const dvec2& b) {
  const dvec2 d = b - a;
  const double len2 = glm::dot(d, d);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * d));
}

/// The curve from q[s] to q[e] leaving along ts and arriving along te, its handles fitted to
/// the corners between by least squares at chord-length parameters; false when it strays more
/// than tol from the polyline (either way: corners off the curve, or the curve off the corners'
/// polyline).
bool fit(const std::vector<dvec2>& q, std::size_t s, std::size_t e, dvec2 ts, dvec2 te, double tol, PathStep& out) {
  std::vector<double> u{0.0};
  for (std::size_t k = s + 1; k <= e; ++k) u.push_back(u.back() + glm::length(q[k] - q[k - 1]));
  const double total = u.back();
  if (!(total > 0)) return false;
  for (double& x : u) x /= total;
  const dvec2 a = q[s], d = q[e];
  double c11 = 0, c12 = 0, c22 = 0, x1 = 0, x2 = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double t = u[k], v = 1.0 - t;
    const dvec2 A1 = 3.0 * v * v * t * ts, A2 = -3.0 * v * t * t * te;
    const dvec2 rest = q[s + k] - ((v * v * v + 3.0 * v * v * t) * a + (3.0 * v * t * t + t * t * t) * d);
    c11 += glm::dot(A1, A1), c12 += glm::dot(A1, A2), c22 += glm::dot(A2, A2);
    x1 += glm::dot(rest, A1), x2 += glm::dot(rest, A2);
  }
  const double det = c11 * c22 - c12 * c12, chord = glm::length(d - a);
  double alpha = chord / 3.0, beta = chord / 3.0;
  if (std::abs(det) > 1e-12) {
    alpha = (x1 * c22 - x2 * c12) / det;
    beta = (c11 * x2 - c12 * x1) / det;
  }
  if (!(alpha > 1e-3 * chord && beta > 1e-3 * chord && alpha < 2.0 * chord && beta < 2.0 * chord)) return false;
  const dvec2 b = a + alpha * ts, c = d - beta * te;
  const std::size_t samples = 8 * (e - s);
  std::vector<dvec2> curve;
  for (std::size_t k = 0; k <= samples; ++k) curve.push_back(bezier(a, b, c, d, static_cast<double>(k) / samples));
  for (std::size_t k = s + 1; k < e; ++k) {
    double best = 1e300;
    for (std::size_t m = 0; m < samples; ++m) best = std::min(best, segment_distance(q[k], curve[m], curve[m + 1]));
    if (best > tol) return false;
  }
  for (const dvec2& p : curve) {
    double best = 1e300;
    for (std::size_t k = s; k < e; ++k) best = std::min(best, segment_distance(p, q[k], q[k + 1]));
    if (best > tol) return false;
  }
  out = {b, c, d, true};
  return true;
}

}  // namespace

CurvePath fit_curves(const std::vector<dvec2>& pts, bool closed, double tol) {
  const std::size_t n = pts.size();
  CurvePath path;
  if (n < 2) return path;
  std::vector<PathStep>& steps = path.steps;
  auto at = [&](std::ptrdiff_t i) { return pts[static_cast<std::size_t>((i % static_cast<std::ptrdiff_t>(n) + n) % n)]; };
  auto is_corner = [&](std::size_t i) {
    if (!closed && (i == 0 || i + 1 == n)) return true;
    const dvec2 u = at(i) - at(static_cast<std::ptrdiff_t>(i) - 1), w = at(i + 1) - at(i);
    const double lu = glm::length(u), lw = glm::length(w);
    if (!(lu > 0 && lw > 0)) return true;
    return glm::dot(u, w) < std::cos(20.0 * M_PI / 180.0) * lu * lw || lu > 3.0 * lw || lw > 3.0 * lu;
  };
  // The points in path order, from a corner where there is one (a closed path comes back to it).
  std::size_t first = 0;
  if (closed)
    for (std::size_t i = 0; i < n; ++i)
      if (is_corner(i)) {
        first = i;
        break;
      }
  std::vector<dvec2> q;
  std::vector<bool> corner;
  for (std::size_t k = 0; k < n; ++k) q.push_back(at(first + k)), corner.push_back(is_corner((first + k) % n));
  if (closed) q.push_back(q.front()), corner.push_back(corner.front());
  const std::size_t last = q.size() - 1;
  auto tangent = [&](std::size_t i, bool leaving) {  // unit, in the path's direction
    dvec2 t;
    if (!corner[i]) t = (i == 0 || i == last) ? q[1] - q[last - 1] : q[i + 1] - q[i - 1];  // a closed path's smooth start
    else t = leaving ? q[i + 1] - q[i] : q[i] - q[i - 1];
    return glm::normalize(t);
  };
  for (std::size_t s = 0; s < last;) {
    std::size_t best = s + 1;
    PathStep step{q[s], q[s + 1], q[s + 1], false};
    // The longest curve from s of at least three segments that passes no corner.
    bool clear = !corner[std::min(s + 1, last)] && !corner[std::min(s + 2, last)];
    for (std::size_t e = s + 3; clear && e <= last; ++e) {
      PathStep trial;
      if (!fit(q, s, e, tangent(s, true), tangent(e, false), tol, trial)) break;
      best = e, step = trial;
      clear = !corner[e];
    }
    steps.push_back(step);
    s = best;
  }
  path.start = q.front();
  return path;
}

}  // namespace rotviz::render::vector
