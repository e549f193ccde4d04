// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <ctime>
#include <numeric>
#include <optional>
#include <utility>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/gl/covered_region.hpp"
#include "rotviz/render/image/downsample.hpp"
#include "rotviz/render/image/outline.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/gl_objects.hpp"
#include "rotviz/render/gl/msaa_resolve.hpp"
#include "rotviz/render/gl/shaders/shaders.hpp"
#include "rotviz/render/gl/tessellate.hpp"

namespace rotviz::render {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
/// CPU time of the whole process (every thread: llvmpipe's rasterizer threads too), in ms.
double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
/// Wall and process CPU time of one stage.
struct Stopwatch {
  Clock::time_point wall = Clock::now();
  double cpu = process_cpu_ms();
  void stop(double& wall_ms, double& cpu_ms) {
    wall_ms = ms_since(wall);
    cpu_ms = process_cpu_ms() - cpu;
    wall = Clock::now();
    cpu = process_cpu_ms();
  }
};

/// REFERENCE.md's light, l = normalize(0.8, −0.3, 0.6) (towards the light) for the reference
/// camera (elev 15°, azim 20°), kept fixed relative to the camera: every view is lit like the
/// reference one, from the upper right front.
glm::vec3 light_for(const Camera& cam) {
  static const glm::vec3 in_camera = [] {
    const glm::vec3 l = glm::normalize(glm::vec3(0.8f, -0.3f, 0.6f));
    const glm::vec3 e = view_direction(20.0, 15.0);
    const glm::vec3 r = glm::normalize(glm::cross(glm::vec3(0, 0, 1), e));
    const glm::vec3 u = glm::cross(e, r);
    return glm::vec3(glm::dot(l, r), glm::dot(l, u), glm::dot(l, e));
  }();
  return glm::normalize(in_camera.x * cam.right + in_camera.y * cam.up + in_camera.z * cam.to_eye);
}

/// Shading constants: REFERENCE.md's s = 0.35 + 0.65 max(0, n·l), plus a faint highlight.
constexpr float kAmbient = 0.35f, kDiffuse = 0.65f, kSpecular = 0.10f;
constexpr int kSamples = MsaaResolve::kSamples;
/// Pixels around the projected figure resolved too: the rasteriser snaps vertices to a fixed-point
/// grid, covered_region works in float.
constexpr int kRegionMarginPx = 2;
/// GL_MESA_pack_invert's pname (glext.h has it only with the extension's own header section).
constexpr GLenum kPackInvertMesa = 0x8758;

bool has_extension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

}  // namespace

struct Renderer::Gl {
  gl::ShaderProgram mesh{"mesh", shaders::mesh_vert, shaders::mesh_frag};
  GLint u_view_proj = mesh.uniform("u_view_proj");
  GLint u_light_dir = mesh.uniform("u_light_dir");
  GLint u_view_dir = mesh.uniform("u_view_dir");
  GLint u_eye_pos = mesh.uniform("u_eye_pos");
  GLint u_perspective = mesh.uniform("u_perspective");
  GLint u_shading = mesh.uniform("u_shading");
  gl::VertexArray vao;
  MsaaResolve resolve;
  struct Buffers {
    gl::Buffer vbo, ibo;
    std::size_t vbo_bytes = 0, ibo_bytes = 0;
  } opaque_buffers, translucent_buffers;  // one set per pass: no overwrite of data in flight
  std::optional<gl::RenderTarget> msaa, resolved;
  Image large;                    // the framebuffer-sized image when supersampling
  std::vector<std::uint8_t> row;  // one row, for flipping in place (without MESA_pack_invert)
  bool pack_invert = has_extension("GL_MESA_pack_invert");
  std::optional<std::pair<BodyKind, int>> cached_kind;  // kind and face grid
  BodyGeometry cached_body;

  void ensure_targets(int w, int h) {
    if (msaa && msaa->width() == w && msaa->height() == h) return;
    msaa.reset();
    resolved.reset();
    msaa.emplace(w, h, kSamples, true);
    resolved.emplace(w, h, 0, false);
  }

  const BodyGeometry& body_for(const BodyOptions& o) {
    if (o.kind == BodyKind::mesh) {  // the app's mesh may change between calls: never cached
      cached_kind.reset();
      cached_body = mesh_body(o.mesh);
    } else if (cached_kind != std::pair(o.kind, body_grid(o))) {
      cached_body = make_body(o);
      cached_kind = std::pair(o.kind, body_grid(o));
    }
    return cached_body;
  }

  /// Buffers only grow (by 1.5×): no reallocation, and no fresh pages to fault in, per frame.
  static void upload(GLenum target, const void* data, std::size_t bytes, std::size_t& capacity) {
    if (bytes > capacity) {
      capacity = std::max(bytes, capacity + capacity / 2);
      glBufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
  }

  void draw(Buffers& b, const TriangleMesh& m, const std::vector<std::uint32_t>& indices) {
    if (indices.empty()) return;
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo.id());
    upload(GL_ARRAY_BUFFER, m.vertices.data(), m.vertices.size() * sizeof(Vertex), b.vbo_bytes);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo.id());
    upload(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * sizeof(std::uint32_t), b.ibo_bytes);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, color)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, lit)));
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  }
};

Renderer::Renderer() {
  const auto t0 = Clock::now();
  context_ = std::make_unique<OffscreenContext>();
  if (context_->info().max_samples < kSamples)
    throw gl::GlError("the GL context offers " + std::to_string(context_->info().max_samples) +
                      " samples, the renderer needs " + std::to_string(kSamples));
  gl_ = std::make_unique<Gl>();
  gl::check("compiling the renderer's shaders");
  times_.context_ms = ms_since(t0);
}

Renderer::~Renderer() {
  if (context_) context_->make_current();
  gl_.reset();
}

const ContextInfo& Renderer::context_info() const { return context_->info(); }

Figure Renderer::build(const FigureInput& input, const FigureOptions& options) {
  validate(options);
  return build_figure(input, options, gl_->body_for(options.body));
}

Image Renderer::render(const core::RotationAnalysis& analysis, const FigureOptions& options,
                       const Eigen::Matrix3d& body_pose, const OverlayPass& overlay) {
  return render(figure_input(analysis, body_pose), options, overlay);
}

Image Renderer::render(const FigureInput& input, const FigureOptions& options, const OverlayPass& overlay) {
  Image out;
  render_into(out, input, options, overlay);
  return out;
}

void Renderer::render_into(Image& out, const core::RotationAnalysis& analysis, const FigureOptions& options,
                           const Eigen::Matrix3d& body_pose, const OverlayPass& overlay) {
  render_into(out, figure_input(analysis, body_pose), options, overlay);
}

void Renderer::render_into(Image& out, const FigureInput& input, const FigureOptions& options,
                           const OverlayPass& overlay) {
  context_->make_current();
  const double context_ms = times_.context_ms;
  times_ = StageTimes{};
  cpu_times_ = StageTimes{};
  times_.context_ms = context_ms;

  Stopwatch t;
  const Figure fig = build(input, options);
  const RasterMeshes meshes = tessellate(fig);
  const TriangleMesh translucent = translucent_in_draw_order(meshes, fig.camera);
  t.stop(times_.build_ms, cpu_times_.build_ms);

  const int w = fig.camera.width, h = fig.camera.height;
  gl_->ensure_targets(w, h);
  // State an overlay pass of the previous frame may have left (glClear and the resolve
  // obey the scissor test and the colour mask).
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  const glm::mat4 vp = fig.camera.view_projection();
  const WindowRect full{0, 0, w, h};
  const TriangleMesh* drawn[] = {&meshes.opaque, &meshes.opaque_two_sided, &translucent};
  const WindowRect region = region_resolve_ ? covered_region(drawn, vp, w, h, kRegionMarginPx) : full;

  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa->fbo());
  glViewport(0, 0, w, h);
  const glm::vec3 bg = fig.palette.background;
  if (fig.transparent_background) glClearColor(0, 0, 0, 0);
  else glClearColor(bg.r, bg.g, bg.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  gl_->mesh.use();
  glUniformMatrix4fv(gl_->u_view_proj, 1, GL_FALSE, &vp[0][0]);
  const glm::vec3 light = light_for(fig.camera);
  glUniform3fv(gl_->u_light_dir, 1, &light[0]);
  glUniform3fv(gl_->u_view_dir, 1, &fig.camera.to_eye[0]);
  glUniform3fv(gl_->u_eye_pos, 1, &fig.camera.eye[0]);
  glUniform1i(gl_->u_perspective, fig.camera.perspective ? 1 : 0);
  glUniform3f(gl_->u_shading, kAmbient, kDiffuse, kSpecular);

  // Opaque geometry unblended: with alpha 1, blending ONE, ONE_MINUS_SRC_ALPHA writes the
  // source exactly (the 8-bit blend multiplies the destination by 1 − 255/255 = 0), so the
  // pixels are the same and llvmpipe skips reading and mixing four samples per fragment.
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  // Closed surfaces with back faces culled (hidden behind their front faces anyway; llvmpipe
  // then sets up and bins half the triangles), the rest two-sided. The two-sided part (only an
  // opaque user mesh) borrows the translucent pass's buffers: llvmpipe reads vertices and
  // indices when the draw is issued, so their re-upload below does not wait for it.
  gl_->draw(gl_->translucent_buffers, meshes.opaque_two_sided, meshes.opaque_two_sided.indices);
  glEnable(GL_CULL_FACE);
  gl_->draw(gl_->opaque_buffers, meshes.opaque, meshes.opaque.indices);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  gl_->draw(gl_->translucent_buffers, translucent, translucent.indices);
  glDepthMask(GL_TRUE);
  gl::check("drawing the figure");
  if (stage_timing_) glFinish();
  t.stop(times_.draw_ms, cpu_times_.draw_ms);

  // Resolve only the pixels the figure can touch; the rest of the single-sample target is the
  // background, cleared there (a plain fill, against four samples read per pixel). The clear
  // colour is the MSAA clear's, so those pixels equal what a full resolve gives.
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolved->fbo());
  if (region != full) glClear(GL_COLOR_BUFFER_BIT);
  gl_->resolve(*gl_->msaa, gl_->resolved->fbo(), region);
  if (stage_timing_) glFinish();
  t.stop(times_.resolve_ms, cpu_times_.resolve_ms);

  // The overlay after the resolve, into the single-sample target: ImGui anti-aliases its own
  // shapes and glyphs for such a target, and its blending touches one sample per pixel, not four.
  if (overlay) {
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolved->fbo());
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    overlay(OverlayFrame{fig, w, h});
    gl::check("the overlay pass");
    if (stage_timing_) glFinish();
    t.stop(times_.overlay_ms, cpu_times_.overlay_ms);
  }

  Image& img = fig.supersample > 1 ? gl_->large : out;
  if (img.width != w || img.height != h || img.rgba.size() != static_cast<std::size_t>(w) * h * 4) img = Image(w, h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->resolved->fbo());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL's row 0 is the bottom one: MESA_pack_invert has glReadPixels write the rows top first,
  // else they are flipped here.
  if (gl_->pack_invert) glPixelStorei(kPackInvertMesa, GL_TRUE);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  if (gl_->pack_invert) glPixelStorei(kPackInvertMesa, GL_FALSE);
  gl::check("reading back the image");
  if (!gl_->pack_invert) {
    const std::size_t row_bytes = static_cast<std::size_t>(w) * 4;
    gl_->row.resize(row_bytes);
    for (int y = 0; y < h / 2; ++y) {
      std::uint8_t* top = img.rgba.data() + static_cast<std::size_t>(y) * row_bytes;
      std::uint8_t* bottom = img.rgba.data() + static_cast<std::size_t>(h - 1 - y) * row_bytes;
      std::copy_n(top, row_bytes, gl_->row.data());
      std::copy_n(bottom, row_bytes, top);
      std::copy_n(gl_->row.data(), row_bytes, bottom);
    }
  }
  if (fig.transparent_background) {  // premultiplied → straight alpha
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
      const unsigned a = img.rgba[i + 3];
      if (a == 0 || a == 255) continue;
      for (int c = 0; c < 3; ++c)
        img.rgba[i + c] = static_cast<std::uint8_t>(std::min(255u, (img.rgba[i + c] * 255u + a / 2) / a));
    }
    // A rim in the theme's background colour, 1.5 output pixels: the light theme's dark lines
    // stay visible on a dark slide, the dark theme's light lines on a light one.
    const glm::vec3 bg = fig.palette.background;
    add_outline(img, {bg.r, bg.g, bg.b}, 1.5f * static_cast<float>(fig.supersample));
  }
  t.stop(times_.readback_ms, cpu_times_.readback_ms);

  if (fig.supersample > 1) {
    out = downsample_box_linear(img, fig.supersample);
    t.stop(times_.downsample_ms, cpu_times_.downsample_ms);
  }
}

}  // namespace rotviz::render
