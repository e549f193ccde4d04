// SPDX-License-Identifier: MIT
#pragma once
/// The light every picture is shaded with: s = ambient + diffuse·max(0, n·l) plus a faint Blinn
/// highlight, the light l = normalize(0.8, −0.3, 0.6) as seen from a camera at elevation 15°,
/// azimuth 20°, kept fixed relative to the camera, so every view is lit like that one, from the
/// upper right front. The raster backend's shader
/// (gl/shaders/shade.glsl), its tessellation of line art and the vector backend's surfaces
/// (vector/from_figure.cpp) read it here.

#include <glm/glm.hpp>

#include "rotviz/render/figure/camera.hpp"

namespace rotviz::render::figure {

inline constexpr float kAmbient = 0.35f, kDiffuse = 0.65f, kSpecular = 0.10f;

/// World, unit, towards the light, for `camera`.
glm::vec3 light_direction(const Camera& camera);

/// `color` (display sRGB) shaded as a surface at `at` that faces the eye: the one flat colour
/// of line art — tubes, arrowheads, points — as the vector backend strokes it.
glm::vec3 eye_facing_shade(const Camera& camera, glm::vec3 at, glm::vec3 color);

}  // namespace rotviz::render::figure
