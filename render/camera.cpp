#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

namespace rotviz::render {

glm::vec3 view_direction(double azimuth_deg, double elevation_deg) {
  const double a = azimuth_deg * M_PI / 180.0, e = elevation_deg * M_PI / 180.0;
  return glm::vec3(static_cast<float>(std::cos(e) * std::cos(a)), static_cast<float>(std::cos(e) * std::sin(a)),
                   static_cast<float>(std::sin(e)));
}

glm::vec3 Camera::to_pixel(glm::vec3 world) const {
  const glm::vec4 c = view_projection() * glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(c) / c.w;
  return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(width), (0.5f - ndc.y * 0.5f) * static_cast<float>(height),
          ndc.z * 0.5f + 0.5f};
}

Camera make_camera(const CameraOptions& o, std::span<const glm::vec3> pts, int width, int height) {
  if (pts.empty()) throw std::invalid_argument("make_camera: no scene points");
  if (width <= 0 || height <= 0) throw std::invalid_argument("make_camera: empty framebuffer");
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.perspective = o.projection == Projection::perspective;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);

  // Screen basis: to_eye, right = z × to_eye (so +x of the screen is "right"), up = to_eye × right.
  cam.to_eye = view_direction(o.azimuth_deg, o.elevation_deg);
  glm::vec3 right = glm::cross(glm::vec3(0, 0, 1), cam.to_eye);
  if (glm::dot(right, right) < 1e-10f) {  // looking straight down or up: matplotlib's choice
    const double a = o.azimuth_deg * M_PI / 180.0;
    right = glm::vec3(static_cast<float>(-std::sin(a)), static_cast<float>(std::cos(a)), 0.0f);
  }
  cam.right = glm::normalize(right);
  cam.up = glm::cross(cam.to_eye, cam.right);

  // Extents of the skeleton in the screen basis, and its bounding sphere.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  glm::vec3 wlo = lo, whi = hi;
  for (const glm::vec3& p : pts) {
    const glm::vec3 s(glm::dot(p, cam.right), glm::dot(p, cam.up), glm::dot(p, cam.to_eye));
    lo = glm::min(lo, s);
    hi = glm::max(hi, s);
    wlo = glm::min(wlo, p);
    whi = glm::max(whi, p);
  }
  const float margin = static_cast<float>(std::clamp(o.margin, 0.0, 0.45));
  float radius = 0.0f;
  const glm::vec3 wc = 0.5f * (wlo + whi);
  for (const glm::vec3& p : pts) radius = std::max(radius, glm::length(p - wc));
  radius = std::max(radius, 1e-3f);

  if (!cam.perspective) {
    const glm::vec3 c = 0.5f * (lo + hi);
    cam.target = c.x * cam.right + c.y * cam.up + c.z * cam.to_eye;
    const float half_h = std::max({0.5f * (hi.y - lo.y), 0.5f * (hi.x - lo.x) / aspect, 1e-3f}) / (1.0f - 2.0f * margin);
    const float half_w = half_h * aspect;
    const float dist = o.distance ? static_cast<float>(*o.distance) : 4.0f * radius;
    cam.eye = cam.target + std::max(dist, 2.0f * radius) * cam.to_eye;
    cam.view = glm::lookAt(cam.eye, cam.target, cam.up);
    const float d = glm::length(cam.eye - cam.target);
    cam.projection = glm::ortho(-half_w, half_w, -half_h, half_h, std::max(1e-3f, d - 2.0f * radius), d + 2.0f * radius);
    cam.world_per_pixel = 2.0f * half_h / static_cast<float>(height);
  } else {
    const float fov = glm::radians(static_cast<float>(std::clamp(o.fov_deg, 1.0, 120.0)));
    const float half_fov = std::min(0.5f * fov, std::atan(std::tan(0.5f * fov) * aspect));
    cam.target = wc;
    const float usable = 1.0f - 2.0f * margin;
    // The bounding sphere fits at `sphere_fit`; that wastes the corners, so bisect the distance
    // at which the largest projected extent (|x_ndc|, |y_ndc|) of the skeleton is `usable`.
    const float tan_y = std::tan(0.5f * fov), tan_x = tan_y * aspect;
    auto extent_at = [&](float d) {
      float e = 0.0f;
      for (const glm::vec3& p : pts) {
        const glm::vec3 q = p - wc;
        const float depth = d - glm::dot(q, cam.to_eye);
        e = std::max({e, std::abs(glm::dot(q, cam.right)) / (depth * tan_x), std::abs(glm::dot(q, cam.up)) / (depth * tan_y)});
      }
      return e;
    };
    float lo_d = 1.05f * radius, hi_d = radius / std::sin(half_fov) / usable;
    for (int i = 0; i < 24; ++i) {
      const float mid = 0.5f * (lo_d + hi_d);
      (extent_at(mid) > usable ? lo_d : hi_d) = mid;
    }
    const float dist = o.distance ? std::max(static_cast<float>(*o.distance), 1.05f * radius) : hi_d;
    cam.eye = cam.target + dist * cam.to_eye;
    cam.view = glm::lookAt(cam.eye, cam.target, cam.up);
    cam.projection = glm::perspective(fov, aspect, std::max(1e-3f, dist - 1.5f * radius), dist + 1.5f * radius);
    cam.world_per_pixel = 2.0f * dist * std::tan(0.5f * fov) / static_cast<float>(height);
  }
  return cam;
}

}  // namespace rotviz::render
