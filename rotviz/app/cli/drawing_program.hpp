// SPDX-License-Identifier: MIT
#pragma once
/// rotviz is two programs, so that the commands that do not draw start at once. `rotviz` itself
/// holds only those (analyze, diff): it links no GL, and loads none of libOSMesa, libLLVM or
/// ImGui. Every other command line — render, animate, help, completion, a typo — goes to
/// `rotviz-draw`, the whole CLI, by execv(2) with the same arguments: the same process, exit
/// code and signals, and one parser that owns help, suggestions and the man page.
/// rotviz-draw lives at ROTVIZ_DRAW_RELATIVE from the directory of rotviz's own executable
/// (../lib/rotviz/rotviz-draw both in the build tree and in an install), so an installed tree
/// can be moved as a whole.

namespace rotviz::app {

/// True when the command line names, as its first word that is not an option, a command that
/// this program runs itself (see kCommandsWithoutGl in the .cpp).
bool runs_without_gl(int argc, char** argv);

/// Replaces this process by rotviz-draw with the same arguments. Returns only on failure, with
/// the exit code after printing the one-line error.
int exec_drawing_program(char** argv);

}  // namespace rotviz::app
