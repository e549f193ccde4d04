// SPDX-License-Identifier: MIT
#pragma once
/// The one bridge from core's Eigen (double) to render's GLM (float). Nothing else in render/
/// converts between them. Narrowing to float is fine for drawing: figure coordinates are O(1)
/// and float keeps ~7 digits, far below a pixel.

#include <memory>
#include <optional>

#include <vector>

#include <Eigen/Core>
#include <glm/glm.hpp>

#include "rotviz/render/figure/label_memory.hpp"

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::core {
struct RotationAnalysis;
}

namespace rotviz::render::figure {

inline glm::vec3 to_glm(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

/// GLM is column-major: m[c][r] = a(r, c).
inline glm::mat3 to_glm(const Eigen::Matrix3d& a) {
  glm::mat3 m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = static_cast<float>(a(r, c));
  return m;
}

/// An animation frame (rotviz animate, the explorer): the moment t of the motion I → A along a path about ω.
struct FigureMotion {
  /// φ(t), the angle of FigureInput::body_pose about ω. The frame shows v₁(t) = A(t) v₀, the
  /// rhombus of v₀ and v₁(t), v₁*(t), the arc φ(t) and the part of P's path traced so far.
  float angle_rad = 0.0f;
  /// Path comparison: the pose of the other path at the same time, drawn as a second, tinted
  /// body with its point labelled `compare_name` ("Cayley", "geodesic").
  std::optional<glm::mat3> compare_pose;
  const char* compare_name = "";
};

/// Staged animations fade elements in: `element` is drawn at `opacity` ∈ [0, 1) — opaque colours
/// mixed towards the background, translucent parts and labels scaled; 0 hides it.
struct ElementFade {
  bool FigureElements::*element;
  float opacity;
};

/// What a figure needs from core's RotationAnalysis, in float. Fields are nullopt where core
/// left them empty (no axis at φ = 0, no rhombus without a point, no v₀* without an axis).
struct FigureInput {
  glm::mat3 body_pose{1.0f};  ///< the pose to draw the body in: A for stills, A(t) for frames
  glm::mat3 matrix{1.0f};     ///< A
  std::optional<float> angle_rad;
  std::optional<glm::vec3> axis;  ///< unit ω
  std::optional<glm::vec3> c2, c3;
  std::optional<glm::vec3> v0, v1, d_plus, d_minus, v0_star, v1_star;
  bool has_gibbs = true;  ///< b and B exist (not at φ = π): the overlay panel prints them
  std::optional<FigureMotion> motion;  ///< set for animation frames: the camera frames the whole motion
  std::vector<ElementFade> fades;      ///< elements not listed are drawn fully (as FigureOptions::show says)
  /// The analysis it was read from (figure_input): the panel's reserve is the layout of its panel.
  std::shared_ptr<const core::RotationAnalysis> analysis;
  /// The previous animation frame's label places (label_memory.hpp); nullopt for a still.
  std::optional<LabelMemory> label_memory;
};

/// Reads a core::RotationAnalysis (defined in rotviz/render/figure/eigen_glm.cpp, which includes
/// rotviz/core/analysis.hpp). Throws std::invalid_argument if the analysis is not of a rotation.
FigureInput figure_input(const core::RotationAnalysis& analysis, const Eigen::Matrix3d& body_pose);

}  // namespace rotviz::render::figure
