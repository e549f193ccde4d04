// SPDX-License-Identifier: MIT
/// Back-face culling of a figure's `opaque` mesh removes only triangles its front faces hide:
/// drawn as the renderer draws it (4× MSAA, depth test, the mesh shader), with GL_CULL_FACE on
/// and off, the pictures are the same but for a few single samples on silhouettes. There a
/// front and a back face share an edge, and a sample exactly on it (llvmpipe snaps vertices
/// and samples to 1/256 px, so it happens) belongs to one of them by the fill rule; or a sample
/// just inside the fold has both at the same 24-bit depth and LEQUAL keeps the later one. Either
/// way one sample of four moves to the other side of the silhouette: a pixel changes by at most
/// a quarter of the contrast. The test can fail: an open tube culled shows through its far
/// side, whole pixels at a time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "rotviz/render/gl/context.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/gl_objects.hpp"
#include "rotviz/render/gl/shaders/shaders.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render {
namespace {

/// The renderer's opaque pass, alone: one mesh into a multisampled target, resolved and read.
class OpaquePass {
 public:
  std::vector<std::uint8_t> draw(const gl::TriangleMesh& m, const figure::Camera& cam, bool cull) {
    const int w = cam.width, h = cam.height;
    gl::RenderTarget msaa(w, h, 4, gl::Depth::with_stencil), resolved(w, h, 0, gl::Depth::none);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa.fbo());
    glViewport(0, 0, w, h);
    glClearColor(1, 1, 1, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    if (cull) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);
    program_.use();
    const glm::mat4 vp = cam.view_projection();
    glUniformMatrix4fv(program_.uniform("u_view_proj"), 1, GL_FALSE, &vp[0][0]);
    const glm::vec3 light = glm::normalize(cam.to_eye + 0.8f * cam.right + 0.5f * cam.up);
    glUniform3fv(program_.uniform("u_light_dir"), 1, &light[0]);
    glUniform3fv(program_.uniform("u_view_dir"), 1, &cam.to_eye[0]);
    glUniform3fv(program_.uniform("u_eye_pos"), 1, &cam.eye[0]);
    glUniform1i(program_.uniform("u_perspective"), cam.perspective ? 1 : 0);
    glUniform3f(program_.uniform("u_shading"), 0.35f, 0.65f, 0.1f);
    gl::VertexArray vao;
    gl::Buffer vbo, ibo;
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(gl::Vertex)), m.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(gl::Vertex));
    const auto attribute = [&](GLuint i, GLint n, std::size_t offset) {
      glEnableVertexAttribArray(i);
      glVertexAttribPointer(i, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
    };
    attribute(0, 3, offsetof(gl::Vertex, position));
    attribute(1, 3, offsetof(gl::Vertex, normal));
    attribute(2, 4, offsetof(gl::Vertex, color));
    attribute(3, 1, offsetof(gl::Vertex, lit));
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CULL_FACE);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa.fbo());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.fbo());
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved.fbo());
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    gl::check("the opaque pass");
    return rgba;
  }

 private:
  gl::OffscreenContext context_;
  gl::ShaderProgram program_{"mesh", gl::shaders::mesh_vert, gl::shaders::lit_fragment("330 core", gl::shaders::mesh_frag)};
};

OpaquePass& pass() {
  static OpaquePass p;
  return p;
}

struct Difference {
  std::size_t pixels = 0;  ///< pixels that differ at all
  int max_delta = 0;       ///< largest difference of a channel, levels
};
Difference difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Difference d;
  for (std::size_t i = 0; i < a.size(); i += 4) {
    int m = 0;
    for (std::size_t c = 0; c < 4; ++c) m = std::max(m, std::abs(int(a[i + c]) - int(b[i + c])));
    d.pixels += m > 0;
    d.max_delta = std::max(d.max_delta, m);
  }
  return d;
}

/// What moving single samples across silhouettes can do: one pixel in 10⁴ (the figures below
/// show 5–15 of 0.23–0.92 M), none by more than one sample's share of the full range.
constexpr double kMaxShare = 1e-4;
constexpr int kOneSample = 255 / 4 + 1;

std::size_t drawn_pixels(const std::vector<std::uint8_t>& a) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); i += 4) n += a[i] != 255 || a[i + 1] != 255 || a[i + 2] != 255;
  return n;
}

TEST(CullPixels, CullingTheFigureMovesOnlySilhouetteSamples) {
  struct Case {
    const char* name;
    figure::FigureOptions options;
  };
  std::vector<Case> cases;
  figure::FigureOptions all;  // every element, opaque standard body and ghost with outlines
  all.show.frame = all.show.fixed_point = all.show.point = all.show.path = true;
  all.show.right_angle = all.show.projections = all.show.eigenbasis = all.show.rhombus = true;
  all.body.opacity = all.body.ghost_opacity = 1.0f;
  all.body.edges = true;
  all.output.width = 640;
  all.output.height = 360;
  cases.push_back({"every element", all});
  figure::FigureOptions reference = testing::reference_options();
  cases.push_back({"reference", reference});
  figure::FigureOptions thick = all;  // fat tubes, seen from below: the caps and joints fill the frame
  thick.style.line_width_px = 14.0f;
  thick.camera.elevation_deg = -50.0;
  thick.camera.azimuth_deg = 160.0;
  cases.push_back({"thick lines from below", thick});
  figure::FigureOptions persp = all;
  persp.camera.projection = figure::Projection::perspective;
  persp.camera.elevation_deg = 70.0;
  persp.style.line_width_px = 6.0f;
  cases.push_back({"perspective from above", persp});
  const core::RotationAnalysis a = testing::reference_analysis();
  const Eigen::Matrix3d half = core::rotation_from_axis_angle(*a.axis, 0.5 * *a.angle_rad);
  for (const Case& c : cases) {
    figure::FigureInput in = figure::figure_input(a, half);
    const figure::Figure fig = figure::build_figure(in, c.options, figure::make_body(c.options.body));
    const gl::RasterMeshes meshes = gl::tessellate(fig);
    const auto off = pass().draw(meshes.opaque, fig.camera, false);
    const auto on = pass().draw(meshes.opaque, fig.camera, true);
    EXPECT_GT(drawn_pixels(on), off.size() / 4 / 50) << c.name << ": nothing drawn?";
    const Difference d = difference(off, on);
    EXPECT_LE(static_cast<double>(d.pixels), kMaxShare * static_cast<double>(off.size() / 4)) << c.name;
    EXPECT_LE(d.max_delta, kOneSample) << c.name;
  }
}

TEST(CullPixels, CullingAnOpenTubeShowsThroughIt) {
  // The same check on a tube without caps, seen along its axis: culled, its far inside is gone.
  figure::FigureOptions o = testing::reference_options();
  o.output.width = 320;
  o.output.height = 180;
  const figure::Figure fig = figure::build_figure(figure::figure_input(testing::reference_analysis(), testing::reference_matrix()), o,
                                  figure::make_body(o.body));
  const glm::vec3 d = fig.camera.to_eye, u = fig.camera.right, v = fig.camera.up;
  const float r = 20.0f * fig.camera.world_per_pixel;
  gl::TriangleMesh tube;
  for (int end = 0; end < 2; ++end)
    for (int i = 0; i < 12; ++i) {
      const float t = 6.2831853f * static_cast<float>(i) / 12.0f;
      const glm::vec3 dir = std::cos(t) * u + std::sin(t) * v;
      // Tilted a little, so the inside shows.
      tube.add_vertex((end ? 0.4f : -0.4f) * (d + 0.2f * u) + r * dir, dir, glm::vec4(0.2f, 0.3f, 0.8f, 1.0f));
    }
  for (std::uint32_t i = 0; i < 12; ++i) {
    const std::uint32_t j = (i + 1) % 12;
    tube.add_triangle(i, j, 12 + j);
    tube.add_triangle(i, 12 + j, 12 + i);
  }
  const auto off = pass().draw(tube, fig.camera, false);
  const auto on = pass().draw(tube, fig.camera, true);
  const Difference diff = difference(off, on);
  EXPECT_GT(static_cast<double>(diff.pixels), kMaxShare * static_cast<double>(off.size() / 4));
  EXPECT_GT(diff.max_delta, kOneSample);
}

}  // namespace
}  // namespace rotviz::render
