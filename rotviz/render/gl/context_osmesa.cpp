// SPDX-License-Identifier: MIT
/// OSMesa's OffscreenContext: the only file that includes osmesa.h. OSMesa needs a colour
/// buffer to make a context current; all real drawing goes to FBOs. libOSMesa (ROTVIZ_OSMESA_LIBRARY)
/// is opened only when this context is chosen: `auto` prefers EGL, and libOSMesa brings libLLVM.

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "rotviz/render/gl/context.hpp"

namespace rotviz::render::gl {

namespace {
constexpr int kDummySize = 16;

/// The OSMesa entry points rotviz calls, from libOSMesa opened once per process (never closed).
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) CreateContextAttribs;
  decltype(&OSMesaMakeCurrent) MakeCurrent;
  decltype(&OSMesaDestroyContext) DestroyContext;
  decltype(&OSMesaGetProcAddress) GetProcAddress;
};

const OsmesaApi& osmesa() {
  static const OsmesaApi api = [] {
    void* lib = ::dlopen(ROTVIZ_OSMESA_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
    if (!lib) throw std::runtime_error(std::string("OSMesa: ") + ::dlerror() + " (Debian: libosmesa6)");
    const auto sym = [lib](const char* name) {
      void* f = ::dlsym(lib, name);
      if (!f) throw std::runtime_error(std::string("OSMesa: " ROTVIZ_OSMESA_LIBRARY " has no ") + name);
      return f;
    };
    return OsmesaApi{reinterpret_cast<decltype(&OSMesaCreateContextAttribs)>(sym("OSMesaCreateContextAttribs")),
                     reinterpret_cast<decltype(&OSMesaMakeCurrent)>(sym("OSMesaMakeCurrent")),
                     reinterpret_cast<decltype(&OSMesaDestroyContext)>(sym("OSMesaDestroyContext")),
                     reinterpret_cast<decltype(&OSMesaGetProcAddress)>(sym("OSMesaGetProcAddress"))};
  }();
  return api;
}

/// GL's entry points through OSMesa (Mesa's shared glapi dispatch).
void* gl_proc(const char* name) { return reinterpret_cast<void*>(osmesa().GetProcAddress(name)); }

struct OsmesaContext : OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> dummy = std::vector<unsigned char>(kDummySize * kDummySize * 4);
  ~OsmesaContext() override {
    if (ctx) osmesa().DestroyContext(ctx);
  }
  bool make_current() override {
    return osmesa().MakeCurrent(ctx, dummy.data(), GL_UNSIGNED_BYTE, kDummySize, kDummySize);
  }
  GetProcAddress get_proc() const override { return gl_proc; }
};
}  // namespace

std::unique_ptr<OffscreenContext::Impl> OffscreenContext::make_osmesa() {
  const int attribs[] = {OSMESA_FORMAT,        OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  const OsmesaApi& api = osmesa();  // throws first when libOSMesa is not installed
  auto c = std::make_unique<OsmesaContext>();
  c->ctx = api.CreateContextAttribs(attribs, nullptr);
  if (!c->ctx)
    throw std::runtime_error(
        "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core-profile context "
        "(is libosmesa6 with llvmpipe installed?)");
  return c;
}

}  // namespace rotviz::render::gl
