// SPDX-License-Identifier: MIT
/// OffscreenContext's choice of API and what it reports; the APIs themselves are in
/// context_egl.cpp and context_osmesa.cpp (each compiled only when its library was found).

#include "rotviz/render/gl/context.hpp"

#include <cstdlib>
#include <stdexcept>

#include "rotviz/render/gl/gl.hpp"

#ifndef GL_CONTEXT_PROFILE_MASK
#define GL_CONTEXT_PROFILE_MASK 0x9126
#endif
#ifndef GL_CONTEXT_CORE_PROFILE_BIT
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#endif

namespace rotviz::render::gl {

namespace {
std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? std::string(s) : std::string();
}
}  // namespace

std::optional<GlApi> parse_gl_api(std::string_view name) {
  if (name == "auto") return GlApi::automatic;
  if (name == "egl") return GlApi::egl;
  if (name == "osmesa") return GlApi::osmesa;
  return std::nullopt;
}

GlApi gl_api_from_env() {
  const char* v = std::getenv("ROTVIZ_GL");
  if (!v || !*v) return GlApi::automatic;
  if (const auto api = parse_gl_api(v)) return *api;
  throw std::runtime_error("ROTVIZ_GL=" + std::string(v) + ": not one of auto, egl, osmesa");
}

std::string gl_apis_built() {
  std::string s;
#ifdef ROTVIZ_HAVE_EGL
  s += "egl";
#endif
#ifdef ROTVIZ_HAVE_OSMESA
  s += s.empty() ? "osmesa" : ", osmesa";
#endif
  return s;
}

OffscreenContext::OffscreenContext(GlApi api) {
  if (api == GlApi::egl) {
    impl_ = make_egl(info_.api);
  } else if (api == GlApi::osmesa) {
    impl_ = make_osmesa();
    info_.api = "OSMesa";
  } else {
    try {
      impl_ = make_egl(info_.api);
    } catch (const std::runtime_error&) {  // no EGL here (or not built): OSMesa, or both errors
      try {
        impl_ = make_osmesa();
        info_.api = "OSMesa";
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("no OpenGL context: EGL failed, and ") + e.what());
      }
    }
  }
  make_current();

  info_.version = gl_string(GL_VERSION);
  info_.renderer = gl_string(GL_RENDERER);
  GLint v = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &v);
  info_.major = v;
  glGetIntegerv(GL_MINOR_VERSION, &v);
  info_.minor = v;
  v = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &v);
  info_.core_profile = (v & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  glGetIntegerv(GL_MAX_SAMPLES, &v);
  info_.max_samples = v;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &v);
  info_.max_renderbuffer_size = v;
  if (info_.major * 10 + info_.minor < 33 || !info_.core_profile)
    throw std::runtime_error(info_.api + " gave \"" + info_.version + "\", not an OpenGL 3.3+ core-profile context");
}

OffscreenContext::~OffscreenContext() = default;

void OffscreenContext::make_current() {
  if (!impl_->make_current()) throw std::runtime_error(info_.api + ": making the context current failed");
  if (const std::string missing = load_gl_functions(impl_->get_proc()); !missing.empty())
    throw std::runtime_error(info_.api + " has no " + missing);
}

void OffscreenContext::release() { impl_->release(); }

#ifndef ROTVIZ_HAVE_EGL
std::unique_ptr<OffscreenContext::Impl> OffscreenContext::make_egl(std::string&) {
  throw std::runtime_error("EGL: this rotviz was built without it (CMake ROTVIZ_EGL)");
}
#endif
#ifndef ROTVIZ_HAVE_OSMESA
std::unique_ptr<OffscreenContext::Impl> OffscreenContext::make_osmesa() {
  throw std::runtime_error("OSMesa: this rotviz was built without it (CMake ROTVIZ_OSMESA)");
}
#endif

}  // namespace rotviz::render::gl
