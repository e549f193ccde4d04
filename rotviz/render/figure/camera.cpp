// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

namespace rotviz::render::figure {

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

namespace {

/// The rectangles auto-fit may frame the figure in: the whole image, or, around a reserved
/// rectangle, the free bands left of, right of, above and below it (full height or width).
std::vector<PixelRect> framing_bands(int width, int height, const std::optional<PixelRect>& reserved,
                                     float margin_px) {
  const float W = static_cast<float>(width), H = static_cast<float>(height);
  const PixelRect full{{0.0f, 0.0f}, {W, H}};
  if (!reserved) return {full};
  const glm::vec2 lo = glm::clamp(reserved->min, glm::vec2(0.0f), glm::vec2(W, H));
  const glm::vec2 hi = glm::clamp(reserved->max, glm::vec2(0.0f), glm::vec2(W, H));
  if (hi.x <= lo.x || hi.y <= lo.y) return {full};
  std::vector<PixelRect> bands;
  for (const PixelRect& b : {PixelRect{{hi.x, 0.0f}, {W, H}}, PixelRect{{0.0f, 0.0f}, {lo.x, H}},
                             PixelRect{{0.0f, hi.y}, {W, H}}, PixelRect{{0.0f, 0.0f}, {W, lo.y}}})
    if (b.width() > 2.0f * margin_px + 1.0f && b.height() > 2.0f * margin_px + 1.0f) bands.push_back(b);
  if (bands.empty()) bands.push_back(full);  // the panel covers everything: frame as if it did not exist
  return bands;
}

/// NDC of a pixel position (x right, y down).
glm::vec2 to_ndc(glm::vec2 px, int width, int height) {
  return {2.0f * px.x / static_cast<float>(width) - 1.0f, 1.0f - 2.0f * px.y / static_cast<float>(height)};
}

/// Screen basis: to_eye, right = z × to_eye (so +x of the screen is "right"), up = to_eye × right.
void set_screen_basis(Camera& cam, const CameraOptions& o) {
  cam.to_eye = view_direction(o.azimuth_deg, o.elevation_deg);
  glm::vec3 right = glm::cross(glm::vec3(0, 0, 1), cam.to_eye);
  if (glm::dot(right, right) < 1e-10f) {  // looking straight down or up: matplotlib's choice
    const double a = o.azimuth_deg * M_PI / 180.0;
    right = glm::vec3(static_cast<float>(-std::sin(a)), static_cast<float>(std::cos(a)), 0.0f);
  }
  cam.right = glm::normalize(right);
  cam.up = glm::cross(cam.to_eye, cam.right);
}

/// Extents of the skeleton in the screen basis, and its bounding sphere (about the centre of its
/// world-space box).
struct Extents {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
};

Extents extents(const Camera& cam, std::span<const glm::vec3> pts) {
  Extents e;
  glm::vec3 wlo = e.lo, whi = e.hi;
  for (const glm::vec3& p : pts) {
    const glm::vec3 s(glm::dot(p, cam.right), glm::dot(p, cam.up), glm::dot(p, cam.to_eye));
    e.lo = glm::min(e.lo, s);
    e.hi = glm::max(e.hi, s);
    wlo = glm::min(wlo, p);
    whi = glm::max(whi, p);
  }
  e.centre = 0.5f * (wlo + whi);
  for (const glm::vec3& p : pts) e.radius = std::max(e.radius, glm::length(p - e.centre));
  e.radius = std::max(e.radius, 1e-3f);
  return e;
}

/// The image and the bands the figure may be framed in, with the margin taken off each side.
struct Framing {
  int width, height;
  float margin_px;
  std::vector<PixelRect> bands;

  float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
  /// Usable size of a band in NDC units (2 = the whole image).
  glm::vec2 usable_ndc(const PixelRect& b) const {
    const float W = static_cast<float>(width), H = static_cast<float>(height);
    return glm::vec2(std::max(1.0f, b.width() - 2.0f * margin_px) * 2.0f / W,
                     std::max(1.0f, b.height() - 2.0f * margin_px) * 2.0f / H);
  }
  /// NDC shift taking the centre of a box [c_lo, c_hi] (NDC) to the centre of band b.
  glm::vec2 shift_to(const PixelRect& b, glm::vec2 c_lo, glm::vec2 c_hi) const {
    return to_ndc(0.5f * (b.min + b.max), width, height) - 0.5f * (c_lo + c_hi);
  }
};

/// Orthographic: the projected box just fits the usable part of the band that shows it largest.
void frame_orthographic(Camera& cam, const CameraOptions& o, const Extents& e, const Framing& f) {
  const float aspect = f.aspect();
  const glm::vec3 c = 0.5f * (e.lo + e.hi);
  cam.target = c.x * cam.right + c.y * cam.up + c.z * cam.to_eye;
  // Half height of the view volume for each band: the projected box just fits its usable part.
  float half_h = std::numeric_limits<float>::max();
  for (const PixelRect& b : f.bands) {
    const glm::vec2 u = f.usable_ndc(b);  // = the box's extent / half_w resp. half_h
    const float hh = std::max({(e.hi.y - e.lo.y) / u.y, (e.hi.x - e.lo.x) / (u.x * aspect), 1e-3f});
    if (hh < half_h) half_h = hh, cam.frame = b;
  }
  const float half_w = half_h * aspect;
  const float radius = e.radius;
  const float dist = o.distance ? static_cast<float>(*o.distance) : 4.0f * radius;
  cam.eye = cam.target + std::max(dist, 2.0f * radius) * cam.to_eye;
  cam.view = glm::lookAt(cam.eye, cam.target, cam.up);
  const float d = glm::length(cam.eye - cam.target);
  const glm::vec2 shift = to_ndc(0.5f * (cam.frame.min + cam.frame.max), f.width, f.height);
  cam.projection = glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0.0f)) *
                   glm::ortho(-half_w, half_w, -half_h, half_h, std::max(1e-3f, d - 2.0f * radius), d + 2.0f * radius);
  cam.world_per_pixel = 2.0f * half_h / static_cast<float>(f.height);
}

/// Perspective: the eye at the given distance, or at the nearest distance from which the
/// projected box fits a band's usable part (bisected per band).
void frame_perspective(Camera& cam, const CameraOptions& o, std::span<const glm::vec3> pts, const Extents& e,
                       const Framing& f) {
  const float aspect = f.aspect();
  const float radius = e.radius;
  const glm::vec3 wc = e.centre;
  const float fov = glm::radians(static_cast<float>(std::clamp(o.fov_deg, 1.0, 120.0)));
  cam.target = wc;
  const float tan_y = std::tan(0.5f * fov), tan_x = tan_y * aspect;
  // The skeleton's NDC bounding box seen from distance d along to_eye (centred camera).
  auto ndc_box = [&](float d, glm::vec2& b_lo, glm::vec2& b_hi) {
    b_lo = glm::vec2(std::numeric_limits<float>::max());
    b_hi = -b_lo;
    for (const glm::vec3& p : pts) {
      const glm::vec3 q = p - wc;
      const float depth = d - glm::dot(q, cam.to_eye);
      const glm::vec2 n(glm::dot(q, cam.right) / (depth * tan_x), glm::dot(q, cam.up) / (depth * tan_y));
      b_lo = glm::min(b_lo, n);
      b_hi = glm::max(b_hi, n);
    }
  };
  // > 1 when the box at distance d does not fit the usable part of band b.
  auto overflow = [&](float d, const PixelRect& b) {
    glm::vec2 b_lo, b_hi;
    ndc_box(d, b_lo, b_hi);
    const glm::vec2 u = f.usable_ndc(b), ext = b_hi - b_lo;
    return std::max(ext.x / u.x, ext.y / u.y);
  };
  float dist = std::numeric_limits<float>::max();
  if (o.distance) {
    dist = std::max(static_cast<float>(*o.distance), 1.05f * radius);
    float best = std::numeric_limits<float>::max();
    for (const PixelRect& b : f.bands) {
      const float fb = overflow(dist, b);
      if (fb < best) best = fb, cam.frame = b;
    }
  } else {
    // Bisect, per band, the distance at which the projected box just fills the band's usable
    // part (the bounding sphere would fit at hi_d, wasting the corners); the nearest wins.
    for (const PixelRect& b : f.bands) {
      const glm::vec2 u = f.usable_ndc(b);
      const float s = std::min(0.5f * u.x * tan_x, 0.5f * u.y * tan_y);
      float lo_d = 1.05f * radius, hi_d = std::max(lo_d, radius / std::sin(std::atan(s)) + radius);
      for (int i = 0; i < 24; ++i) {
        const float mid = 0.5f * (lo_d + hi_d);
        (overflow(mid, b) > 1.0f ? lo_d : hi_d) = mid;
      }
      if (hi_d < dist) dist = hi_d, cam.frame = b;
    }
  }
  glm::vec2 b_lo, b_hi;
  ndc_box(dist, b_lo, b_hi);
  const glm::vec2 shift = f.shift_to(cam.frame, b_lo, b_hi);
  cam.eye = cam.target + dist * cam.to_eye;
  cam.view = glm::lookAt(cam.eye, cam.target, cam.up);
  cam.projection = glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0.0f)) *
                   glm::perspective(fov, aspect, std::max(1e-3f, dist - 1.5f * radius), dist + 1.5f * radius);
  cam.world_per_pixel = 2.0f * dist * tan_y / static_cast<float>(f.height);
}

}  // namespace

Camera make_camera(const CameraOptions& o, std::span<const glm::vec3> pts, int width, int height,
                   const std::optional<PixelRect>& reserved) {
  if (pts.empty()) throw std::invalid_argument("make_camera: no scene points");
  if (width <= 0 || height <= 0) throw std::invalid_argument("make_camera: empty framebuffer");
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.perspective = o.projection == Projection::perspective;
  set_screen_basis(cam, o);
  const Extents e = extents(cam, pts);
  const float margin = static_cast<float>(std::clamp(o.margin, 0.0, 0.45));
  const float margin_px = margin * std::min(static_cast<float>(width), static_cast<float>(height));
  const Framing f{width, height, margin_px, framing_bands(width, height, reserved, margin_px)};
  if (cam.perspective) frame_perspective(cam, o, pts, e, f);
  else frame_orthographic(cam, o, e, f);
  return cam;
}

}  // namespace rotviz::render::figure
