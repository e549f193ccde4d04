// SPDX-License-Identifier: MIT
#include "rotviz/app/analyze/json.hpp"

#include <cmath>
#include <numbers>

namespace rotviz::app {
namespace {

using json = nlohmann::ordered_json;

/// A number as JSON: −0 as 0 (JSON readers show "-0.0"), and an overflow (±inf, only from inputs
/// near DBL_MAX) as null, which is also how the text writes it.
json num(double x) { return std::isfinite(x) ? json(x + 0.0) : json(nullptr); }

json vec(const Eigen::Vector3d& v) { return json::array({num(v.x()), num(v.y()), num(v.z())}); }

template <class T, class F>
json or_null(const std::optional<T>& value, F to_json) {
  return value ? json(to_json(*value)) : json(nullptr);
}

json text_or_null(const char* text) { return text ? json(text) : json(nullptr); }

json point_json(const core::Rhombus& r) {
  return {{"v0", vec(r.v0)},
          {"v1", vec(r.v1)},
          {"d_plus", vec(r.d_plus)},
          {"d_minus", vec(r.d_minus)},
          {"v0_proj", or_null(r.v0_star, vec)},
          {"v1_proj", or_null(r.v1_star, vec)},
          {"angle_from_projections_rad", or_null(r.angle_rad, num)},
          {"angle_undefined_reason", text_or_null(r.angle_undefined_reason)}};
}

}  // namespace

json number_to_json(double x) { return num(x); }

json matrix_to_json(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({num(m(r, 0)), num(m(r, 1)), num(m(r, 2))}));
  return rows;
}

json analysis_to_json(const core::RotationAnalysis& a) {
  const auto number = [](double x) { return num(x); };
  json out;
  out["matrix"] = matrix_to_json(a.matrix);
  out["determinant"] = num(a.determinant);
  out["orthogonality_residual"] = num(a.orthogonality_residual);
  out["classification"] = core::to_string(a.classification);
  out["not_rotation_reason"] = text_or_null(a.not_rotation_reason);
  out["angle_rad"] = or_null(a.angle_rad, number);
  out["angle_deg"] = or_null(a.angle_rad, [](double r) { return num(r * 180.0 / std::numbers::pi); });
  out["axis"] = or_null(a.axis, vec);
  out["axis_sign_ambiguous"] = or_null(a.axis_sign_ambiguous, [](bool b) { return b; });
  // The data's accuracy behind φ = 0 (no axis) and φ = π (sign not readable), axis_angle.hpp.
  out["skew_uncertainty"] = or_null(a.skew_uncertainty, number);
  out["angle_uncertainty_rad"] = or_null(a.angle_uncertainty_rad, number);
  out["axis_uncertainty_rad"] = or_null(a.axis_uncertainty_rad, number);
  out["gibbs"] = or_null(a.gibbs, vec);
  out["gibbs_undefined_reason"] = text_or_null(a.gibbs_undefined_reason);
  out["gibbs_relative_accuracy"] = or_null(a.gibbs_relative_accuracy, number);
  out["half_angle_source"] = text_or_null(a.half_angle_source);
  out["cayley_matrix"] = or_null(a.cayley_matrix, matrix_to_json);
  out["cayley_matrix_eq1"] = or_null(a.cayley_matrix_eq1, matrix_to_json);
  out["improper"] = or_null(a.improper, [](const core::ImproperOrthogonal& im) {
    return json{{"kind", core::to_string(im.kind)},
                {"axis", or_null(im.axis, vec)},
                {"angle_rad", num(im.angle_rad)},
                {"angle_deg", num(im.angle_rad * 180.0 / std::numbers::pi)}};
  });
  out["eigenvalues"] = or_null(a.eigenvalues, [](const auto& lambdas) {
    json list = json::array();
    for (const auto& l : lambdas) list.push_back({{"re", num(l.real())}, {"im", num(l.imag())}});
    return list;
  });
  out["c2"] = or_null(a.c2, vec);
  out["c3"] = or_null(a.c3, vec);
  out["quaternion"] = or_null(a.quaternion, [](const core::Quaternion& q) {
    return json{{"w", num(q.w)}, {"x", num(q.x)}, {"y", num(q.y)}, {"z", num(q.z)}};
  });
  if (a.rhombus) out["point"] = point_json(*a.rhombus);
  json checks = json::object();
  for (const auto& check : a.checks) checks[check.name] = num(check.residual);
  out["checks"] = checks;
  return out;
}

}  // namespace rotviz::app
