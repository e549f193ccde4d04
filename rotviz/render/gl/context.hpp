// SPDX-License-Identifier: MIT
#pragma once
/// OffscreenContext: an OpenGL ≥ 3.3 core-profile context with no window and no display.
///
/// Two APIs make it (GPU when there is one, CPU always), each built when its library is found (CMake ROTVIZ_EGL,
/// ROTVIZ_OSMESA): EGL — a GPU through EGL_EXT_platform_device when one is there, else
/// EGL_MESA_platform_surfaceless (llvmpipe) — in context_egl.cpp, and OSMesa (removed from Mesa
/// in 25.1) in context_osmesa.cpp. Nothing else knows which API made the context; on llvmpipe
/// both draw the same pixels. `auto` prefers EGL and falls back to OSMesa.
///
/// Without a surface (EGL) or with a tiny dummy one (OSMesa), all drawing goes to FBOs
/// (rotviz/render/gl/gl_objects.hpp). One context per thread; it is current on the creating thread.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace rotviz::render::gl {

/// Which API makes the context: `--gl auto|egl|osmesa`, or the environment's ROTVIZ_GL.
enum class GlApi { automatic, egl, osmesa };
/// "auto", "egl" or "osmesa"; nullopt for anything else.
std::optional<GlApi> parse_gl_api(std::string_view name);
/// ROTVIZ_GL's choice (unset or empty: automatic); throws std::runtime_error naming a bad value.
GlApi gl_api_from_env();
/// The APIs this build has, e.g. "egl, osmesa".
std::string gl_apis_built();

struct ContextInfo {
  std::string api;        ///< what made the context: "EGL device", "EGL surfaceless" or "OSMesa"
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
  /// profile or an older version; `automatic` falls back from EGL to OSMesa only).
  explicit OffscreenContext(GlApi api = gl_api_from_env());
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread. Throws if that fails.
  void make_current();
  /// Makes no context current on the calling thread, so that another thread may make this one
  /// current: EGL refuses a context that is current on another thread (EGL_BAD_ACCESS).
  void release();

  const ContextInfo& info() const { return info_; }

  /// One API's context (context_egl.cpp, context_osmesa.cpp).
  struct Impl {
    virtual ~Impl() = default;
    virtual bool make_current() = 0;
    virtual void release() {}  // OSMesa binds per thread and needs no release
    /// The API's lookup of GL entry points (eglGetProcAddress, OSMesaGetProcAddress), which
    /// make_current() points rotviz/render/gl/gl.hpp's functions at.
    using GetProcAddress = void* (*)(const char* name);
    virtual GetProcAddress get_proc() const = 0;
  };

 private:
  /// The contexts this build can make; each throws std::runtime_error naming what failed.
  static std::unique_ptr<Impl> make_egl(std::string& api);
  static std::unique_ptr<Impl> make_osmesa();
  std::unique_ptr<Impl> impl_;
  ContextInfo info_;
};

}  // namespace rotviz::render::gl
