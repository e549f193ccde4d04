// SPDX-License-Identifier: MIT
#pragma once
/// Renderer: one GL context and its compiled shaders for a whole run — many figures and frames.
///
/// Per render():
///   build   FigureInput + FigureOptions → Figure (CPU: primitives in world space, camera, labels),
///           tessellated into triangle meshes (rotviz/render/gl/tessellate.hpp)
///   draw    4× MSAA framebuffer (RGBA8 + 32-bit float depth): clear, opaque geometry (depth write,
///           no blending; closed surfaces back-face culled, a user's mesh two-sided); bodies'
///           outlines, hidden parts thinner and lighter and drawn over the surface that hides
///           them: with translucent bodies cut on the CPU where a body surface hides them
///           (outline_visibility.hpp) and drawn as plain tubes (the seen ones per sample,
///           shaders/outline_front.frag; the hidden pen laid onto the hiding surface), else
///           (a body vertex behind the eye) against a depth-only pass of every body surface
///           (shaders/outline.frag); with opaque bodies by the stencil; then
///           translucency: D alone as one blended layer, or — when a translucent body is
///           drawn — the translucent triangles cut and ordered back to front by the BSP tree
///           (translucent_order.hpp) and blended in one pass, exact where translucent surfaces
///           cross; above set_bsp_budget triangles depth peeling front to back, per sample
///           (shaders/peel.frag), exact too
///   resolve a shader (shaders/resolve.frag: the mean of the samples) into a single-sample
///           framebuffer, of only the rectangle the figure's triangles can touch
///           (rotviz/render/gl/covered_region.hpp); the rest is cleared to the background, which is what
///           a full resolve would give there
///   overlay the optional OverlayPass, into the single-sample framebuffer
///   readback glReadPixels, rows top first (MESA_pack_invert, else flipped), alpha un-premultiplied
///   downsample when output.supersample > 1
/// Colours are blended premultiplied, so MSAA edges over a transparent background are right.
/// Gamma: palette colours are display (sRGB-encoded) values and shading multiplies them directly,
/// as REFERENCE.md and matplotlib do; no sRGB framebuffer is used, so the MSAA resolve averages
/// encoded values, while the supersampling downsample (rotviz/render/image/downsample.hpp) averages in
/// linear light.
/// Deterministic: the same inputs give identical pixels (llvmpipe, any LP_NUM_THREADS).

#include <functional>
#include <memory>

#include <Eigen/Core>

#include "rotviz/render/gl/context.hpp"
#include "rotviz/render/gl/translucent_order.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/image/image.hpp"

namespace rotviz::core {
struct RotationAnalysis;
}

namespace rotviz::render::gl {

/// Milliseconds spent in each stage of the last render() (context: creation in the constructor).
struct StageTimes {
  double context_ms = 0;
  double build_ms = 0;
  double draw_ms = 0;
  double overlay_ms = 0;
  double resolve_ms = 0;
  double readback_ms = 0;
  double downsample_ms = 0;
  double total_ms() const { return build_ms + draw_ms + overlay_ms + resolve_ms + readback_ms + downsample_ms; }
};

/// What an overlay pass sees. The single-sample framebuffer holding the resolved figure is
/// bound (ImGui anti-aliases its own shapes and glyphs: it is made for such targets), its
/// viewport set, depth test off, premultiplied blending on (glBlendFunc(GL_ONE,
/// GL_ONE_MINUS_SRC_ALPHA)). The pass may change GL state; the renderer resets what it needs.
struct OverlayFrame {
  const figure::Figure& figure;  ///< labels (3D anchors), camera (view_projection, to_pixel), palette, sizes
  int width;             ///< framebuffer pixels (output × supersample)
  int height;
};
using OverlayPass = std::function<void(const OverlayFrame&)>;

class Renderer {
 public:
  /// Creates the context and compiles the shaders; throws on failure.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The figure of `analysis` (must be a rotation) with the body drawn in `body_pose`
  /// (A for a still, A(t) for an animation frame).
  image::Image render(const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
               const Eigen::Matrix3d& body_pose, const OverlayPass& overlay = {});
  image::Image render(const figure::FigureInput& input, const figure::FigureOptions& options, const OverlayPass& overlay = {});

  /// The same, into `out`, reusing its memory when it already has the right size (animations:
  /// no page faults for a fresh frame buffer each frame).
  void render_into(image::Image& out, const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                   const Eigen::Matrix3d& body_pose, const OverlayPass& overlay = {});
  void render_into(image::Image& out, const figure::FigureInput& input, const figure::FigureOptions& options,
                   const OverlayPass& overlay = {});

  /// Draws a figure already built (by build(), or by hand: tests of exact compositing).
  void render_figure_into(image::Image& out, const figure::Figure& figure, const OverlayPass& overlay = {});

  /// The figure render() would draw (for label placement or inspection), without drawing it.
  figure::Figure build(const figure::FigureInput& input, const figure::FigureOptions& options);

  /// On: render() waits for the GL at the end of each stage (glFinish), so that last_times()
  /// splits a frame's time by stage (`rotviz render --times`, benchmarks). Off (the default):
  /// the stages are only submitted and llvmpipe draws each framebuffer's commands as one scene,
  /// each 64×64 tile while it is in the cache; last_times() then holds submit times, and the
  /// GL's work shows in the resolve and readback stages.
  void set_stage_timing(bool on) { stage_timing_ = on; }
  /// On (the default): the resolve copies only the rectangle the figure can touch and clears
  /// the rest. Off: the whole framebuffer is resolved — the same pixels (tests compare the two).
  void set_region_resolve(bool on) { region_resolve_ = on; }
  /// On (the default): with translucent bodies, the outlines are cut on the CPU where a body
  /// surface hides them (outline_visibility.hpp) and drawn without the hidden-line shader. Off:
  /// every piece goes through the per-sample shader (tests compare the two: they differ only
  /// at the cuts and where an oblique face let the shader hide a silhouette's inner half).
  void set_place_outlines(bool on) { place_outlines_ = on; }
  const StageTimes& last_times() const { return times_; }
  /// Translucent bodies are layered by the BSP tree (translucent_order.hpp) when they and D
  /// have at most this many triangles together, else by depth peeling (a user's large
  /// translucent mesh: the tree's build grows faster than the triangle count).
  void set_bsp_budget(std::size_t triangles) { bsp_budget_ = triangles; }
  static const std::size_t kDefaultBspBudget;  ///< measured: renderer.cpp, docs/raster-engine.md
  /// The BSP's triangles in and out of the last render; zero when it did not run.
  const TranslucentOrderStats& last_translucent_order() const { return order_stats_; }
  /// Depth-peeling passes of the last render (the last one found nothing to peel); 0 when the
  /// figure has no translucent body or the BSP layered it.
  int last_peel_layers() const { return peel_layers_; }
  /// The same stages in CPU time of the whole process (llvmpipe's threads included; so is any
  /// other thread of the process that runs meanwhile, e.g. animate's PNG writer): on a shared,
  /// loaded machine CPU time is the steadier measure.
  const StageTimes& last_cpu_times() const { return cpu_times_; }
  const ContextInfo& context_info() const;

 private:
  struct Gl;
  struct Frame;  // one figure's meshes and the choices its passes share (renderer.cpp)
  // The passes of render_figure_into, in their order.
  void draw_body_depth(const Frame& f);
  void draw_opaque(const Frame& f);
  void draw_outlines(const Frame& f);
  void draw_disc(const Frame& f);
  void draw_ordered(const Frame& f);
  void draw_peeled(const Frame& f);
  void resolve(const Frame& f);
  void draw_overlay(const Frame& f, const OverlayPass& overlay);
  void read_back(image::Image& img, const Frame& f);
  StageTimes times_, cpu_times_;
  bool stage_timing_ = false;
  int peel_layers_ = 0;
  std::size_t bsp_budget_ = kDefaultBspBudget;
  TranslucentOrderStats order_stats_;
  bool region_resolve_ = true;
  bool place_outlines_ = true;
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<Gl> gl_;  // destroyed before context_ (declared after it)
};

}  // namespace rotviz::render::gl
