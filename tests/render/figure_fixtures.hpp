// SPDX-License-Identifier: MIT
#pragma once
/// Scenes shared by the render tests and tools: the reference figure of
/// shared/peers/REFERENCE.md and the built-in default figure.

#include <Eigen/Geometry>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::render::testing {

/// REFERENCE.md: ω = normalize(0.3, 0.5, 0.81), φ = 100°, v₀ = (1.0, 0.6, 0.3).
inline Eigen::Matrix3d reference_matrix() {
  return core::rotation_from_axis_angle(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 100.0 * M_PI / 180.0);
}
inline core::RotationAnalysis reference_analysis() {
  return core::analyze(reference_matrix(), Eigen::Vector3d(1.0, 0.6, 0.3));
}

/// REFERENCE.md's elements and colours with assets/scenes/reference.toml's camera: opaque
/// reference box, axis, v₀, v₁, d⁺, d⁻, rhombus, plane, arc; orthographic, azimuth −140°,
/// elevation 50° (REFERENCE.md's 20°/15° showed d⁺ and d⁻ 8° apart; the scene file changed it,
/// tests/app/scene_stills_test.cpp checks that the two agree); 1280×720.
inline figure::FigureOptions reference_options() {
  figure::FigureOptions o;
  o.show = figure::FigureElements{};
  o.show.frame = false;
  o.show.fixed_point = false;
  o.show.ghost = false;
  o.show.point = false;
  o.show.path = false;
  o.show.right_angle = false;
  o.show.projections = false;
  o.show.labels = false;
  o.body.kind = figure::BodyKind::reference_box;
  o.body.opacity = 1.0f;
  o.body.edges = false;
  o.camera.azimuth_deg = -140.0;
  o.camera.elevation_deg = 50.0;
  o.overlay.enabled = false;
  return o;
}

}  // namespace rotviz::render::testing
