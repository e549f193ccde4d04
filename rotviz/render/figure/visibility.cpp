// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/visibility.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <variant>

#include "rotviz/render/figure/geometry.hpp"

namespace rotviz::render::figure {

namespace {

/// Möller–Trumbore: the ray o + t d hits triangle (a, b, c) at t (> 0) or not.
std::optional<float> ray_hit(glm::vec3 o, glm::vec3 d, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(d, e2);
  const float det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12f) return std::nullopt;
  const float inv = 1.0f / det;
  const glm::vec3 s = o - a;
  const float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return std::nullopt;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(d, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return std::nullopt;
  const float t = glm::dot(e2, q) * inv;
  if (t <= 0.0f) return std::nullopt;
  return t;
}

/// Points along every primitive of `e`, every `step` world units or so (at least the ends).
std::vector<glm::vec3> samples_of(const Figure& fig, Element e) {
  std::vector<glm::vec3> out;
  auto segment = [&](glm::vec3 a, glm::vec3 b, int n) {
    for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<float>(k) / static_cast<float>(n)));
  };
  for (const Primitive& p : fig.primitives) {
    if (element_of(p) != e) continue;
    if (const auto* a = std::get_if<Arrow>(&p)) segment(a->to, a->from, 24);  // tip first
    if (const auto* l = std::get_if<Polyline>(&p))
      for (std::size_t i = 0; i + 1 < l->points.size(); ++i) segment(l->points[i], l->points[i + 1], 8);
    if (const auto* a = std::get_if<Arc>(&p))
      for (const glm::vec3& q : arc_points(a->centre, a->u, a->v, a->radius, a->t0, a->t1, 48)) out.push_back(q);
    if (const auto* d = std::get_if<Dot>(&p)) out.push_back(d->centre);
    if (const auto* d = std::get_if<Disc>(&p)) {
      const glm::vec3 u = any_perpendicular(d->normal), v = glm::cross(d->normal, u);
      for (const glm::vec3& q : arc_points(d->centre, u, v, d->radius, 0.0f, 6.2831853f, 64)) out.push_back(q);
    }
  }
  return out;
}

/// Some Surface of the figure (opaque ones only, or any) lies between `world` and the eye.
bool covered(const Figure& fig, glm::vec3 world, bool translucent_too) {
  const Camera& cam = fig.camera;
  const glm::vec3 dir = cam.perspective ? glm::normalize(cam.eye - world) : cam.to_eye;
  const float t_min = 0.5f * cam.world_per_pixel;
  const float t_max = cam.perspective ? glm::length(cam.eye - world) : std::numeric_limits<float>::infinity();
  for (const Primitive& p : fig.primitives) {
    const Surface* s = std::get_if<Surface>(&p);
    if (!s || (!translucent_too && s->translucent())) continue;
    for (std::size_t t = 0; t + 2 < s->indices.size(); t += 3) {
      const auto hit = ray_hit(world, dir, s->positions[s->indices[t]], s->positions[s->indices[t + 1]],
                               s->positions[s->indices[t + 2]]);
      if (hit && *hit > t_min && *hit < t_max) return true;
    }
  }
  return false;
}

}  // namespace

bool anchor_visible(const Figure& fig, glm::vec3 world) { return !covered(fig, world, false); }

bool behind_surface(const Figure& fig, glm::vec3 world) { return covered(fig, world, true); }

void move_hidden_anchors(Figure& fig) {
  for (LabelAnchor& l : fig.labels) {
    if (anchor_visible(fig, l.world)) continue;
    std::optional<glm::vec3> best;
    float best_d = std::numeric_limits<float>::infinity();
    for (const glm::vec3& q : samples_of(fig, l.element)) {
      const float d = glm::length(q - l.world);
      if (d < best_d && anchor_visible(fig, q)) best = q, best_d = d;
    }
    if (best) l.world = *best;
    else l.hidden = true;
  }
}

bool element_hidden(const Figure& fig, Element e) {
  const std::vector<glm::vec3> samples = samples_of(fig, e);
  if (samples.empty()) return false;
  for (const glm::vec3& q : samples)  // tips first: a seen element usually stops at the first
    if (anchor_visible(fig, q)) return false;
  return true;
}

}  // namespace rotviz::render::figure
