// SPDX-License-Identifier: MIT
#pragma once
/// The one GL context of a process and what lives in it: the renderer (its compiled shaders) and
/// the ImGui overlay. `rotviz render` and `animate` draw with it, and so does the Python module
/// for every figure of a notebook (python/module.cpp), so a process never makes a second context.

#include <mutex>

#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"

namespace rotviz::app {

struct GlSession {
  render::gl::Renderer renderer;
  render::gl::Overlay overlay;  // after the renderer: its GL objects go before the context
};

/// The session, created on first use (throws if the context cannot be made; the next call tries
/// again). It lives until the process exits and is never destroyed: at exit Mesa tears itself down.
/// One thread draws at a time: hold gl_mutex() while using it.
GlSession& gl_session();
std::mutex& gl_mutex();

}  // namespace rotviz::app
