// SPDX-License-Identifier: MIT
/// OSMesa's OffscreenContext: the only file that includes osmesa.h. OSMesa needs a colour
/// buffer to make a context current; all real drawing goes to FBOs.

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "rotviz/render/gl/context.hpp"

namespace rotviz::render::gl {

namespace {
constexpr int kDummySize = 16;

struct OsmesaContext : OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> dummy = std::vector<unsigned char>(kDummySize * kDummySize * 4);
  ~OsmesaContext() override {
    if (ctx) OSMesaDestroyContext(ctx);
  }
  bool make_current() override {
    return OSMesaMakeCurrent(ctx, dummy.data(), GL_UNSIGNED_BYTE, kDummySize, kDummySize);
  }
};
}  // namespace

std::unique_ptr<OffscreenContext::Impl> OffscreenContext::make_osmesa() {
  const int attribs[] = {OSMESA_FORMAT,        OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  auto c = std::make_unique<OsmesaContext>();
  c->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!c->ctx)
    throw std::runtime_error(
        "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core-profile context "
        "(is libosmesa6 with llvmpipe installed?)");
  return c;
}

}  // namespace rotviz::render::gl
