// SPDX-License-Identifier: MIT
/// OSMesa implementation of OffscreenContext: the only file that includes osmesa.h.
/// GL entry points: libOSMesa exports them directly; the rest of render/ declares them through
/// rotviz/render/gl/gl.hpp (<GL/glcorearb.h> with GL_GLEXT_PROTOTYPES) and links libOSMesa.

#include "rotviz/render/gl/context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#ifndef GL_CONTEXT_PROFILE_MASK
#define GL_CONTEXT_PROFILE_MASK 0x9126
#endif
#ifndef GL_CONTEXT_CORE_PROFILE_BIT
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#endif

namespace rotviz::render {

namespace {
/// OSMesa needs a colour buffer to make a context current; all real drawing goes to FBOs.
constexpr int kDummySize = 16;

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? std::string(s) : std::string();
}
}  // namespace

struct OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> dummy = std::vector<unsigned char>(kDummySize * kDummySize * 4);
  ~Impl() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx)
    throw std::runtime_error(
        "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core-profile context "
        "(is libosmesa6 with llvmpipe installed?)");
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
    throw std::runtime_error("OSMesa gave \"" + info_.version +
                             "\", not an OpenGL 3.3+ core-profile context");
}

OffscreenContext::~OffscreenContext() = default;

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->dummy.data(), GL_UNSIGNED_BYTE, kDummySize, kDummySize))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

}  // namespace rotviz::render
