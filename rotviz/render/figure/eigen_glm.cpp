// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/eigen_glm.hpp"

#include <stdexcept>
#include <string>

#include "rotviz/core/analysis.hpp"

namespace rotviz::render::figure {

FigureInput figure_input(const core::RotationAnalysis& a, const Eigen::Matrix3d& body_pose) {
  if (a.classification != core::Classification::rotation)
    throw std::invalid_argument(std::string("cannot draw the figure of a non-rotation: ") +
                                (a.not_rotation_reason ? a.not_rotation_reason : "not a rotation"));
  FigureInput in;
  in.body_pose = to_glm(body_pose);
  in.matrix = to_glm(a.matrix);
  if (a.angle_rad) in.angle_rad = static_cast<float>(*a.angle_rad);
  if (a.axis) in.axis = to_glm(*a.axis);
  in.has_gibbs = a.gibbs.has_value() && a.cayley_matrix.has_value();
  in.analysis = std::make_shared<const core::RotationAnalysis>(a);
  if (a.c2) in.c2 = to_glm(*a.c2);
  if (a.c3) in.c3 = to_glm(*a.c3);
  if (a.rhombus) {
    const core::Rhombus& r = *a.rhombus;
    in.v0 = to_glm(r.v0);
    in.v1 = to_glm(r.v1);
    in.d_plus = to_glm(r.d_plus);
    in.d_minus = to_glm(r.d_minus);
    if (r.v0_star) in.v0_star = to_glm(*r.v0_star);
    if (r.v1_star) in.v1_star = to_glm(*r.v1_star);
  }
  return in;
}

}  // namespace rotviz::render::figure
