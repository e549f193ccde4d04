// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz analyze`: the analysis as text for a terminal — aligned matrices, Unicode symbols,
/// the notes' section beside each result.

#include <string>

#include "rotviz/core/analysis.hpp"

namespace rotviz::app {

std::string analysis_to_text(const core::RotationAnalysis& analysis);

/// The text's formats, for the lines analyze adds around it (products, --nearest-rotation): a
/// number alone (fixed with `decimals` where that shows it, else scientific), a vector and a
/// matrix aligned as a group (6 decimals or scientific). A non-finite number (an overflow) is
/// written null, as the JSON writes it.
std::string number_text(double x, int decimals);
std::string vector_text(const Eigen::Vector3d& v);
std::string matrix_text(const std::string& name, const Eigen::Matrix3d& m);

}  // namespace rotviz::app
