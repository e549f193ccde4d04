// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz analyze --json`: one JSON object holding every result of core::analyze, with null
/// where a quantity does not exist (and a reason beside it), plus the residual of every check.

#include <nlohmann/json.hpp>

#include "rotviz/core/analysis.hpp"

namespace rotviz::app {

/// A 3×3 matrix as three rows of three numbers (row-major), the layout of every matrix key.
nlohmann::ordered_json matrix_to_json(const Eigen::Matrix3d& m);

/// A number as the JSON writes it: −0 as 0, an overflow (±inf) as null.
nlohmann::ordered_json number_to_json(double x);

nlohmann::ordered_json analysis_to_json(const core::RotationAnalysis& analysis);

}  // namespace rotviz::app
