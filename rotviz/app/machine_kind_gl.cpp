// SPDX-License-Identifier: MIT
// The renderer strings of a hash library's machine kind, read from a fresh OSMesa context
// (linked into rotviz-draw only: see machine_kind.hpp).
#include "rotviz/app/golden/machine_kind.hpp"
#include "rotviz/render/gl/context.hpp"

namespace rotviz::app {

GlStrings gl_renderer_strings() {
  render::gl::OffscreenContext context;
  return {context.info().renderer, context.info().version};
}

}  // namespace rotviz::app
