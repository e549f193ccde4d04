// SPDX-License-Identifier: MIT
#pragma once
/// Each subcommand registers its flags on the root CLI11 app. When the user selects it, its
/// callback stores in `action` the work to run, which returns the process exit code.

#include <functional>

namespace CLI {
class App;
}

namespace rotviz::app {

using Action = std::function<int()>;

void register_analyze(CLI::App& root, Action& action);
/// For `rotviz analyze FORM --then FORM …`: keeps the words after the first --then for analyze's
/// factors and returns the argc that CLI11 should parse (argc itself for anything else).
int split_analyze_sequence(int argc, char** argv);
void register_render(CLI::App& root, Action& action);  // rotviz/app/figures/render_command.cpp
void register_diff(CLI::App& root, Action& action);  // rotviz/app/golden/diff_command.cpp
void register_animate(CLI::App& root, Action& action);  // rotviz/app/figures/animate_command.cpp
void register_scene(CLI::App& root, Action& action);  // rotviz/app/figures/scene_command.cpp
void register_golden(CLI::App& root, Action& action);  // rotviz/app/golden/command.cpp
void register_explore(CLI::App& root, Action& action);  // rotviz/app/explore/explore_command.cpp

}  // namespace rotviz::app
