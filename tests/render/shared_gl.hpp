// SPDX-License-Identifier: MIT
#pragma once
/// One Renderer and one Overlay for all the tests of an executable: a GL context and its
/// shaders cost more to make than most tests take.

#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"

namespace rotviz::render::testing {

inline gl::Renderer& shared_renderer() {
  static gl::Renderer r;
  return r;
}
/// Created after the renderer (first call after shared_renderer()), destroyed before it.
inline gl::Overlay& shared_overlay() {
  shared_renderer();
  static gl::Overlay o;
  return o;
}

}  // namespace rotviz::render::testing
