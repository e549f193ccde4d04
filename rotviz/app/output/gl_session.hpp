// SPDX-License-Identifier: MIT
#pragma once
/// The one GL context of a process and what lives in it: the renderer (its compiled shaders) and
/// the ImGui overlay. `rotviz render` and `animate` draw with it, and so does the Python module
/// for every figure of a notebook (python/module.cpp), so a process never makes a second context.

#include <mutex>
#include <thread>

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

/// Makes the session on another thread while the caller reads its input: opening Mesa (with the
/// libLLVM under llvmpipe) and compiling the shaders is most of a still's start-up, and needs
/// nothing of the figure. gl_session() waits for it through gl_mutex(). A failure there is
/// dropped, for the caller's own gl_session() to report (it tries again). Joins on destruction.
class EarlyGlSession {
 public:
  explicit EarlyGlSession(bool wanted);
  ~EarlyGlSession();
  EarlyGlSession(const EarlyGlSession&) = delete;
  EarlyGlSession& operator=(const EarlyGlSession&) = delete;

 private:
  std::thread thread_;
};

}  // namespace rotviz::app
