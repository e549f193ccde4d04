// SPDX-License-Identifier: MIT
// `rotviz analyze`: every quantity of the notes for one rotation, as text or JSON.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "rotviz/app/analysis_json.hpp"
#include "rotviz/app/analysis_text.hpp"
#include "rotviz/app/analyze_command.hpp"
#include "rotviz/app/commands.hpp"
#include "rotviz/app/default_scene.hpp"
#include "rotviz/app/errors.hpp"
#include "rotviz/app/limits.hpp"
#include "rotviz/app/number_parsing.hpp"
#include "rotviz/app/rotation_flags.hpp"
#include "rotviz/core/so3.hpp"

namespace rotviz::app {
namespace {

/// The analysis the options ask for, and the matrix as given (before --nearest-rotation).
std::pair<core::RotationAnalysis, Eigen::Matrix3d> analysis_for(const AnalyzeOptions& o) {
  const auto given = rotation_matrix_from_flags(o.rotation);
  Eigen::Matrix3d a = given.value_or(default_rotation());
  std::optional<Eigen::Vector3d> point;
  if (o.point) {
    const auto p = parse_numbers(*o.point, 3, "--point");
    limits::check_point_coordinates(p, "--point");  // |v₀|² must stay far from overflow
    point = Eigen::Vector3d(p[0], p[1], p[2]);
  } else if (!given) {
    point = default_point();  // the built-in default is the whole reference figure
  }
  core::OrthogonalityTolerance tolerance;
  if (o.tolerance) {
    const double t = parse_number(*o.tolerance, "--tolerance");
    if (!(t > 0.0 && t < 1.0)) throw UsageError("--tolerance: must be in (0, 1), got " + *o.tolerance);
    tolerance.frobenius = tolerance.determinant = t;
  }
  const Eigen::Matrix3d as_given = a;
  if (o.nearest_rotation) a = core::nearest_rotation(a);
  return {core::analyze(a, point, tolerance), as_given};
}

int run_analyze(const AnalyzeOptions& o) {
  if (o.json) {
    std::printf("%s\n", analysis_json_for(o).dump(2).c_str());
  } else {
    std::printf("%s", analysis_to_text(analysis_for(o).first).c_str());
  }
  return kExitOk;
}

}  // namespace

nlohmann::ordered_json analysis_json_for(const AnalyzeOptions& o) {
  const auto [analysis, as_given] = analysis_for(o);
  auto out = analysis_to_json(analysis);
  if (o.nearest_rotation) out["nearest_rotation_of"] = matrix_to_json(as_given);
  return out;
}

void register_analyze(CLI::App& root, Action& action) {
  auto options = std::make_shared<AnalyzeOptions>();
  auto* cmd = root.add_subcommand("analyze", "Every quantity of the notes for one rotation (default: the reference)");
  add_rotation_flags(*cmd, options->rotation);
  cmd->add_option("--point", options->point, "the point v₀ = x,y,z for the rhombus d⁺, d⁻ and the projections");
  cmd->add_option("--tolerance", options->tolerance, "orthogonality tolerance on ‖AᵀA − I‖_F and |det A ∓ 1| (1e-6)");
  cmd->add_flag("--nearest-rotation", options->nearest_rotation, "replace A by its nearest rotation (SVD) first");
  cmd->add_flag("--json", options->json, "print one JSON object instead of text");
  cmd->footer(
      "Examples:\n"
      "  rotviz analyze                                   the default rotation and point\n"
      "  rotviz analyze --axis 1,1,0 --angle 180 --json   a half turn: no Gibbs vector, ambiguous axis sign\n"
      "  rotviz analyze --matrix \"0,-1,0; 1,0,0; 0,0,1\" --point 1,0,0\n"
      "  rotviz analyze --euler ZYX:30,20,10              upper case intrinsic, lower case extrinsic");
  cmd->callback([&action, options] { action = [options] { return run_analyze(*options); }; });
}

}  // namespace rotviz::app
