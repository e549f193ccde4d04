// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz analyze`: the analysis as text for a terminal — aligned matrices, Unicode symbols,
/// the notes' section beside each result.

#include <string>

#include "rotviz/core/analysis.hpp"

namespace rotviz::app {

std::string analysis_to_text(const core::RotationAnalysis& analysis);

}  // namespace rotviz::app
