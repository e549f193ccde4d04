// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <array>
#include <string>
#include <cstdint>

#include "rotviz/render/gl/context.hpp"
#include "rotviz/render/gl/gl_objects.hpp"

namespace rotviz::render {
namespace {

TEST(OffscreenContext, IsCoreProfileAtLeast33WithFourSamples) {
  gl::OffscreenContext ctx;
  const gl::ContextInfo& info = ctx.info();
  EXPECT_TRUE(info.core_profile) << info.version;
  EXPECT_GE(info.major * 10 + info.minor, 33) << info.version;
  EXPECT_GE(info.max_samples, 4) << info.renderer;
  EXPECT_NE(info.version.find("Core Profile"), std::string::npos) << info.version;
}

TEST(OffscreenContext, MultisampledTargetHasFourSamples) {
  gl::OffscreenContext ctx;
  gl::RenderTarget target(64, 32, 4, gl::Depth::with_stencil);
  EXPECT_EQ(target.samples(), 4);
}

/// The colour a single-sample target reads back after a clear to `rgb`, with `ctx` current.
std::array<std::uint8_t, 4> cleared_pixel(gl::OffscreenContext& ctx, float r, float g, float b) {
  ctx.make_current();
  gl::RenderTarget target(4, 4, 0, gl::Depth::none);
  glBindFramebuffer(GL_FRAMEBUFFER, target.fbo());
  glViewport(0, 0, 4, 4);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::array<std::uint8_t, 4> px{};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return px;
}

// GL's entry points come from the current context's API (gl.hpp): a process that makes an EGL
// and an OSMesa context and takes turns between them draws with whichever is current.
TEST(OffscreenContext, EglAndOsmesaTakeTurnsInOneProcess) {
  if (gl::gl_apis_built() != "egl, osmesa") GTEST_SKIP() << "built with " << gl::gl_apis_built() << " only";
  gl::OffscreenContext egl(gl::GlApi::egl);
  gl::OffscreenContext osmesa(gl::GlApi::osmesa);
  using Px = std::array<std::uint8_t, 4>;
  EXPECT_EQ(cleared_pixel(egl, 1, 0, 0), (Px{255, 0, 0, 255}));
  EXPECT_EQ(cleared_pixel(osmesa, 0, 1, 0), (Px{0, 255, 0, 255}));
  EXPECT_EQ(cleared_pixel(egl, 0, 0, 1), (Px{0, 0, 255, 255}));
  EXPECT_EQ(cleared_pixel(osmesa, 1, 1, 0), (Px{255, 255, 0, 255}));
  // And the entry points are each API's own (glvnd's libGLdispatch for EGL, Mesa's libglapi
  // for OSMesa), not those of whichever context came first: on Mesa both reach the same
  // dispatch, on another EGL vendor only its own do.
  const auto library_of_glClear = [] {
    Dl_info info{};
    return dladdr(reinterpret_cast<void*>(glClear), &info) != 0 && info.dli_fname ? std::string(info.dli_fname) : "";
  };
  egl.make_current();
  const std::string from_egl = library_of_glClear();
  osmesa.make_current();
  const std::string from_osmesa = library_of_glClear();
  EXPECT_FALSE(from_egl.empty());
  EXPECT_NE(from_egl, from_osmesa);
  egl.release();
}

TEST(ShaderProgram, CompileFailureThrowsWithInfoLog) {
  gl::OffscreenContext ctx;
  const char* vs = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  const char* bad_fs = "#version 330 core\nout vec4 c;\nvoid main() { c = undeclared_thing; }\n";
  try {
    gl::ShaderProgram p("bad", vs, bad_fs);
    FAIL() << "a broken fragment shader compiled";
  } catch (const gl::GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fragment shader does not compile"), std::string::npos) << what;
    EXPECT_NE(what.find("undeclared_thing"), std::string::npos) << "no info log in: " << what;
  }
}

TEST(ShaderProgram, LinkFailureThrowsWithInfoLog) {
  gl::OffscreenContext ctx;
  // The stages disagree on the type of a varying: each compiles, the link fails.
  const char* vs = "#version 330 core\nout vec3 v_x;\n"
                   "void main() { v_x = vec3(1.0); gl_Position = vec4(0.0); }\n";
  const char* fs = "#version 330 core\nin vec4 v_x;\nout vec4 c;\nvoid main() { c = v_x; }\n";
  try {
    gl::ShaderProgram p("unlinked", vs, fs);
    FAIL() << "mismatched varyings linked";
  } catch (const gl::GlError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("program does not link"), std::string::npos) << what;
    EXPECT_NE(what.find("v_x"), std::string::npos) << "no info log in: " << what;
  }
}

TEST(ShaderProgram, UnknownUniformThrows) {
  gl::OffscreenContext ctx;
  const char* vs = "#version 330 core\nuniform float u_x;\nvoid main() { gl_Position = vec4(u_x); }\n";
  const char* fs = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  gl::ShaderProgram p("ok", vs, fs);
  EXPECT_GE(p.uniform("u_x"), 0);
  EXPECT_THROW(p.uniform("u_typo"), gl::GlError);
}

}  // namespace
}  // namespace rotviz::render
