// SPDX-License-Identifier: MIT
// In the rotviz program, which links no GL: the command lines that need the renderer strings
// run in rotviz-draw (drawing_program.cpp), so reaching this is a bug, reported as one.
#include <stdexcept>

#include "rotviz/app/golden/machine_kind.hpp"

namespace rotviz::app {

GlStrings gl_renderer_strings() {
  throw std::logic_error("internal: the GL renderer strings are read by rotviz-draw, not by rotviz");
}

}  // namespace rotviz::app
