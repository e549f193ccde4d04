// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz scene FIG`: the scene text that remakes a figure from what the figure recorded — its
/// scene text and the flags it was drawn with (rotviz/app/flags/recorded.hpp). The figure flags
/// become the scene keys they override, so that `rotviz scene fig.png | rotviz render - -o again.png`
/// draws the same pixels without any flag.

#include <string>

namespace rotviz::app {

/// `scene_text` unchanged when `flags_text` holds no figure flag (only -o, --quiet, --times or
/// the scene files); otherwise the scene re-written by toml++ with the flags' values in place of
/// the keys they override (comments are not kept; a first comment line names the flags). A flag
/// that would be refused now (another version's) is a UsageError naming it.
std::string remake_scene_text(const std::string& scene_text, const std::string& flags_text);

}  // namespace rotviz::app
