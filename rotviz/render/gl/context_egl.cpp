// SPDX-License-Identifier: MIT
/// EGL's OffscreenContext, without a surface: a GPU's device (EGL_EXT_platform_device: NVIDIA's
/// headless EGL, Mesa's GPU drivers) when the EGL implementation lists one that is not a
/// software renderer, else Mesa's surfaceless platform (EGL_MESA_platform_surfaceless:
/// llvmpipe, the same rasteriser OSMesa runs). The only file that includes EGL's headers.
/// libEGL (glvnd's, ROTVIZ_EGL_LIBRARY) is opened on the first context, not linked: loading it
/// brings Mesa's EGL, its driver and libLLVM, which a process that never draws should not pay.

#define EGL_NO_X11 1
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotviz/render/gl/context.hpp"

namespace rotviz::render::gl {

namespace {

/// The EGL entry points rotviz calls, from libEGL opened once per process (never closed: the
/// driver it loads keeps process state until exit).
struct EglApi {
  PFNEGLQUERYSTRINGPROC QueryString;
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLGETERRORPROC GetError;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLMAKECURRENTPROC MakeCurrent;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
};

const EglApi& egl() {
  static const EglApi api = [] {
    void* lib = ::dlopen(ROTVIZ_EGL_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
    if (!lib)
      throw std::runtime_error(std::string("EGL: ") + ::dlerror() + " (Debian: libegl1 and libegl-mesa0)");
    const auto sym = [lib](const char* name) {
      void* f = ::dlsym(lib, name);
      if (!f) throw std::runtime_error(std::string("EGL: " ROTVIZ_EGL_LIBRARY " has no ") + name);
      return f;
    };
    return EglApi{reinterpret_cast<PFNEGLQUERYSTRINGPROC>(sym("eglQueryString")),
                  reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(sym("eglGetProcAddress")),
                  reinterpret_cast<PFNEGLGETERRORPROC>(sym("eglGetError")),
                  reinterpret_cast<PFNEGLINITIALIZEPROC>(sym("eglInitialize")),
                  reinterpret_cast<PFNEGLBINDAPIPROC>(sym("eglBindAPI")),
                  reinterpret_cast<PFNEGLCREATECONTEXTPROC>(sym("eglCreateContext")),
                  reinterpret_cast<PFNEGLMAKECURRENTPROC>(sym("eglMakeCurrent")),
                  reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(sym("eglDestroyContext"))};
  }();
  return api;
}

/// GL's entry points through EGL (glvnd's dispatch: any vendor's context).
void* gl_proc(const char* name) { return reinterpret_cast<void*>(egl().GetProcAddress(name)); }

bool has_word(const char* list, const char* word) {
  if (!list) return false;
  const std::size_t n = std::strlen(word);
  for (const char* p = std::strstr(list, word); p; p = std::strstr(p + 1, word))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

std::string egl_error(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(egl().GetError()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

struct EglContext : OffscreenContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext ctx = EGL_NO_CONTEXT;
  // The display is not terminated: an EGL display is process-wide (eglGetPlatformDisplay gives
  // the same one again), and eglTerminate unloads the DRI driver, whose never-freed process state
  // LeakSanitizer then reports from an unknown module, past any suppression (tests/lsan.supp).
  ~EglContext() override {
    if (display == EGL_NO_DISPLAY) return;
    egl().MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (ctx != EGL_NO_CONTEXT) egl().DestroyContext(display, ctx);
  }
  bool make_current() override { return egl().MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) == EGL_TRUE; }
  void release() override { egl().MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
  GetProcAddress get_proc() const override { return gl_proc; }
};

/// A GPU's EGL device, or EGL_NO_DISPLAY when there is none (or no device enumeration).
EGLDisplay gpu_display(const char* client_extensions) {
  if (!has_word(client_extensions, "EGL_EXT_device_enumeration") || !has_word(client_extensions, "EGL_EXT_platform_device"))
    return EGL_NO_DISPLAY;
  const auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl().GetProcAddress("eglQueryDevicesEXT"));
  const auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(egl().GetProcAddress("eglQueryDeviceStringEXT"));
  const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl().GetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !query_string || !get_display) return EGL_NO_DISPLAY;
  EGLint n = 0;
  if (!query_devices(0, nullptr, &n) || n <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(n));
  if (!query_devices(n, devices.data(), &n)) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < n; ++i) {
    // Mesa lists llvmpipe as a device too; surfaceless is its own platform.
    if (has_word(query_string(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
    const EGLDisplay d = get_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
    EGLint major = 0, minor = 0;
    if (d != EGL_NO_DISPLAY && egl().Initialize(d, &major, &minor)) return d;
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<OffscreenContext::Impl> OffscreenContext::make_egl(std::string& api) {
  const char* client = egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client) throw std::runtime_error(egl_error("no EGL implementation: eglQueryString"));
  auto c = std::make_unique<EglContext>();
  c->display = gpu_display(client);
  api = "EGL device";
  if (c->display == EGL_NO_DISPLAY) {
    if (!has_word(client, "EGL_MESA_platform_surfaceless"))
      throw std::runtime_error("EGL: neither a GPU device nor EGL_MESA_platform_surfaceless");
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl().GetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT");
    c->display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (c->display == EGL_NO_DISPLAY || !egl().Initialize(c->display, &major, &minor)) {
      c->display = EGL_NO_DISPLAY;
      throw std::runtime_error(egl_error("the surfaceless display: eglInitialize"));
    }
    api = "EGL surfaceless";
  }
  if (!has_word(egl().QueryString(c->display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
    throw std::runtime_error("EGL: the display has no EGL_KHR_surfaceless_context");
  if (!egl().BindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error("eglBindAPI(EGL_OPENGL_API)"));
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  // No config: every drawing goes to FBOs (EGL_KHR_no_config_context; Mesa and NVIDIA have it).
  c->ctx = egl().CreateContext(c->display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (c->ctx == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("eglCreateContext (OpenGL 3.3 core)"));
  return c;
}

}  // namespace rotviz::render::gl
