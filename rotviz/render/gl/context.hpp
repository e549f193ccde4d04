// SPDX-License-Identifier: MIT
#pragma once
/// OffscreenContext: an OpenGL ≥ 3.3 core-profile context with no window and no display.
///
/// The only implementation today is OSMesa (llvmpipe: "4.5 (Core Profile) Mesa 22.3.6"). Mesa
/// removed OSMesa in 25.1, so nothing outside rotviz/render/gl/context.cpp may know which API made the
/// context: a surfaceless EGL implementation can replace context.cpp without touching callers.
///
/// The context's own default framebuffer is a tiny dummy; all drawing goes to FBOs
/// (rotviz/render/gl/gl_objects.hpp). One context per thread; it is current on the creating thread.

#include <memory>
#include <string>

namespace rotviz::render {

struct ContextInfo {
  std::string version;    ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string renderer;   ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  int major = 0;          ///< GL_MAJOR_VERSION
  int minor = 0;          ///< GL_MINOR_VERSION
  bool core_profile = false;  ///< GL_CONTEXT_CORE_PROFILE_BIT set in GL_CONTEXT_PROFILE_MASK
  int max_samples = 0;        ///< GL_MAX_SAMPLES (llvmpipe: 4)
  int max_renderbuffer_size = 0;  ///< GL_MAX_RENDERBUFFER_SIZE
};

class OffscreenContext {
 public:
  /// Creates a core-profile context of at least version 3.3 and makes it current.
  /// Throws std::runtime_error naming what failed (no silent fallback to a compatibility
  /// profile or an older version).
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread. Throws if that fails.
  void make_current();

  const ContextInfo& info() const { return info_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ContextInfo info_;
};

}  // namespace rotviz::render
