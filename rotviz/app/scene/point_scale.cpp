// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/point_scale.hpp"

#include <cmath>
#include <cstdio>

#include "rotviz/render/figure/body.hpp"

namespace rotviz::app {

std::optional<std::string> far_point_warning(const Scene& scene, const std::string& point_source) {
  const auto& fig = scene.figure;
  if (!fig.show.body && !fig.show.ghost) return std::nullopt;
  const double radius = static_cast<double>(render::figure::make_body(fig.body).radius) * static_cast<double>(fig.body.scale);
  const double distance = scene.point.norm();
  if (!(radius > 0.0) || distance <= kFarPointRatio * radius) return std::nullopt;
  // The scale that makes the body's farthest vertex as far from C as v₀, to three significant digits.
  const double fit = static_cast<double>(fig.body.scale) * distance / radius;
  char text[400];
  std::snprintf(text, sizeof text,
                "%s: v₀ = (%g, %g, %g) is %.3g from C, %.0f× the body's radius (%.3g): the body shrinks to a speck; "
                "set [body] scale = %.3g to draw it as large as v₀, or give a point nearer C",
                point_source.c_str(), scene.point.x(), scene.point.y(), scene.point.z(), distance, distance / radius,
                radius, fit);
  return std::string(text);
}

}  // namespace rotviz::app
