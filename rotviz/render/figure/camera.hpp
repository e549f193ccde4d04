// SPDX-License-Identifier: MIT
#pragma once
/// Camera: view and projection for a figure, matplotlib-compatible angles (z up).
///
/// The eye looks at `target` from the direction
///   e = (cos(elev) cos(azim), cos(elev) sin(azim), sin(elev))       (mplot3d's view_init)
/// with +z up on the screen. At elev = ±90° the up vector falls back to −x·sign(elev) rotated by
/// the azimuth (matplotlib does the same), so the view is always defined.
///
/// Auto-fit: every point of the scene's skeleton (rotviz/render/figure/figure.cpp collects them) projects
/// inside the image with `margin` of the smaller image side to spare, centred. With a `reserved` rectangle
/// (the overlay panel) the skeleton is fitted, centred, into the largest free band beside,
/// above or below it — whichever shows the figure largest — so nothing of the figure lies under
/// the panel. The shift is a lens shift (the projection is translated in NDC), so the view
/// direction, and a perspective's look, stay those of the centred camera.

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/pixel_rect.hpp"

namespace rotviz::render::figure {

struct Camera {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};        ///< world position of the eye
  glm::vec3 target{0.0f};     ///< world point looked at; at the centre of the framing rectangle
  glm::vec3 to_eye{0, 0, 1};  ///< unit, from the target towards the eye
  glm::vec3 right{1, 0, 0};   ///< unit, screen +x in world
  glm::vec3 up{0, 1, 0};      ///< unit, screen +y in world
  bool perspective = false;
  int width = 1;   ///< pixels of the framebuffer this camera is for
  int height = 1;
  /// World length of one framebuffer pixel at the target depth (exact everywhere when
  /// orthographic). Turns pixel widths into tube radii.
  float world_per_pixel = 1.0f;
  /// Where auto-fit framed the figure (the whole image, or the free band beside the reserved
  /// rectangle); with a fixed distance, still the rectangle the figure is centred in.
  PixelRect frame;

  glm::mat4 view_projection() const { return projection * view; }
  /// Framebuffer pixel of a world point: x right, y down from the top-left corner, z the
  /// window depth in [0, 1]. Pixel centres are at integer + 0.5.
  glm::vec3 to_pixel(glm::vec3 world) const;
};

/// Builds the camera for a width × height framebuffer. `scene_points` is the skeleton used by
/// auto-fit (must not be empty). `reserved`: pixels the figure must keep clear (the panel).
Camera make_camera(const CameraOptions& options, std::span<const glm::vec3> scene_points, int width,
                   int height, const std::optional<PixelRect>& reserved = std::nullopt);

/// Unit direction from the target towards the eye for these angles.
glm::vec3 view_direction(double azimuth_deg, double elevation_deg);

}  // namespace rotviz::render::figure
