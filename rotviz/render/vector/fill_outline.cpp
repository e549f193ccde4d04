// SPDX-License-Identifier: MIT
// The joint outline of a fill's rings (fill_outline.hpp).
#include "rotviz/render/vector/fill_outline.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace rotviz::render::vector {

std::vector<std::vector<glm::dvec2>> fill_outline(const std::vector<std::vector<glm::dvec2>>& rings) {
  if (rings.size() < 2) return rings;
  using Key = std::pair<long long, long long>;
  auto key = [](glm::dvec2 p) { return Key{std::llround(p.x * 1e3), std::llround(p.y * 1e3)}; };  // 0.001 px
  std::vector<glm::dvec2> corners;
  for (const auto& r : rings) corners.insert(corners.end(), r.begin(), r.end());
  std::map<std::pair<Key, Key>, int> edges;  // directed, with multiplicity
  std::map<Key, glm::dvec2> at;
  for (const auto& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const glm::dvec2 a = r[i], b = r[(i + 1) % r.size()], d = b - a;
      const double len2 = glm::dot(d, d);
      if (!(len2 > 1e-12)) continue;
      std::vector<std::pair<double, glm::dvec2>> cuts{{0.0, a}, {1.0, b}};
      for (const glm::dvec2& c : corners) {
        const double t = glm::dot(c - a, d) / len2;
        if (t <= 1e-9 || t >= 1.0 - 1e-9) continue;
        const glm::dvec2 foot = a + t * d;
        if (glm::dot(c - foot, c - foot) < 1e-6) cuts.push_back({t, c});  // a corner on the edge
      }
      std::sort(cuts.begin(), cuts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const Key p = key(cuts[k].second), q = key(cuts[k + 1].second);
        if (p == q) continue;
        at[p] = cuts[k].second;
        at[q] = cuts[k + 1].second;
        if (auto it = edges.find({q, p}); it != edges.end()) {  // a neighbour's edge, the other way
          if (--it->second == 0) edges.erase(it);
        } else {
          ++edges[{p, q}];
        }
      }
    }
  std::multimap<Key, Key> next;
  for (const auto& [e, n] : edges)
    for (int k = 0; k < n; ++k) next.emplace(e.first, e.second);
  std::vector<std::vector<glm::dvec2>> loops;
  while (!next.empty()) {
    auto it = next.begin();
    const Key start = it->first;
    std::vector<glm::dvec2> loop;
    Key v = start;
    while (it != next.end()) {
      loop.push_back(at[v]);
      v = it->second;
      next.erase(it);
      if (v == start) break;
      it = next.find(v);
    }
    if (v != start) return rings;  // not closed: keep the pieces as they are
    std::vector<glm::dvec2> simple;  // without corners on a straight run
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const glm::dvec2 p = loop[(i + loop.size() - 1) % loop.size()], c = loop[i], n = loop[(i + 1) % loop.size()];
      const glm::dvec2 u = c - p, w = n - c;
      if (std::abs(u.x * w.y - u.y * w.x) > 1e-6 * std::sqrt(glm::dot(u, u) * glm::dot(w, w)) || glm::dot(u, w) < 0)
        simple.push_back(c);
    }
    if (simple.size() >= 3) loops.push_back(std::move(simple));
  }
  return loops;
}


}  // namespace rotviz::render::vector
