// SPDX-License-Identifier: MIT
/// MsaaResolve (rotviz/render/gl/msaa_resolve.hpp) gives the pixels glBlitFramebuffer's resolve gives:
/// slanted triangles of several colours and alphas are drawn into a 4× multisampled target, which
/// is then resolved both ways. The edges make pixels whose samples differ, so a resolve that took
/// one sample, or weighted them wrongly, fails; so does one that wrote outside its region.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "rotviz/render/gl/context.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/gl_objects.hpp"
#include "rotviz/render/gl/msaa_resolve.hpp"

namespace rotviz::render {
namespace {

constexpr const char* kVert = R"(#version 330 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_color;
out vec4 v_color;
void main() { v_color = a_color; gl_Position = vec4(a_position, 0.0, 1.0); })";
constexpr const char* kFrag = R"(#version 330 core
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; })";

constexpr int kW = 97, kH = 61;  // odd sizes: nothing lines up with llvmpipe's tiles

struct Fixture {
  gl::OffscreenContext context;
  gl::ShaderProgram program{"flat", kVert, kFrag};
  gl::RenderTarget msaa{kW, kH, gl::MsaaResolve::kSamples, gl::Depth::none};
  gl::MsaaResolve resolve;

  Fixture() {
    // x, y, r, g, b, a: three overlapping slanted triangles, one translucent.
    const std::vector<float> v = {-0.9f, -0.8f, 1, 0, 0, 1,   0.7f, -0.3f, 1, 0, 0, 1,   -0.2f, 0.9f, 1, 0, 0, 1,
                                  -0.5f, 0.6f,  0, 0, 1, 1,   0.95f, 0.8f, 0, 0, 1, 1,   0.3f, -0.95f, 0, 0, 1, 1,
                                  -1.0f, 0.1f,  0, 1, 0, 0.5f, 0.4f, 0.35f, 0, 1, 0, 0.5f, 0.1f, -0.6f, 0, 1, 0, 0.5f};
    gl::VertexArray vao;
    gl::Buffer vbo;
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(2 * sizeof(float)));
    glBindFramebuffer(GL_FRAMEBUFFER, msaa.fbo());
    glViewport(0, 0, kW, kH);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    program.use();
    glDrawArrays(GL_TRIANGLES, 0, 9);
    glDisable(GL_BLEND);
    gl::check("drawing the test triangles");
  }

  /// The resolved picture, by glBlitFramebuffer or by MsaaResolve (into a target cleared black).
  std::vector<std::uint8_t> resolved(bool by_blit, const gl::WindowRect& region) {
    gl::RenderTarget out(kW, kH, 0, gl::Depth::none);
    glBindFramebuffer(GL_FRAMEBUFFER, out.fbo());
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    if (by_blit) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa.fbo());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, out.fbo());
      const int x1 = region.x + region.width, y1 = region.y + region.height;
      glBlitFramebuffer(region.x, region.y, x1, y1, region.x, region.y, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    } else {
      resolve(msaa, out.fbo(), region);
    }
    std::vector<std::uint8_t> rgba(std::size_t{kW} * kH * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, out.fbo());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    gl::check("reading the resolved picture");
    return rgba;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

/// Pixels that are neither the background nor one of the flat colours: where samples differ.
int mixed_pixels(const std::vector<std::uint8_t>& rgba) {
  int n = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (rgba[i + c] != 0 && rgba[i + c] != 255 && rgba[i + c] != 127 && rgba[i + c] != 128) {
        ++n;
        break;
      }
  return n;
}

TEST(MsaaResolve, GivesTheBlitsPixels) {
  const gl::WindowRect all{0, 0, kW, kH};
  const auto blit = fixture().resolved(true, all);
  const auto shader = fixture().resolved(false, all);
  EXPECT_GT(mixed_pixels(blit), 50) << "the picture must have anti-aliased edges for the test to mean anything";
  EXPECT_EQ(blit, shader);
}

TEST(MsaaResolve, WritesOnlyItsRegion) {
  const gl::WindowRect part{13, 7, 41, 29};
  const auto blit = fixture().resolved(true, part);
  const auto shader = fixture().resolved(false, part);
  EXPECT_EQ(blit, shader);
  const auto whole = fixture().resolved(false, gl::WindowRect{0, 0, kW, kH});
  EXPECT_NE(whole, shader) << "outside the region the target must keep its black";
}

TEST(MsaaResolve, AnEmptyRegionWritesNothing) {
  const auto none = fixture().resolved(false, gl::WindowRect{});
  EXPECT_EQ(none, std::vector<std::uint8_t>(none.size(), 0));
}

}  // namespace
}  // namespace rotviz::render
