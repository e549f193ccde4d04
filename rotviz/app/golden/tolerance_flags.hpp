// SPDX-License-Identifier: MIT
#pragma once
/// --max-delta, --max-pixels and --max-rms as typed, checked and converted: shared by both modes
/// of `rotviz diff` and by `rotviz golden check`.

#include <optional>
#include <string>

#include "rotviz/app/golden/folder_diff.hpp"

namespace rotviz::app {

/// Throws UsageError naming the flag and the value: --max-delta an integer 0–255, --max-pixels a
/// percentage 0–100 ("0.5%" or "0.5"), --max-rms a number ≥ 0 (on the 0–255 scale, as pytest-mpl's tol).
DiffTolerance parse_tolerance(const std::string& max_delta, const std::string& max_pixels,
                              const std::optional<std::string>& max_rms);

}  // namespace rotviz::app
