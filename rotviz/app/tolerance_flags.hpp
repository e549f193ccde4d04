// SPDX-License-Identifier: MIT
#pragma once
/// --max-delta, --max-pixels and --max-rms as typed, checked and converted: shared by folder mode
/// of `rotviz diff` and `rotviz golden check` (the single-file diff keeps its own, identical checks).

#include <optional>
#include <string>

#include "rotviz/app/folder_diff.hpp"

namespace rotviz::app {

/// Throws UsageError naming the flag and the value: --max-delta an integer 0–255, --max-pixels a
/// percentage 0–100 ("0.5%" or "0.5"), --max-rms a number ≥ 0 (on the 0–255 scale, as pytest-mpl's tol).
DiffTolerance parse_tolerance(const std::string& max_delta, const std::string& max_pixels,
                              const std::optional<std::string>& max_rms);

/// --max-rms alone (the single-file diff): a finite number ≥ 0.
double parse_max_rms(const std::string& text);

}  // namespace rotviz::app
