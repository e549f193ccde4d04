// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/outline_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <variant>

namespace rotviz::render {

namespace {

/// Window depth a sample may differ from the exact value by (float interpolation in the
/// rasteriser and the depth buffer): far below any bias a figure has (~1e-3).
constexpr float kDepthSlack = 2e-5f;
/// Pixels beyond the projected capsule a sample may still be the tube's: llvmpipe snaps
/// vertices to 1/256 px, but 0.05 px let one sample in a whole animation through
/// (tests/render/outline_placement_test.cpp finds it); half a pixel holds in every case.
constexpr float kSnapPx = 0.5f;

/// Clips the convex polygon `poly` (x, y, depth) to the half-plane dot(q.xy, n) ≤ c; depth is
/// affine along each edge, so it is interpolated linearly.
void clip(std::vector<glm::vec3>& poly, std::vector<glm::vec3>& scratch, glm::vec2 n, float c) {
  scratch.clear();
  const std::size_t k = poly.size();
  for (std::size_t i = 0; i < k; ++i) {
    const glm::vec3& p = poly[i];
    const glm::vec3& q = poly[(i + 1) % k];
    const float dp = glm::dot(glm::vec2(p), n) - c, dq = glm::dot(glm::vec2(q), n) - c;
    if (dp <= 0.0f) scratch.push_back(p);
    if ((dp < 0.0f) != (dq < 0.0f) && dp != dq) scratch.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  poly.swap(scratch);
}

}  // namespace

float outline_depth_bias(const Figure& figure) {
  float radius = 0.0f;
  for (const Primitive& p : figure.primitives)
    if (const auto* l = std::get_if<Polyline>(&p); l && l->hidden) radius = std::max(radius, 0.5f * l->pen.width.world);
  const Camera& cam = figure.camera;
  return std::abs(cam.to_pixel(cam.target + 2.0f * radius * cam.to_eye).z - cam.to_pixel(cam.target).z);
}

OutlineVisibility::OutlineVisibility(const Figure& figure)
    : camera_(figure.camera), view_projection_(figure.camera.view_projection()), bias_(outline_depth_bias(figure)) {
  for (const Primitive& p : figure.primitives) {
    const auto* s = std::get_if<Surface>(&p);
    if (!s) continue;
    for (std::size_t i = 0; i + 2 < s->indices.size(); i += 3) {
      ScreenTriangle t;
      for (int k = 0; k < 3; ++k)
        if (!project(s->positions[s->indices[i + static_cast<std::size_t>(k)]], t.v[k])) behind_eye_ = true;
      t.lo = glm::min(glm::min(glm::vec2(t.v[0]), glm::vec2(t.v[1])), glm::vec2(t.v[2]));
      t.hi = glm::max(glm::max(glm::vec2(t.v[0]), glm::vec2(t.v[1])), glm::vec2(t.v[2]));
      triangles_.push_back(t);
    }
  }
}

bool OutlineVisibility::project(glm::vec3 world, glm::vec3& out) const {
  const glm::vec4 c = view_projection_ * glm::vec4(world, 1.0f);
  if (!(c.w > 0.0f)) return false;
  const glm::vec3 ndc = glm::vec3(c) / c.w;
  out = {(ndc.x * 0.5f + 0.5f) * static_cast<float>(camera_.width),
         (0.5f - ndc.y * 0.5f) * static_cast<float>(camera_.height), ndc.z * 0.5f + 0.5f};
  return true;
}

bool OutlineVisibility::in_front(std::span<const glm::vec3> points, bool loop, float radius, int sides,
                                 Samples samples) const {
  if (behind_eye_) return false;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if (!segment_in_front(points[i], points[i + 1], radius, sides, samples)) return false;
  if (loop && points.size() > 2 && !segment_in_front(points.back(), points.front(), radius, sides, samples))
    return false;
  return true;
}

/// The capsule of `radius` around a–b. Its samples lie within w pixels of the projected axis
/// a′–b′, so in the rectangle R = {q : −w ≤ t·L ≤ L + w, |s| ≤ w} (t along a′–b′ in units of
/// its length L, s across it in pixels), and each belongs to an axis point whose parameter is
/// within w/L of t(q). Window depth z is affine along the projected axis, so every sample's
/// depth is at most g(q) = z_a + t(q)·Δz + |Δz|·w/L + rz (rz: the depth of `radius` along the
/// view axis), affine in q.
/// The front-most sample is nearer (orthographic view): a ray meets a cylinder in a chord
/// whose midpoint is the ray's closest point to the axis, at the depth of the axis point
/// whose projection is q's foot on a′–b′, z_a + t(q)·Δz for 0 ≤ t ≤ 1. The tube is a prism
/// inscribed in the cylinder and holding the one of radius r·cos(π/sides); a ray that misses
/// the inner one enters the prism at most r·sin(π/sides)/sin θ past that midpoint (θ: the
/// axis's angle to the view direction). Beyond the ends (the caps) the bound g stays.
/// A triangle clears a region when depth + bias − bound > slack at every vertex of the
/// triangle clipped to it (an affine function is least at a vertex).
bool OutlineVisibility::segment_in_front(glm::vec3 a, glm::vec3 b, float radius, int sides, Samples samples) const {
  glm::vec3 pa, pb;
  if (!project(a, pa) || !project(b, pb)) return false;
  float rz = 0.0f, r_px = 0.0f;
  for (const auto& [end, p] : {std::pair{a, pa}, std::pair{b, pb}}) {
    glm::vec3 deeper, side, above;
    if (!project(end - radius * camera_.to_eye, deeper) || !project(end + radius * camera_.right, side) ||
        !project(end + radius * camera_.up, above))
      return false;
    rz = std::max(rz, deeper.z - p.z);
    r_px = std::max({r_px, glm::length(glm::vec2(side - p)), glm::length(glm::vec2(above - p))});
  }
  // Under perspective a ball's outline is an ellipse a little wider than its centre's scale.
  const float w = (camera_.perspective ? 1.25f : 1.0f) * r_px + kSnapPx;
  const glm::vec2 o(pa);
  const float length = glm::length(glm::vec2(pb) - o);
  const bool straight = length > 1e-3f;
  const glm::vec2 u = straight ? (glm::vec2(pb) - o) / length : glm::vec2(1.0f, 0.0f);
  const glm::vec2 n(-u.y, u.x);
  const float dz = pb.z - pa.z;
  // A bound: depth ≤ z0 + dot(q − a′, gq) on [from, to] along a′–b′ (pixels from a′).
  struct Region {
    float from, to, z0;
  };
  const glm::vec2 gq = straight ? u * (dz / length) : glm::vec2(0.0f);
  const float every = (straight ? pa.z + std::abs(dz) * w / length : std::max(pa.z, pb.z) + std::abs(dz)) + rz;
  Region regions[3] = {{-w, length + w, every}, {}, {}};
  int count = 1;
  if (samples == Samples::front_most && straight && !camera_.perspective) {
    const glm::vec3 axis = glm::normalize(b - a);
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - glm::dot(axis, camera_.to_eye) * glm::dot(axis, camera_.to_eye)));
    const float shell = std::sin(3.14159265f / static_cast<float>(sides)) * rz / std::max(sin_theta, 1e-3f);
    regions[0] = {-w, 0.0f, every};
    regions[1] = {0.0f, length, pa.z + shell};
    regions[2] = {length, length + w, every};
    count = 3;
  }
  const glm::vec2 lo = glm::min(o, glm::vec2(pb)) - glm::vec2(w), hi = glm::max(o, glm::vec2(pb)) + glm::vec2(w);
  float deepest = -1e30f;  // the bounds' largest value on the bounding box of R
  for (int r = 0; r < count; ++r) {
    float d = regions[r].z0;
    for (int k = 0; k < 2; ++k) d += std::max(gq[k] * (lo[k] - o[k]), gq[k] * (hi[k] - o[k]));
    deepest = std::max(deepest, d);
  }
  const float along = glm::dot(o, u), across = glm::dot(o, n);
  std::vector<glm::vec3> poly, scratch;
  for (const ScreenTriangle& t : triangles_) {
    if (t.hi.x < lo.x || t.lo.x > hi.x || t.hi.y < lo.y || t.lo.y > hi.y) continue;
    // Cheap accept: the triangle's nearest vertex is behind every bound.
    if (std::min({t.v[0].z, t.v[1].z, t.v[2].z}) + bias_ - deepest > kDepthSlack) continue;
    for (int r = 0; r < count; ++r) {
      const Region& g = regions[r];
      poly.assign(std::begin(t.v), std::end(t.v));
      clip(poly, scratch, u, along + g.to);
      clip(poly, scratch, -u, -(along + g.from));
      clip(poly, scratch, n, across + w);
      clip(poly, scratch, -n, -(across - w));
      for (const glm::vec3& v : poly)
        if (v.z + bias_ - (g.z0 + glm::dot(glm::vec2(v) - o, gq)) <= kDepthSlack) return false;
    }
  }
  return true;
}

}  // namespace rotviz::render
