// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/outline_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace rotviz::render::gl {

namespace {

/// How far in front of the hiding surface the hidden pen lies, in pixels' world size: far above
/// the depth buffer's rounding (the surface is drawn after it with LEQUAL and must fail there),
/// far below anything a figure puts in front of a face (its own outline's radius is ~1 px).
constexpr float kInFrontPx = 0.05f;

}  // namespace

float outline_depth_bias(const figure::Figure& figure) {
  float radius = 0.0f;
  for (const figure::Primitive& p : figure.primitives)
    if (const auto* l = std::get_if<figure::Polyline>(&p); l && l->hidden) radius = std::max(radius, 0.5f * l->pen.width.world);
  const figure::Camera& cam = figure.camera;
  return std::abs(cam.to_pixel(cam.target + 2.0f * radius * cam.to_eye).z - cam.to_pixel(cam.target).z);
}

OutlineVisibility::OutlineVisibility(const figure::Figure& figure)
    : camera_(figure.camera), view_projection_(figure.camera.view_projection()) {
  for (const figure::Primitive& p : figure.primitives) {
    const auto* s = std::get_if<figure::Surface>(&p);
    if (!s) continue;
    for (std::size_t i = 0; i + 2 < s->indices.size(); i += 3) {
      glm::vec3 w[3];
      glm::dvec3 win[3];
      for (int k = 0; k < 3; ++k) {
        w[k] = s->positions[s->indices[i + static_cast<std::size_t>(k)]];
        if (!((view_projection_ * glm::vec4(w[k], 1.0f)).w > 0.0f)) usable_ = false;
        win[k] = glm::dvec3(camera_.to_pixel(w[k]));
      }
      const std::optional<figure::LineOccluder> o = figure::line_occluder(win);
      const glm::vec3 n = glm::cross(w[1] - w[0], w[2] - w[0]);
      if (!o || !(glm::length(n) > 0.0f)) continue;
      const WorldPlane plane{glm::normalize(n), glm::dot(glm::normalize(n), w[0])};
      // A face's triangles follow each other: one plane for them (a part runs across the diagonal).
      const bool same = !planes_.empty() && std::abs(glm::dot(planes_.back().n, plane.n)) > 1.0f - 1e-6f &&
                        std::abs(glm::dot(planes_.back().n, w[0]) - planes_.back().d) <= 1e-5f * (1.0f + std::abs(plane.d));
      if (!same) planes_.push_back(plane);
      occluders_.push_back(*o);
      plane_of_.push_back(static_cast<int>(planes_.size()) - 1);
    }
  }
}

std::vector<OutlineVisibility::Part> OutlineVisibility::split(glm::vec3 a, glm::vec3 b, float width) const {
  // The vector backend's tolerance (hidden_surface.cpp): twice the stroke's width, in depth.
  const double tolerance = std::abs(static_cast<double>(camera_.to_pixel(camera_.target + 2.0f * width * camera_.to_eye).z) -
                                    static_cast<double>(camera_.to_pixel(camera_.target).z));
  const std::vector<figure::LineSpan> spans =
      figure::split_hidden_line(glm::dvec3(camera_.to_pixel(a)), glm::dvec3(camera_.to_pixel(b)), occluders_, tolerance);
  // t is along the segment's projection; under perspective the world point at t is
  // perspective-correct: s = (t / w_b) / ((1 − t) / w_a + t / w_b).
  const float wa = (view_projection_ * glm::vec4(a, 1.0f)).w, wb = (view_projection_ * glm::vec4(b, 1.0f)).w;
  const auto at = [&](double t) {
    const double s = (t / wb) / ((1.0 - t) / wa + t / wb);
    return t <= 0.0 ? a : t >= 1.0 ? b : a + static_cast<float>(s) * (b - a);
  };
  std::vector<Part> parts;
  for (const figure::LineSpan& span : spans) {
    const int plane = span.front < 0 ? -1 : plane_of_[static_cast<std::size_t>(span.front)];
    if (!parts.empty() && parts.back().plane == plane) parts.back().b = at(span.t1);
    else parts.push_back({at(span.t0), at(span.t1), plane});
  }
  return parts;
}

glm::vec3 OutlineVisibility::onto(int plane, glm::vec3 world) const {
  const WorldPlane& p = planes_[static_cast<std::size_t>(plane)];
  const glm::vec3 from = camera_.perspective ? camera_.eye : world;
  const glm::vec3 ray = camera_.perspective ? world - camera_.eye : camera_.to_eye;
  const float den = glm::dot(p.n, ray);
  if (std::abs(den) < 1e-12f) return world;  // seen edge-on: it hides nothing (never a front)
  const glm::vec3 on = from + ((p.d - glm::dot(p.n, from)) / den) * ray;
  const glm::vec3 to_eye = camera_.perspective ? glm::normalize(camera_.eye - on) : camera_.to_eye;
  return on + kInFrontPx * camera_.world_per_pixel * to_eye;
}

}  // namespace rotviz::render::gl
