// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/renderer.hpp"

#include "rotviz/render/figure/lighting.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <numeric>
#include <optional>
#include <utility>
#include <variant>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/gl/covered_region.hpp"
#include "rotviz/render/image/downsample.hpp"
#include "rotviz/render/image/from_framebuffer.hpp"
#include "rotviz/render/image/outline.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/gl_objects.hpp"
#include "rotviz/render/gl/msaa_resolve.hpp"
#include "rotviz/render/gl/outline_visibility.hpp"
#include "rotviz/render/gl/shaders/shaders.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "rotviz/render/gl/translucent_order.hpp"

namespace rotviz::render::gl {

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

/// The light (render/figure/lighting.hpp) for the camera: the shader's u_light_dir.
glm::vec3 light_for(const figure::Camera& cam) { return figure::light_direction(cam); }

constexpr int kSamples = MsaaResolve::kSamples;
/// Depth peeling's layer limit: a ray through the standard body (box and fin) meets at most 4
/// of its faces, so a body, its ghost and D make at most 9 layers; a translucent user mesh may
/// have more, of which only the 16 nearest are drawn.
constexpr int kMaxPeelLayers = 16;
}  // namespace

/// Where the tree stops paying (bench/translucency_bench.cpp, 1280×720, a translucent user mesh
/// as the body): a BSP frame costs 0.30× a peeled one at 2k triangles, 0.96× at 5.7k, 4.1× at
/// 19k — the tree of a closed convex mesh degenerates into a list, its build quadratic.
const std::size_t Renderer::kDefaultBspBudget = 5000;

namespace {

/// Pixels around the projected figure resolved too: the rasteriser snaps vertices to a fixed-point
/// grid, covered_region works in float.
constexpr int kRegionMarginPx = 2;
/// The resolve's cells (covered_cells): a multiple of llvmpipe's 4×4 shading blocks; smaller
/// cells fit a figure closer, at more rectangles and more CPU to find them.
constexpr int kResolveCellPx = 16;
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

/// A mesh program's uniforms (mesh.vert + shade.glsl).
struct LitProgram {
  gl::ShaderProgram program;
  GLint u_view_proj, u_light_dir, u_view_dir, u_eye_pos, u_perspective, u_shading;
  LitProgram(const char* name, std::string_view version, std::string_view fragment)
      : program(name, shaders::mesh_vert, shaders::lit_fragment(version, fragment)),
        u_view_proj(program.uniform("u_view_proj")),
        u_light_dir(program.uniform("u_light_dir")),
        u_view_dir(program.uniform("u_view_dir")),
        u_eye_pos(program.uniform("u_eye_pos")),
        u_perspective(program.uniform("u_perspective")),
        u_shading(program.uniform("u_shading")) {}
  /// Uses the program and sets the camera's and the light's uniforms.
  void use(const figure::Camera& cam, const glm::mat4& vp) const {
    program.use();
    glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, &vp[0][0]);
    const glm::vec3 light = light_for(cam);
    glUniform3fv(u_light_dir, 1, &light[0]);
    glUniform3fv(u_view_dir, 1, &cam.to_eye[0]);
    glUniform3fv(u_eye_pos, 1, &cam.eye[0]);
    glUniform1i(u_perspective, cam.perspective ? 1 : 0);
    glUniform3f(u_shading, figure::kAmbient, figure::kDiffuse, figure::kSpecular);
  }
};

/// The unlit program (mesh.vert + flat.frag): only the view-projection.
struct FlatProgram {
  gl::ShaderProgram program;
  GLint u_view_proj;
  GLint u_no_sample = -1;  // FLAT_PER_SAMPLE only
  FlatProgram(const char* name, bool per_sample)
      : program(name, shaders::mesh_vert,
                std::string(per_sample ? "#version 400 core\n#define FLAT_PER_SAMPLE\n" : "#version 330 core\n") +
                    std::string(shaders::flat_frag)),
        u_view_proj(program.uniform("u_view_proj")) {
    if (per_sample) u_no_sample = program.uniform("u_no_sample");
  }
  void use(const glm::mat4& vp) const {
    program.use();
    glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, &vp[0][0]);
    if (u_no_sample >= 0) glUniform1i(u_no_sample, -1);
  }
};

/// Whether every vertex the triangles of indices [first, first + count) of `m` use is unlit.
bool unlit(const TriangleMesh& m, std::size_t first, std::size_t count) {
  for (std::size_t i = first; i < first + count; ++i)
    if (m.vertices[m.indices[i]].lit != 0.0f) return false;
  return true;
}
bool unlit(const TriangleMesh& m) { return unlit(m, 0, m.indices.size()); }

}  // namespace

struct Renderer::Gl {
  LitProgram mesh{"mesh", "330 core", shaders::mesh_frag};
  FlatProgram flat{"flat", false}, flat_per_sample{"flat_per_sample", true};
  // Depth peeling and the hidden-line pass read multisampled depth per sample (gl_SampleID:
  // GLSL 4.00); llvmpipe gives GL 4.5.
  LitProgram peel{"peel", "400 core", shaders::peel_frag};
  GLint u_opaque_depth = peel.program.uniform("u_opaque_depth");
  GLint u_prev_depth = peel.program.uniform("u_prev_depth");
  GLint u_first = peel.program.uniform("u_first");
  GLint u_back_alpha = peel.program.uniform("u_back_alpha");
  LitProgram outline{"outline", "400 core", shaders::outline_frag};
  LitProgram outline_front{"outline_front", "400 core", shaders::outline_front_frag};
  GLint u_no_sample = outline_front.program.uniform("u_no_sample");
  GLint u_body_depth = outline.program.uniform("u_body_depth");
  GLint u_hidden = outline.program.uniform("u_hidden");
  GLint u_bias = outline.program.uniform("u_bias");
  gl::ShaderProgram composite{"composite", shaders::resolve_vert,
                              std::string("#version 400 core\n") + std::string(shaders::composite_frag)};
  GLint u_layer = composite.uniform("u_layer");
  gl::VertexArray vao, no_attributes;
  gl::Query any_samples;
  MsaaResolve resolve;
  struct Buffers {
    gl::Buffer vbo, ibo;
    std::size_t vbo_bytes = 0, ibo_bytes = 0;
    GLsizei count = 0;  // indices uploaded
  };
  // One set per mesh of a frame: no overwrite of data in flight.
  Buffers opaque_buffers, two_sided_buffers, outline_buffers, outline_front_buffers, hidden_buffers, hidden_flat_buffers,
      body_depth_buffers,
      translucent_buffers, disc_buffers;
  std::optional<gl::RenderTarget> msaa, resolved;
  // Made when a figure first needs them: the nearest body surface (hidden lines); two peeled
  // layers (each reads the other's depth) and the accumulated translucency (depth peeling).
  std::optional<gl::RenderTarget> body_depth, layers[2], accum, opaque_depth;
  image::Image large;             // the framebuffer-sized image when supersampling
  std::vector<std::uint8_t> row;  // one row, for flipping in place (without MESA_pack_invert)
  bool pack_invert = has_extension("GL_MESA_pack_invert");
  std::optional<std::pair<figure::BodyKind, int>> cached_kind;  // kind and face grid
  figure::BodyGeometry cached_body;

  void ensure_targets(int w, int h) {
    if (msaa && msaa->width() == w && msaa->height() == h) return;
    msaa.reset();
    resolved.reset();
    body_depth.reset();
    layers[0].reset();
    layers[1].reset();
    accum.reset();
    opaque_depth.reset();
    msaa.emplace(w, h, kSamples, gl::Depth::with_stencil);
    resolved.emplace(w, h, 0, gl::Depth::none);
  }
  static void ensure(std::optional<gl::RenderTarget>& t, int w, int h, gl::Depth depth) {
    if (!t) t.emplace(w, h, kSamples, depth);
  }

  const figure::BodyGeometry& body_for(const figure::BodyOptions& o) {
    if (o.kind == figure::BodyKind::mesh) {  // the app's mesh may change between calls: never cached
      cached_kind.reset();
      cached_body = figure::mesh_body(o.mesh);
    } else if (cached_kind != std::pair(o.kind, figure::body_grid(o))) {
      cached_body = figure::make_body(o);
      cached_kind = std::pair(o.kind, figure::body_grid(o));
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

  /// Uploads `m` into `b` (drawn by draw(b), as often as needed).
  void upload(Buffers& b, const TriangleMesh& m) {
    b.count = static_cast<GLsizei>(m.indices.size());
    if (m.indices.empty()) return;
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo.id());
    upload(GL_ARRAY_BUFFER, m.vertices.data(), m.vertices.size() * sizeof(Vertex), b.vbo_bytes);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo.id());
    upload(GL_ELEMENT_ARRAY_BUFFER, m.indices.data(), m.indices.size() * sizeof(std::uint32_t), b.ibo_bytes);
  }

  /// The mesh program, or where every vertex drawn is unlit (`flat_colour`) the unlit one:
  /// the same pixels for less work per fragment.
  void use_shading(bool flat_colour, const figure::Camera& cam, const glm::mat4& vp) const {
    if (flat_colour) flat.use(vp);
    else mesh.use(cam, vp);
  }

  void draw(Buffers& b) { draw(b, 0, b.count); }
  /// Indices [first, first + count) of what `b` holds.
  void draw(Buffers& b, GLsizei first, GLsizei count) {
    if (count <= 0) return;
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo.id());
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, color)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, lit)));
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t)));
  }
  void draw(Buffers& b, const TriangleMesh& m) {
    glBindVertexArray(vao.id());
    upload(b, m);
    draw(b);
  }

  /// A multisampled texture on texture unit `unit`, for the program in use's sampler `loc`.
  static void bind_samples(int unit, GLuint texture, GLint loc) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
    glUniform1i(loc, unit);
  }
  /// Draws the multisampled colour texture `layer` per sample over the bound framebuffer with
  /// the blending set by the caller (the scissor box limits it).
  void composite_layer(GLuint layer) {
    composite.use();
    bind_samples(0, layer, u_layer);
    glBindVertexArray(no_attributes.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
};

/// The context current on this thread for one draw, and released after it, so that the renderer
/// can draw on whichever thread holds it next (the explorer's and the library's callers take turns).
/// Nested draws (render_into → render_figure_into) release only at the outermost one.
class CurrentContext {
 public:
  explicit CurrentContext(OffscreenContext& c) : context_(c), outermost_(depth_ == 0) {
    context_.make_current();
    ++depth_;
  }
  ~CurrentContext() {
    --depth_;
    if (outermost_) context_.release();
  }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

 private:
  OffscreenContext& context_;
  bool outermost_;
  static thread_local int depth_;
};
thread_local int CurrentContext::depth_ = 0;

Renderer::Renderer() {
  const auto t0 = Clock::now();
  context_ = std::make_unique<OffscreenContext>();
  if (context_->info().max_samples < kSamples)
    throw gl::GlError("the GL context offers " + std::to_string(context_->info().max_samples) +
                      " samples, the renderer needs " + std::to_string(kSamples));
  gl_ = std::make_unique<Gl>();
  gl::check("compiling the renderer's shaders");
  times_.context_ms = ms_since(t0);
  context_->release();  // each draw makes it current on its own thread (CurrentContext)
}

Renderer::~Renderer() {
  if (!context_) return;
  context_->make_current();
  gl_.reset();
  context_->release();
}

const ContextInfo& Renderer::context_info() const { return context_->info(); }

figure::Figure Renderer::build(const figure::FigureInput& input, const figure::FigureOptions& options) {
  figure::validate(options);
  return figure::build_figure(input, options, gl_->body_for(options.body));
}

image::Image Renderer::render(const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                       const Eigen::Matrix3d& body_pose, const OverlayPass& overlay) {
  return render(figure::figure_input(analysis, body_pose), options, overlay);
}

image::Image Renderer::render(const figure::FigureInput& input, const figure::FigureOptions& options, const OverlayPass& overlay) {
  image::Image out;
  render_into(out, input, options, overlay);
  return out;
}

void Renderer::render_into(image::Image& out, const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                           const Eigen::Matrix3d& body_pose, const OverlayPass& overlay) {
  render_into(out, figure::figure_input(analysis, body_pose), options, overlay);
}

void Renderer::render_into(image::Image& out, const figure::FigureInput& input, const figure::FigureOptions& options,
                           const OverlayPass& overlay) {
  const CurrentContext current(*context_);
  Stopwatch t;
  const figure::Figure fig = build(input, options);
  double build_ms = 0, build_cpu_ms = 0;
  t.stop(build_ms, build_cpu_ms);
  render_figure_into(out, fig, overlay);
  times_.build_ms += build_ms;
  cpu_times_.build_ms += build_cpu_ms;
}

/// One figure's meshes and the choices its passes share.
struct Renderer::Frame {
  const figure::Figure& fig;
  const RasterMeshes& meshes;
  int w, h;
  glm::mat4 vp;
  /// Translucent bodies are drawn (else D alone is one flat layer): layered by the BSP tree
  /// (`ordered`) or, above the budget, by depth peeling.
  bool translucent, ordered;
  /// Hidden lines: with only opaque bodies the stencil marks the samples where a body surface
  /// is front-most and the hidden pen is drawn there behind it (depth test GREATER) — no extra
  /// pass; with translucent bodies (not in the depth buffer) a depth-only pass of every body
  /// surface tells the outline's hidden parts from its visible ones (shaders/outline.frag).
  bool hidden_lines, stencil_hidden;
  /// The pixels the figure can touch (covered_cells; the whole framebuffer without the region
  /// resolve): only they are resolved — nothing outside them is drawn.
  std::vector<WindowRect> cells;
  bool whole() const { return cells.size() == 1 && cells[0] == WindowRect{0, 0, w, h}; }
  void clear_color() const {
    const glm::vec3 bg = fig.palette.background;
    if (fig.transparent_background) glClearColor(0, 0, 0, 0);
    else glClearColor(bg.r, bg.g, bg.b, 1.0f);
  }
};

namespace {
/// Frame::cells: the cells of every mesh drawn into the multisampled framebuffer, or (without
/// the region resolve, `region` false) the whole framebuffer.
std::vector<WindowRect> drawn_cells(const RasterMeshes& m, const glm::mat4& vp, int w, int h, bool region) {
  if (!region) return {{0, 0, w, h}};
  const TriangleMesh* drawn[] = {&m.opaque,         &m.opaque_two_sided,    &m.outline,     &m.outline_front,
                                 &m.outline_hidden, &m.outline_hidden_flat, &m.translucent, &m.plane_disc};
  return covered_cells(drawn, vp, w, h, kRegionMarginPx, kResolveCellPx);
}
}  // namespace

void Renderer::render_figure_into(image::Image& out, const figure::Figure& fig, const OverlayPass& overlay) {
  const CurrentContext current(*context_);
  const double context_ms = times_.context_ms;
  times_ = StageTimes{};
  cpu_times_ = StageTimes{};
  times_.context_ms = context_ms;

  Stopwatch t;
  const RasterMeshes meshes = tessellate(fig, place_outlines_);
  t.stop(times_.build_ms, cpu_times_.build_ms);

  const bool translucent = !meshes.translucent.indices.empty();
  const bool any_hidden = !meshes.outline_hidden.indices.empty();
  const bool any_unplaced = any_hidden || !meshes.outline.indices.empty();
  const Frame frame{fig,
                    meshes,
                    fig.camera.width,
                    fig.camera.height,
                    fig.camera.view_projection(),
                    translucent,
                    translucent && meshes.translucent.triangle_count() + meshes.plane_disc.triangle_count() <= bsp_budget_,
                    any_unplaced && translucent,
                    any_hidden && !translucent,
                    drawn_cells(meshes, fig.camera.view_projection(), fig.camera.width, fig.camera.height, region_resolve_)};
  gl_->ensure_targets(frame.w, frame.h);
  peel_layers_ = 0;
  order_stats_ = {};
  // State an overlay pass of the previous frame may have left (glClear and the resolve
  // obey the scissor test and the colour mask).
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glEnable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glClearDepth(1.0);

  if (frame.hidden_lines) draw_body_depth(frame);
  draw_opaque(frame);
  draw_outlines(frame);
  if (!frame.translucent) draw_disc(frame);
  else if (frame.ordered) draw_ordered(frame);
  else draw_peeled(frame);
  gl::check("drawing the figure");
  if (stage_timing_) glFinish();
  t.stop(times_.draw_ms, cpu_times_.draw_ms);

  resolve(frame);
  if (stage_timing_) glFinish();
  t.stop(times_.resolve_ms, cpu_times_.resolve_ms);

  if (overlay) {
    draw_overlay(frame, overlay);
    if (stage_timing_) glFinish();
    t.stop(times_.overlay_ms, cpu_times_.overlay_ms);
  }

  image::Image& img = fig.supersample > 1 ? gl_->large : out;
  read_back(img, frame);
  t.stop(times_.readback_ms, cpu_times_.readback_ms);

  if (fig.supersample > 1) {
    out = image::downsample_box_linear(img, fig.supersample);
    t.stop(times_.downsample_ms, cpu_times_.downsample_ms);
  }
}

/// The nearest body surface per sample, for telling an outline's hidden parts from its
/// visible ones: a depth-only pass of every Surface, two-sided.
void Renderer::draw_body_depth(const Frame& f) {
  gl_->ensure(gl_->body_depth, f.w, f.h, gl::Depth::float_texture);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->body_depth->fbo());
  glViewport(0, 0, f.w, f.h);
  glClear(GL_DEPTH_BUFFER_BIT);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDisable(GL_BLEND);
  gl_->mesh.use(f.fig.camera, f.vp);
  gl_->draw(gl_->body_depth_buffers, f.meshes.body_depth);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/// Clears the multisampled framebuffer and draws the opaque geometry into it.
void Renderer::draw_opaque(const Frame& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa->fbo());
  glViewport(0, 0, f.w, f.h);
  f.clear_color();
  glClearStencil(0);
  // Whole: llvmpipe clears a tile with a memset, a scissored clear draws a quad per sample
  // (tried over the resolve's cells: 0.7 ms a frame more).
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // Opaque geometry unblended: with alpha 1, blending ONE, ONE_MINUS_SRC_ALPHA writes the
  // source exactly (the 8-bit blend multiplies the destination by 1 − 255/255 = 0), so the
  // pixels are the same and llvmpipe skips reading and mixing four samples per fragment.
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  if (f.stencil_hidden) {  // body surfaces write 1 where they are front-most, the rest 0
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
  }
  // Closed surfaces with back faces culled (hidden behind their front faces anyway; llvmpipe
  // then sets up and bins half the triangles), the rest two-sided.
  const figure::Camera& cam = f.fig.camera;
  gl_->use_shading(unlit(f.meshes.opaque_two_sided), cam, f.vp);
  gl_->draw(gl_->two_sided_buffers, f.meshes.opaque_two_sided);
  glEnable(GL_CULL_FACE);
  glBindVertexArray(gl_->vao.id());
  gl_->upload(gl_->opaque_buffers, f.meshes.opaque);
  const std::size_t bodies = f.meshes.opaque_body_indices, rest = f.meshes.opaque.indices.size() - bodies;
  gl_->use_shading(unlit(f.meshes.opaque, 0, bodies), cam, f.vp);
  gl_->draw(gl_->opaque_buffers, 0, static_cast<GLsizei>(bodies));
  if (f.stencil_hidden) glStencilFunc(GL_ALWAYS, 0, 0xFF);
  gl_->use_shading(unlit(f.meshes.opaque, bodies, rest), cam, f.vp);
  gl_->draw(gl_->opaque_buffers, static_cast<GLsizei>(bodies), static_cast<GLsizei>(rest));
  glDisable(GL_CULL_FACE);
}

/// Outlines: their own tubes where no body surface is in front of them, the hidden pen's
/// where one is (shaders/outline.frag), both depth-tested against the rest of the scene.
void Renderer::draw_outlines(const Frame& f) {
  if (!f.meshes.outline_front.indices.empty()) {
    // The seen runs of outlines cut on the CPU (outline_visibility.hpp), per sample as the
    // hidden-line shader drew them, without its depth reads.
    if (unlit(f.meshes.outline_front)) {
      gl_->flat_per_sample.use(f.vp);
    } else {
      gl_->outline_front.use(f.fig.camera, f.vp);
      glUniform1i(gl_->u_no_sample, -1);
    }
    gl_->draw(gl_->outline_front_buffers, f.meshes.outline_front);
  }
  // Their hidden runs' pen, lying on the surface that hides it (flat colour: per pixel is per sample).
  gl_->use_shading(unlit(f.meshes.outline_hidden_flat), f.fig.camera, f.vp);
  gl_->draw(gl_->hidden_flat_buffers, f.meshes.outline_hidden_flat);
  if (f.hidden_lines) {
    gl_->outline.use(f.fig.camera, f.vp);
    Gl::bind_samples(0, gl_->body_depth->depth_texture(), gl_->u_body_depth);
    glUniform1f(gl_->u_bias, outline_depth_bias(f.fig));
    glUniform1i(gl_->u_hidden, 0);
    gl_->draw(gl_->outline_buffers, f.meshes.outline);
    glUniform1i(gl_->u_hidden, 1);
    gl_->draw(gl_->hidden_buffers, f.meshes.outline_hidden);
    return;
  }
  gl_->use_shading(unlit(f.meshes.outline), f.fig.camera, f.vp);
  gl_->draw(gl_->outline_buffers, f.meshes.outline);
  if (f.stencil_hidden) {  // the hidden pen behind the front-most body surface, over it
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    gl_->use_shading(unlit(f.meshes.outline_hidden), f.fig.camera, f.vp);
    gl_->draw(gl_->hidden_buffers, f.meshes.outline_hidden);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
  }
}

/// D alone: one flat translucent layer over the opaque scene (depth test, no depth write).
void Renderer::draw_disc(const Frame& f) {
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  gl_->use_shading(unlit(f.meshes.plane_disc), f.fig.camera, f.vp);
  gl_->draw(gl_->disc_buffers, f.meshes.plane_disc);
  glDepthMask(GL_TRUE);
}

/// Translucent bodies and D cut and painted back to front by the BSP tree
/// (translucent_order.hpp): one blended pass over the opaque scene, depth-tested, no depth
/// write; back faces' alpha is already in the vertices.
void Renderer::draw_ordered(const Frame& f) {
  const TranslucentPart glass[] = {{&f.meshes.translucent, f.meshes.back_alpha}, {&f.meshes.plane_disc, 1.0f}};
  const TriangleMesh sorted = back_to_front(glass, f.fig.camera, &order_stats_);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  gl_->use_shading(unlit(sorted), f.fig.camera, f.vp);
  gl_->draw(gl_->translucent_buffers, sorted);
  glDepthMask(GL_TRUE);
}

/// Depth peeling (Everitt 2001), front to back, per sample: layer k is the nearest
/// translucent fragment behind layer k − 1 and in front of the opaque scene; it goes under
/// the layers before it in `accum`, which goes over the opaque scene at the end. Exact
/// wherever translucent surfaces cross (each other, or D), whatever the triangles' order.
/// An occlusion query ends the loop at the first empty layer (kMaxPeelLayers at most).
void Renderer::draw_peeled(const Frame& f) {
  const int w = f.w, h = f.h;
  gl_->ensure(gl_->layers[0], w, h, gl::Depth::float_texture);
  gl_->ensure(gl_->layers[1], w, h, gl::Depth::float_texture);
  gl_->ensure(gl_->accum, w, h, gl::Depth::none);
  gl_->ensure(gl_->opaque_depth, w, h, gl::Depth::with_stencil_texture);
  // The opaque scene's depth as a texture, for the peel's per-sample compare (the figure's
  // own is a renderbuffer: an opaque-only figure pays for no copy).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->msaa->fbo());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->opaque_depth->fbo());
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const TriangleMesh* glass[] = {&f.meshes.translucent, &f.meshes.plane_disc};
  const WindowRect box = covered_region(glass, f.vp, w, h, kRegionMarginPx);
  // The accumulation cleared whole: a scissored clear of it left samples of a larger figure
  // before (tests/render/region_resolve_test.cpp SmallFigureAfterALargeOneIsTheSameAsAlone).
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->accum->fbo());
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(box.x, box.y, box.width, box.height);
  glBindVertexArray(gl_->vao.id());
  gl_->upload(gl_->translucent_buffers, f.meshes.translucent);
  gl_->upload(gl_->disc_buffers, f.meshes.plane_disc);
  for (int layer = 0; layer < kMaxPeelLayers; ++layer) {
    ++peel_layers_;
    const gl::RenderTarget& cur = *gl_->layers[layer % 2];
    const gl::RenderTarget& prev = *gl_->layers[(layer + 1) % 2];
    glBindFramebuffer(GL_FRAMEBUFFER, cur.fbo());
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    gl_->peel.use(f.fig.camera, f.vp);
    Gl::bind_samples(1, gl_->opaque_depth->depth_texture(), gl_->u_opaque_depth);
    Gl::bind_samples(2, prev.depth_texture(), gl_->u_prev_depth);
    glUniform1i(gl_->u_first, layer == 0 ? 1 : 0);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, gl_->any_samples.id());
    glUniform1f(gl_->u_back_alpha, f.meshes.back_alpha);
    gl_->draw(gl_->translucent_buffers);
    glUniform1f(gl_->u_back_alpha, 1.0f);  // D is open: both its sides are its front
    gl_->draw(gl_->disc_buffers);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint any = 0;
    glGetQueryObjectuiv(gl_->any_samples.id(), GL_QUERY_RESULT, &any);
    if (!any) break;
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->accum->fbo());
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);  // under: acc += (1 − acc.a) · layer
    gl_->composite_layer(cur.color_texture());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa->fbo());
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_->composite_layer(gl_->accum->color_texture());
  for (int unit : {2, 1, 0}) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  }
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
}

/// Resolves only the pixels the figure can touch — the cells of covered_cells, which leave out
/// most of the bounding box around a figure's diagonal lines and round disc —; the rest of the
/// single-sample target is the background, cleared there (a plain fill, against four samples
/// read per pixel). The clear colour is the MSAA clear's, so those pixels equal what a full
/// resolve gives.
void Renderer::resolve(const Frame& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolved->fbo());
  f.clear_color();
  if (!f.whole()) glClear(GL_COLOR_BUFFER_BIT);
  gl_->resolve(*gl_->msaa, gl_->resolved->fbo(), f.cells);
}

/// The overlay after the resolve, into the single-sample target: ImGui anti-aliases its own
/// shapes and glyphs for such a target, and its blending touches one sample per pixel, not four.
void Renderer::draw_overlay(const Frame& f, const OverlayPass& overlay) {
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolved->fbo());
  glViewport(0, 0, f.w, f.h);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  overlay(OverlayFrame{f.fig, f.w, f.h});
  gl::check("the overlay pass");
}

/// glReadPixels of the single-sample target into `img`, rows top first; a transparent
/// background's pixels un-premultiplied and given their rim (rotviz/render/image).
void Renderer::read_back(image::Image& img, const Frame& f) {
  const int w = f.w, h = f.h;
  if (img.width != w || img.height != h || img.rgba.size() != static_cast<std::size_t>(w) * h * 4) img = image::Image(w, h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->resolved->fbo());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL's row 0 is the bottom one: MESA_pack_invert has glReadPixels write the rows top first,
  // else they are flipped here.
  if (gl_->pack_invert) glPixelStorei(kPackInvertMesa, GL_TRUE);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  if (gl_->pack_invert) glPixelStorei(kPackInvertMesa, GL_FALSE);
  gl::check("reading back the image");
  if (!gl_->pack_invert) image::flip_rows(img, gl_->row);
  if (f.fig.transparent_background) {
    image::unpremultiply(img);
    // A rim in the theme's background colour, 1.5 output pixels: the light theme's dark lines
    // stay visible on a dark slide, the dark theme's light lines on a light one.
    const glm::vec3 bg = f.fig.palette.background;
    image::add_outline(img, {bg.r, bg.g, bg.b}, 1.5f * static_cast<float>(f.fig.supersample));
  }
}

}  // namespace rotviz::render::gl
