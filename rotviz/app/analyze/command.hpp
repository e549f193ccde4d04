// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz analyze`'s options and its JSON result, shared with the Python module
/// (python/module.cpp: rotviz.analyze() returns exactly the object `rotviz analyze --json` prints).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/app/flags/rotation.hpp"

namespace rotviz::app {

struct AnalyzeOptions {
  RotationFlags rotation;
  bool as_sequence = false;  ///< --as-sequence: an --euler triple as its three elementary rotations
  std::optional<std::string> point;
  std::optional<std::string> tolerance;
  bool nearest_rotation = false;
  bool json = false;
};

/// The object of `rotviz analyze --json` for these options (one FORM; `--then` factors are the CLI's) (UsageError naming the flag on bad input).
/// then_factors: the words of each factor after the first, as after each --then
/// ({"--axis=1,0,0", "--angle=90"}, …), for a product.
nlohmann::ordered_json analysis_json_for(const AnalyzeOptions& options,
                                         const std::vector<std::vector<std::string>>& then_factors = {});

}  // namespace rotviz::app
