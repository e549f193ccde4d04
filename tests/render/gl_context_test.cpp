// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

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
