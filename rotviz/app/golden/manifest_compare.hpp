// SPDX-License-Identifier: MIT
#pragma once
/// Comparing an animation's manifest.json with its golden (rotviz/app/figures/animate_command.cpp writes
/// it): what the animation is, not how it was made. Compared: every key of "settings" (frame
/// count, fps, path, easing, compare, orbit, stages, size, supersample), whether it is complete,
/// and every frame's index, file, u, t, phi_t, A_t, azimuth_deg, stage and compare_phi_t, numbers
/// to 1e-9 (the manifest prints doubles in full; a golden made on another machine kind may differ
/// in the last bits of a libm result). Not compared: the rotviz version, the scene's file name and
/// text (a comment or a moved file changes no picture), the selection and "resumed".

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rotviz::app {

/// The differences, each one short phrase ("frame count 60, actual 48", "frames[3].phi_t
/// 0.5236, actual 0.5411"); empty when they match. At most `limit` phrases and a last
/// "… and N more differences".
std::vector<std::string> compare_manifests(const nlohmann::json& expected, const nlohmann::json& actual,
                                           std::size_t limit = 8);

}  // namespace rotviz::app
