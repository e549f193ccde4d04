// SPDX-License-Identifier: MIT
#pragma once
/// The BSP tree (Fuchs, Kedem & Naylor 1980) over polygons and line pieces in window space,
/// painted back to front from the eye: the layering both backends share (the vector picture's
/// hidden-surface removal, rotviz/render/vector/hidden_surface.hpp, and the raster backend's
/// order of translucent triangles). CPU only.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace rotviz::render::figure::bsp {

using glm::dvec3;

struct Poly {
  std::vector<dvec3> p;
  std::uint32_t source;  ///< index into scene.polygons
};

struct Seg {
  dvec3 a, b;
  std::uint32_t source;  ///< index into scene.strokes
  bool round_a, round_b;
  bool hidden = false;  ///< behind a body's face, moved onto it: drawn in Stroke::hidden's pen
};

struct Plane {
  dvec3 n{0};
  double d = 0;
  double at(const dvec3& p) const { return glm::dot(n, p) - d; }
};

/// Newell's normal: robust for any planar polygon; its length is twice the area.
inline dvec3 newell(const std::vector<dvec3>& p) {
  dvec3 n(0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const dvec3& a = p[i];
    const dvec3& b = p[(i + 1) % p.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

inline Plane plane_of(const Poly& poly) {
  const dvec3 n = glm::normalize(newell(poly.p));
  dvec3 c(0.0);
  for (const dvec3& q : poly.p) c += q;
  c /= static_cast<double>(poly.p.size());
  return {n, glm::dot(n, c)};
}

enum Side { kOn = 0, kFront = 1, kBack = 2, kSpanning = 3 };

class Bsp {
 public:
  Bsp(double eps, std::vector<Poly> polys, std::vector<Seg> segs) : eps_(eps) { root_ = build(std::move(polys), std::move(segs)); }

  /// Back to front from an eye at z = −∞ (window space looks along +z).
  template <class PaintPoly, class PaintSeg>
  void paint(PaintPoly&& poly, PaintSeg&& seg) const {
    std::vector<const Node*> todo;
    // An explicit stack of (node, phase): phase 0 = expand, 1 = emit own contents.
    struct Step {
      const Node* node;
      bool emit;
    };
    std::vector<Step> stack{{root_.get(), false}};
    while (!stack.empty()) {
      const Step s = stack.back();
      stack.pop_back();
      if (!s.node) continue;
      if (s.emit) {
        for (const Poly& p : s.node->on) poly(p);
        for (const Seg& g : s.node->segs) seg(g);
        continue;
      }
      if (s.node->leaf) {
        for (const Seg& g : s.node->segs) seg(g);
        continue;
      }
      // The eye is on the front side when n·(0, 0, −1) > 0: paint back first.
      const bool eye_front = -s.node->plane.n.z > 0.0;
      const Node* first = eye_front ? s.node->back.get() : s.node->front.get();
      const Node* last = eye_front ? s.node->front.get() : s.node->back.get();
      stack.push_back({last, false});
      stack.push_back({s.node, true});
      stack.push_back({first, false});
    }
  }

 private:
  struct Node {
    bool leaf = false;
    Plane plane;
    std::vector<Poly> on;
    std::vector<Seg> segs;  ///< in the plane (painted after `on`), or a leaf's lines
    std::unique_ptr<Node> front, back;
  };

  Side side_of(double dist) const { return dist > eps_ ? kFront : dist < -eps_ ? kBack : kOn; }

  int classify(const Plane& pl, const Poly& poly) const {
    int s = kOn;
    for (const dvec3& q : poly.p) s |= side_of(pl.at(q));
    return s;
  }

  void split(const Plane& pl, const Poly& poly, std::vector<Poly>& front, std::vector<Poly>& back) const {
    Poly f{{}, poly.source}, b{{}, poly.source};
    const std::size_t n = poly.p.size();
    for (std::size_t i = 0; i < n; ++i) {
      const dvec3& p = poly.p[i];
      const dvec3& q = poly.p[(i + 1) % n];
      const double dp = pl.at(p), dq = pl.at(q);
      const Side sp = side_of(dp), sq = side_of(dq);
      if (sp != kBack) f.p.push_back(p);
      if (sp != kFront) b.p.push_back(p);
      if ((sp == kFront && sq == kBack) || (sp == kBack && sq == kFront)) {
        const dvec3 x = p + (dp / (dp - dq)) * (q - p);
        f.p.push_back(x);
        b.p.push_back(x);
      }
    }
    if (f.p.size() >= 3) front.push_back(std::move(f));
    if (b.p.size() >= 3) back.push_back(std::move(b));
  }

  std::size_t choose_splitter(const std::vector<Poly>& polys) const {
    const std::size_t n = polys.size();
    if (n <= 2) return 0;
    std::vector<std::pair<double, std::size_t>> by_area(n);
    for (std::size_t i = 0; i < n; ++i) by_area[i] = {glm::length(newell(polys[i].p)), i};
    const std::size_t k = std::min<std::size_t>(4, n);
    std::partial_sort(by_area.begin(), by_area.begin() + static_cast<std::ptrdiff_t>(k), by_area.end(),
                      [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < k; ++i) candidates.push_back(by_area[i].second);
    for (std::size_t i = 0; i < 4; ++i) candidates.push_back((2 * i + 1) * n / 8);
    // Count splits against a sample (all of them when few): cheap and good enough to keep the
    // tree small.
    const std::size_t stride = std::max<std::size_t>(1, n / 256);
    std::size_t best = candidates[0], best_splits = SIZE_MAX;
    for (std::size_t c : candidates) {
      const Plane pl = plane_of(polys[c]);
      std::size_t splits = 0;
      for (std::size_t i = 0; i < n; i += stride) splits += classify(pl, polys[i]) == kSpanning;
      if (splits < best_splits) best = c, best_splits = splits;
    }
    return best;
  }

  std::unique_ptr<Node> build(std::vector<Poly> polys, std::vector<Seg> segs) {
    if (polys.empty() && segs.empty()) return nullptr;
    auto node = std::make_unique<Node>();
    if (polys.empty()) {  // lines only: far first (lines rarely overlap; when they do, depth decides)
      std::stable_sort(segs.begin(), segs.end(), [](const Seg& x, const Seg& y) { return x.a.z + x.b.z > y.a.z + y.b.z; });
      node->leaf = true;
      node->segs = std::move(segs);
      return node;
    }
    const std::size_t s = choose_splitter(polys);
    node->plane = plane_of(polys[s]);
    const Plane& pl = node->plane;
    std::vector<Poly> front, back;
    std::vector<Seg> sfront, sback;
    node->on.push_back(std::move(polys[s]));
    for (std::size_t i = 0; i < polys.size(); ++i) {
      if (i == s) continue;
      switch (classify(pl, polys[i])) {
        case kOn: node->on.push_back(std::move(polys[i])); break;
        case kFront: front.push_back(std::move(polys[i])); break;
        case kBack: back.push_back(std::move(polys[i])); break;
        default: split(pl, polys[i], front, back);
      }
    }
    polys = {};
    for (Seg& g : segs) {
      const double da = pl.at(g.a), db = pl.at(g.b);
      const Side sa = side_of(da), sb = side_of(db);
      if (sa == kOn && sb == kOn) node->segs.push_back(g);
      else if (sa != kBack && sb != kBack) sfront.push_back(g);
      else if (sa != kFront && sb != kFront) sback.push_back(g);
      else {  // crosses: cut at the plane, the cut ends butt
        const dvec3 x = g.a + (da / (da - db)) * (g.b - g.a);
        Seg ga{g.a, x, g.source, g.round_a, false, g.hidden}, gb{x, g.b, g.source, false, g.round_b, g.hidden};
        (sa == kFront ? sfront : sback).push_back(ga);
        (sb == kFront ? sfront : sback).push_back(gb);
      }
    }
    segs = {};
    node->front = build(std::move(front), std::move(sfront));
    node->back = build(std::move(back), std::move(sback));
    return node;
  }

  double eps_;
  std::unique_ptr<Node> root_;
};

}  // namespace rotviz::render::figure::bsp
