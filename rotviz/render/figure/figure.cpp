// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/figure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/color_science.hpp"
#include "rotviz/render/figure/geometry.hpp"
#include "rotviz/render/figure/labels.hpp"
#include "rotviz/render/figure/visibility.hpp"

namespace rotviz::render::figure {

namespace {

/// Lengths below this (relative to the scene size) are "zero": the arrow is not drawn
/// (d⁻ at φ = 0, d⁺ at φ = π with v₀ in D, v₀* with v₀ on the axis).
constexpr float kTinyRelative = 1e-5f;

/// Opacity factor of the inside (back faces) of a translucent body. At 1 a translucent body is
/// two full layers deep and looks muddy; at 0.4 it reads as one tinted solid whose far walls
/// still show.
constexpr float kBackFaceAlpha = 0.4f;
/// Body outlines (the textbooks' line conventions, body() below): silhouettes stronger than inner
/// edges; hidden parts lighter and thinner. Factors of the body's edge width (0.42 × a vector's,
/// 1.26 px at the default 3 px): no stroke under ~1.1 px, which 4× MSAA draws dotted.
constexpr float kSilhouetteWidth = 1.9f, kCreaseWidth = 1.2f, kHiddenWidth = 0.75f;
constexpr float kHiddenLighten = 0.2f;

/// A label's ink against the theme's background: 7:1 (WCAG AAA), so that the measured 4.5:1 (AA) holds with the halo's
/// edge, which lets a little of the figure through (measured in the layout report).
constexpr double kLabelInkContrast = 7.0;

/// The right-angle mark's smallest side, pixels at a 3 px line width.
constexpr float kRightAngleMinPx = 10.0f;


glm::vec4 opaque(glm::vec3 c) { return {c, 1.0f}; }

/// An output-pixel size: the given one, or `fallback` at a 720 px smaller side, scaled with the
/// smaller side (a tall 400×1200 figure is sized like a 400 px tall one), at least `minimum`.
float out_px(const std::optional<float>& v, float fallback, const OutputOptions& out, float minimum) {
  return v ? *v : std::max(minimum, fallback * static_cast<float>(std::min(out.width, out.height)) / 720.0f);
}

bool is_identity(const glm::mat3& m) {
  float e = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) e = std::max(e, std::abs(m[c][r] - (c == r ? 1.0f : 0.0f)));
  return e < 1e-6f;
}

/// v turned by `angle` about the unit axis `axis` (Rodrigues' formula).
glm::vec3 rotate_about(glm::vec3 v, glm::vec3 axis, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  return c * v + s * glm::cross(axis, v) + (1.0f - c) * glm::dot(axis, v) * axis;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

/// The panel's text at scale 1 (a 720 px tall image), its em in px, and its distance from the
/// picture's edges.
constexpr float kPanelEmPx = 15.0f;
constexpr float kPanelEdgePx = 12.0f;
/// At 16:9 and wider (panel_area_share's wide case) the text is asked this much larger: a slide's
/// panel is read from afar, and the 12 % share and the figure's 75 % still bound it.
constexpr float kWideTextBoost = 1.25f;
/// The figure's content box must fill this share of the image's width or height: the picture is
/// the figure, not its margins.
constexpr float kContentShare = 0.75f;

Eigen::Matrix3d to_eigen(const glm::mat3& m) {
  Eigen::Matrix3d a;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) a(r, c) = m[c][r];
  return a;
}

/// The panel the reserve must hold: the still's, and for an animation frame its extras with the
/// widest numbers (frame 999/999) and a timeline (whose caption lines are always reserved).
PanelContent reserve_content(const FigureOptions& o, const FigureInput& in) {
  const core::RotationAnalysis a =
      in.analysis ? *in.analysis
                  : core::analyze(to_eigen(in.matrix), in.v0 ? std::optional<Eigen::Vector3d>(Eigen::Vector3d(in.v0->x, in.v0->y, in.v0->z))
                                                            : std::nullopt);
  PanelExtras x;
  if (in.motion) {
    x.t = 0.5;
    x.angle_t_rad = a.angle_rad.value_or(0.0);
    x.frame_index = 999;
    x.frame_count = 1000;
    x.pose = a.matrix;
    x.progress = 0.5;
    x.path_name = "Cayley-linear";
    if (in.motion->compare_pose) {
      x.compare_angle_rad = x.angle_t_rad;
      x.compare_name = "Cayley-linear";
    }
  }
  return build_panel(a, x, o);
}

/// The reserve's spare room around the panel it was measured for: an animation frame's names
/// and signs may set a few pixels wider than the reserve's.
constexpr float kReserveSpareEm = 0.5f;

}  // namespace

std::optional<PanelPlacement> overlay_panel_placement(const FigureOptions& o, const FigureInput& in, float figure_aspect) {
  if (!o.overlay.enabled) return std::nullopt;
  const float aspect = std::clamp(figure_aspect, 0.05f, 20.0f);
  const float ss = static_cast<float>(o.output.supersample);
  const float W = static_cast<float>(o.output.width) * ss, H = static_cast<float>(o.output.height) * ss;
  const PanelContent content = reserve_content(o, in);
  PanelStyle base;
  base.theme = o.style.theme;
  base.arc = make_palette(o.style).arc;
  base.typeface = o.style.label_typeface;
  // The size wanted: ∝ the smaller side, never under the legible minimum.
  const float em_min = kMinTextPx * ss;
  const float wide = W >= 1.5f * H ? kWideTextBoost : 1.0f;
  const float em_max = std::max(std::min(W, H) / 720.0f * o.overlay.scale * kPanelEmPx * wide, em_min);
  const float margin = static_cast<float>(std::clamp(o.camera.margin, 0.0, 0.45)) * std::min(W, H);
  const auto edge_of = [&](float em) { return std::round(kPanelEdgePx * em / kPanelEmPx); };
  const auto fits = [&](glm::vec2 sz, float em) {
    const float e = edge_of(em), spare = std::round(kReserveSpareEm * em);
    const float w = sz.x + spare, h = sz.y + spare;
    if (w + 2.0f * e > W || h + 2.0f * e > H) return false;
    if (w * h > panel_area_share(W, H) * W * H) return false;
    // The figure (its width / height: `aspect`) as large as it fits in the band beside or
    // below the panel, its margin off each side: does it fill kContentShare of W or H?
    const auto fills = [&](float bw, float bh) {
      const float fh = std::min((bw - 2.0f * margin) / aspect, bh - 2.0f * margin);
      return fh > 0.0f && (fh * aspect >= kContentShare * W || fh >= kContentShare * H);
    };
    return fills(W - w - e, H) || fills(W, H - h - e);
  };
  // An animation asks again every frame with the same panel: the choice is kept (a few layouts
  // tried per size), by everything it depends on.
  std::string key = std::to_string(W) + 'x' + std::to_string(H) + ' ' + std::to_string(std::lround(aspect * 1000.0f)) + ' ' +
                    std::to_string(em_max) + ' ' + std::to_string(margin) + ' ' + base.typeface + ' ' +
                    std::to_string(static_cast<int>(base.theme));
  for (const PanelRow& r : content.rows) {
    key += '|' + std::to_string(static_cast<int>(r.kind));
    for (const PanelRow& g : r.group.empty() ? std::vector<PanelRow>{r} : r.group) {
      for (const Span& x : g.lead) key += x.text;
      for (const Span& x : g.value) key += x.text;
      for (const std::string& m : g.matrix) key += m;
      key += g.note;
    }
  }
  static std::mutex cache_mutex;
  static std::map<std::string, std::optional<PanelStyle>> cache;
  std::optional<PanelStyle> style;
  {
    const std::lock_guard lock(cache_mutex);
    if (const auto it = cache.find(key); it != cache.end()) style = it->second;
  }
  if (!style) {
    style = choose_panel_style(content, base, em_max, em_min, fits);
    const std::lock_guard lock(cache_mutex);
    if (cache.size() >= 64) cache.clear();
    cache[key] = style;
  }
  if (!style) return std::nullopt;
  const glm::vec2 size = layout_panel(content, *style).size + std::round(kReserveSpareEm * style->em_px);
  const float edge = edge_of(style->em_px);
  const bool left = o.overlay.corner == Corner::top_left || o.overlay.corner == Corner::bottom_left;
  const bool top = o.overlay.corner == Corner::top_left || o.overlay.corner == Corner::top_right;
  PanelPlacement p;
  p.scale = style->em_px / kPanelEmPx;
  p.style = *style;
  p.edge = edge;
  p.box.min.x = left ? 0.0f : W - edge - size.x;
  p.box.max.x = left ? edge + size.x : W;
  p.box.min.y = top ? 0.0f : H - edge - size.y;
  p.box.max.y = top ? edge + size.y : H;
  return p;
}

PanelLayout place_panel(const Figure& fig, const PanelContent& content) {
  PanelLayout l = layout_panel(content, fig.panel_style.value_or(PanelStyle{}));
  if (!fig.panel_reserve) return l;
  const PixelRect& r = *fig.panel_reserve;
  const float W = static_cast<float>(fig.camera.width), H = static_cast<float>(fig.camera.height);
  // In the reserve's corner of the picture, the edge's distance from both sides.
  const bool left = r.min.x <= 0.0f, top = r.min.y <= 0.0f;
  const float e = fig.panel_edge;
  l.translate(glm::vec2(left ? e : std::round(W - e - l.size.x), top ? e : std::round(H - e - l.size.y)));
  return l;
}

std::optional<PixelRect> overlay_panel_reserve(const FigureOptions& o, const FigureInput& in) {
  const auto p = overlay_panel_placement(o, in);
  return p ? std::optional<PixelRect>(p->box) : std::nullopt;
}

bool overlay_panel_left_out(const FigureOptions& o, const FigureInput& in) {
  return o.overlay.enabled && !overlay_panel_placement(o, in);
}

void validate(const FigureOptions& o) {
  const OutputOptions& out = o.output;
  require(out.width >= 1 && out.width <= 8192, "output.width must be in 1..8192, got " + std::to_string(out.width));
  require(out.height >= 1 && out.height <= 8192, "output.height must be in 1..8192, got " + std::to_string(out.height));
  require(out.supersample >= 1 && out.supersample <= 4,
          "output.supersample must be in 1..4, got " + std::to_string(out.supersample));
  require(out.width * out.supersample <= 8192 && out.height * out.supersample <= 8192,
          "output.width/height × output.supersample must be ≤ 8192");
  require(o.body.scale > 0.0f, "body.scale must be > 0");
  require(o.body.opacity > 0.0f && o.body.opacity <= 1.0f, "body.opacity must be in (0, 1]");
  require(o.body.ghost_opacity > 0.0f && o.body.ghost_opacity <= 1.0f, "body.ghost_opacity must be in (0, 1]");
  require(o.camera.fov_deg > 0.0 && o.camera.fov_deg < 120.0, "camera.fov_deg must be in (0, 120)");
  require(o.camera.margin >= 0.0 && o.camera.margin < 0.45, "camera.margin must be in [0, 0.45)");
  require(!o.camera.distance || *o.camera.distance > 0.0, "camera.distance must be > 0");
  require(std::isfinite(o.camera.azimuth_deg) && std::isfinite(o.camera.elevation_deg),
          "camera.azimuth_deg and camera.elevation_deg must be finite");
  require(!o.style.line_width_px || (*o.style.line_width_px > 0.0f && *o.style.line_width_px <= 64.0f),
          "style.line_width_px must be in (0, 64]");
  require(!o.style.label_font_px || (*o.style.label_font_px >= 4.0f && *o.style.label_font_px <= 512.0f),
          "style.label_font_px must be in [4, 512]");
  require(o.overlay.scale > 0.0f, "overlay.scale must be > 0");
}

namespace {

constexpr float kTwoPi = 6.2831853f;

/// One figure under construction: what exists for this rotation and the moment drawn, the
/// sizes from pixels, and one small function per element. Each element function appends its
/// primitives and labels in drawing order.
class Builder {
 public:
  Builder(const FigureInput& in, const FigureOptions& o, const BodyGeometry& body, Figure& fig)
      : in_(in), o_(o), show_(o.show), body_(body), fig_(fig), pal_(fig.palette) {
    scale_ = o.body.scale;
    const float body_r = body.radius * scale_;
    has_point_ = in.v0.has_value();
    const float point_r = has_point_ ? glm::length(*in.v0) : 0.0f;
    scene_r_ = std::max({body_r, point_r, has_point_ ? 0.5f * glm::length(*in.d_plus) : 0.0f, 1e-3f});
    tiny_ = kTinyRelative * scene_r_;
    has_axis_ = in.axis.has_value() && in.angle_rad.has_value();
    omega_ = has_axis_ ? *in.axis : glm::vec3(0, 0, 1);
    plane_r_ = 1.25f * scene_r_;
    axis_half_ = 1.12f * plane_r_;
    triad_len_ = 0.45f * scene_r_;
    axis_tail_ = axis_tail();
    // The moment drawn: A itself (a still) or A(t) (an animation frame). v₁, d±, v₁* and the
    // arc follow body_pose in a frame; the camera frames the whole motion.
    v1_ = in.v1, d_plus_ = in.d_plus, d_minus_ = in.d_minus, v1_star_ = in.v1_star;
    if (in.motion && has_point_) {
      v1_ = in.body_pose * *in.v0;
      d_plus_ = *v1_ + *in.v0;
      d_minus_ = *v1_ - *in.v0;
      if (in.v1_star) v1_star_ = *v1_ - glm::dot(*v1_, omega_) * omega_;
    }
    u_plane_ = has_point_ && nonzero(in.v0_star) ? glm::normalize(*in.v0_star) : any_perpendicular(omega_);
    w_plane_ = glm::cross(omega_, u_plane_);
    phi_whole_ = in.angle_rad.value_or(0.0f);
    phi_ = in.motion ? in.motion->angle_rad : phi_whole_;  // the angle drawn: φ, or φ(t) in a frame
  }

  /// The camera, fitted to the skeleton of everything that is drawn; then the sizes from pixels.
  void frame_camera() {
    const std::vector<glm::vec3> skeleton = skeleton_points();
    const int W = o_.output.width * o_.output.supersample, H = o_.output.height * o_.output.supersample;
    if (o_.overlay.enabled) {
      // The panel's place and style, for a figure of the shape this one has on screen.
      const Camera free = make_camera(o_.camera, skeleton, W, H);
      glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
      for (const glm::vec3& p : skeleton) {
        const glm::vec3 q = free.to_pixel(p);
        lo = glm::min(lo, glm::vec2(q)), hi = glm::max(hi, glm::vec2(q));
      }
      const float aspect = hi.y > lo.y ? (hi.x - lo.x) / (hi.y - lo.y) : 1.0f;
      const auto panel = overlay_panel_placement(o_, in_, aspect);
      fig_.panel_left_out = !panel;
      if (panel) {
        fig_.overlay_scale = panel->scale;
        fig_.panel_reserve = panel->box;
        fig_.panel_style = panel->style;
        fig_.panel_edge = panel->edge;
      }
    }
    fig_.camera = make_camera(o_.camera, skeleton, W, H, fig_.panel_reserve);
    wpp_ = fig_.camera.world_per_pixel;
    r_main_ = 0.5f * fig_.line_width_px * wpp_;  // vector shafts
    r_thin_ = 0.6f * r_main_;                    // rhombus sides, path, drop lines, rims
    r_edge_ = 0.42f * r_main_;                   // body outlines
  }

  // ---- one function per element, in drawing order ---------------------------------------------

  void bodies() {
    const float a_ghost = fade(&FigureElements::ghost), a_body = fade(&FigureElements::body);
    if (draw_ghost() && a_ghost > 0.0f)
      body(Element::ghost, glm::mat3(1.0f), pal_.ghost, pal_.ghost, o_.body.ghost_opacity * a_ghost,
           glm::mix(pal_.background, pal_.ghost_edge, a_ghost), 0.8f * r_edge_);
    if (!shown(&FigureElements::body)) return;
    // A path comparison stacks two glass bodies: each gets the opacity α' with 1 − (1 − α')² = α,
    // so that where they overlap they are no denser than one body, over which the palette keeps
    // every line at 3:1 (at α each, lines over both fell to 2.6:1).
    const bool compared = in_.motion && in_.motion->compare_pose;
    const float opacity = compared ? 1.0f - std::sqrt(1.0f - o_.body.opacity) : o_.body.opacity;
    if (compared) {  // the other path's body: tinted glass
      const glm::vec3 tint = glm::mix(pal_.body, pal_.compare, 0.25f);
      body(Element::compare, *in_.motion->compare_pose, tint, tint, opacity * a_body,
           glm::mix(pal_.background, pal_.compare, a_body), 0.8f * r_edge_);
    }
    body(Element::body, in_.body_pose, pal_.body, pal_.body_accent, opacity * a_body,
         glm::mix(pal_.background, pal_.body_edge, a_body), r_edge_);
  }

  void fixed_point() {
    if (!shown(&FigureElements::fixed_point)) return;
    const float a = fade(&FigureElements::fixed_point);
    dot(Element::fixed_point, glm::vec3(0.0f), 2.0f * r_main_, ink(pal_.ink, a));
    const glm::vec3 away = has_point_ && nonzero(d_plus_) ? -glm::normalize(*d_plus_) : -fig_.camera.up;
    label(LabelId::fixed_point, Element::fixed_point, "C", glm::vec3(0.0f), away, pal_.ink, a);
  }

  void frame() {
    if (!shown(&FigureElements::frame)) return;
    const float a = fade(&FigureElements::frame);
    static const char* const names[3] = {"x", "y", "z"};
    static const LabelId ids[3] = {LabelId::x, LabelId::y, LabelId::z};
    for (int k = 0; k < 3; ++k) {
      glm::vec3 e(0.0f);
      e[k] = 1.0f;
      arrow(Element::frame, glm::vec3(0.0f), triad_len_ * e, thin_arrow(), ink(pal_.frame, a));
      label(ids[k], Element::frame, names[k], triad_len_ * e, e, pal_.frame, a);
    }
  }

  void axis() {
    if (!has_axis_ || !shown(&FigureElements::axis)) return;
    const float a = fade(&FigureElements::axis);
    arrow(Element::axis, -axis_tail_ * omega_, axis_half_ * omega_, axis_arrow(), ink(pal_.ink, a));
    label(LabelId::omega, Element::axis, "ω", axis_half_ * omega_, omega_, pal_.ink, a);
  }

  void plane() {
    if (!has_axis_ || !shown(&FigureElements::plane)) return;
    const float a = fade(&FigureElements::plane);
    fig_.primitives.push_back(
        Disc{Element::plane, glm::vec3(0.0f), omega_, plane_r_, glm::vec4(pal_.plane, pal_.plane_alpha * a), false});
    circle(Element::plane, LineRole::rim, glm::vec3(0.0f), plane_r_, r_thin_, ink(pal_.plane_edge, a));
    const float t = phi_whole_ * 0.5f + 3.14159265f + 0.6f;  // φ of A, not φ(t): D's label stays put
    const glm::vec3 at = plane_r_ * (std::cos(t) * u_plane_ + std::sin(t) * w_plane_);
    label(LabelId::plane, Element::plane, "D", at, glm::normalize(at), pal_.plane_edge, a);
    if (shown(&FigureElements::body)) section(a);
  }

  void eigenbasis() {
    if (!has_axis_ || !shown(&FigureElements::eigenbasis) || !in_.c2 || !in_.c3) return;
    const float a = fade(&FigureElements::eigenbasis);
    const float len = 0.75f * plane_r_;
    arrow(Element::eigenbasis, glm::vec3(0.0f), len * *in_.c2, main_arrow(), ink(pal_.c2, a));
    arrow(Element::eigenbasis, glm::vec3(0.0f), len * *in_.c3, main_arrow(), ink(pal_.c3, a));
    label(LabelId::c2, Element::eigenbasis, "c₂", len * *in_.c2, *in_.c2, pal_.c2, a);
    label(LabelId::c3, Element::eigenbasis, "c₃", len * *in_.c3, *in_.c3, pal_.c3, a);
  }

  void path() {
    if (!has_point_ || !has_axis_ || !shown(&FigureElements::path) || !nonzero(in_.v0_star)) return;
    const float a = fade(&FigureElements::path);
    const glm::vec3 centre = glm::dot(*in_.v0, omega_) * omega_;
    const float r = glm::length(*in_.v0_star);
    circle(Element::path, LineRole::line, centre, r, 0.8f * r_thin_, ink(pal_.path, a));
    if (in_.motion && phi_ > 1e-4f)  // the part of the path P has travelled so far, in v₁'s colour
      fig_.primitives.push_back(Arc{Element::path, LineRole::trace, centre, u_plane_, w_plane_, r, 0.0f, phi_, false,
                                    pen(1.5f * r_thin_, ink(glm::mix(pal_.background, pal_.v1, 0.85f), a)),
                                    std::nullopt});
  }

  void rhombus() {
    if (!has_point_ || !shown(&FigureElements::rhombus) || !nonzero(d_plus_)) return;
    line(Element::rhombus, LineRole::line, {*in_.v0, *d_plus_, *v1_}, r_thin_,
         ink(pal_.rhombus, fade(&FigureElements::rhombus)));
  }

  void v0() {
    if (!has_point_ || !shown(&FigureElements::v0)) return;
    const float a = fade(&FigureElements::v0);
    arrow(Element::v0, glm::vec3(0.0f), *in_.v0, main_arrow(), ink(pal_.v0, a));
    label(LabelId::v0, Element::v0, "v₀", *in_.v0, unit_or_zero(*in_.v0), pal_.v0, a);
  }

  void v1() {
    if (!has_point_ || !shown(&FigureElements::v1)) return;
    const float a = fade(&FigureElements::v1);
    arrow(Element::v1, glm::vec3(0.0f), *v1_, main_arrow(), ink(pal_.v1, a));
    label(LabelId::v1, Element::v1, "v₁", *v1_, unit_or_zero(*v1_), pal_.v1, a);
  }

  void points() {
    if (!has_point_ || !shown(&FigureElements::point)) return;
    const float a = fade(&FigureElements::point);
    dot(Element::point, *in_.v0, 1.7f * r_main_, ink(pal_.v0, a));
    dot(Element::point, *v1_, 1.7f * r_main_, ink(pal_.v1, a));
  }

  /// Where the other path of a comparison has taken P by now: a point and a thin arrow in its tint.
  void compare_point() {
    if (!has_point_ || !in_.motion || !in_.motion->compare_pose || !shown(&FigureElements::body)) return;
    const float a = fade(&FigureElements::body);
    const glm::vec3 pc = *in_.motion->compare_pose * *in_.v0;
    arrow(Element::compare, glm::vec3(0.0f), pc, thin_arrow(), ink(pal_.compare, a));
    dot(Element::compare, pc, 1.4f * r_main_, ink(pal_.compare, a));
    label(LabelId::compare, Element::compare, in_.motion->compare_name, pc, unit_or_zero(pc), pal_.compare, a);
  }

  void d_plus() {
    if (!has_point_ || !shown(&FigureElements::d_plus) || !nonzero(d_plus_)) return;
    const float a = fade(&FigureElements::d_plus);
    const glm::vec3 dp = *d_plus_;
    arrow(Element::d_plus, glm::vec3(0.0f), dp, main_arrow(), ink(pal_.d_plus, a));
    label(LabelId::d_plus, Element::d_plus, "d⁺", dp, glm::normalize(dp), pal_.d_plus, a);
  }

  void d_minus() {
    if (!has_point_ || !shown(&FigureElements::d_minus) || !nonzero(d_minus_)) return;
    const float a = fade(&FigureElements::d_minus);
    const glm::vec3 v0 = *in_.v0, dm = *d_minus_;
    arrow(Element::d_minus, v0, *v1_, main_arrow(), ink(pal_.d_minus, a));
    const glm::vec3 at = v0 + 0.75f * dm;
    const glm::vec3 dn = glm::normalize(dm);
    label(LabelId::d_minus, Element::d_minus, "d⁻", at, unit_or_zero(at - glm::dot(at, dn) * dn), pal_.d_minus, a);
  }

  /// The mark of d⁺ ⟂ d⁻, the point of §2: a square in the corner between d⁺ and d⁻ whose side
  /// is 0.3 of the shorter half-diagonal (it grows with the rhombus and the image), at least
  /// kRightAngleMinPx and at most 0.45 of the half-diagonal, stroked in ink at a vector's width
  /// over a flat halo in the background's colour: it dominates the crossing. Of the four
  /// corners it takes the one whose square covers the least of the body (clear of the fin), and
  /// sits nearer the eye than the halo so that the halo's tube never covers it.
  void right_angle() {
    if (!has_point_ || !shown(&FigureElements::right_angle) || !nonzero(d_plus_) || !nonzero(d_minus_)) return;
    const glm::vec3 dp = *d_plus_, dm = *d_minus_;
    const glm::vec3 m = 0.5f * dp;
    const float half = std::min(0.5f * glm::length(dp), 0.5f * glm::length(dm));
    const float s = std::min(std::max(0.3f * half, kRightAngleMinPx * fig_.line_width_px / 3.0f * wpp_), 0.45f * half);
    const glm::vec3 up = glm::normalize(dp), across = glm::normalize(dm);
    glm::vec3 best_a = -up, best_b = across;
    int best_hits = 1 << 30;
    for (const float su : {-1.0f, 1.0f})
      for (const float sa : {1.0f, -1.0f}) {
        const glm::vec3 a = su * up, b = sa * across;
        int hits = 0;
        for (int i = 1; i <= 3; ++i)
          for (int k = 1; k <= 3; ++k)
            hits += inside_body(m + 0.33f * s * (static_cast<float>(i) * a + static_cast<float>(k) * b)) ? 1 : 0;
        if (hits < best_hits) best_hits = hits, best_a = a, best_b = b;
      }
    const float a = fade(&FigureElements::right_angle);
    const float r_mark = 0.8f * r_main_, r_halo = r_mark + 1.5f * fig_.line_width_px / 3.0f * wpp_;
    const glm::vec3 toward_eye = fig_.camera.perspective ? glm::normalize(fig_.camera.eye - m) : fig_.camera.to_eye;
    const std::vector<glm::vec3> corner{m + s * best_a, m + s * (best_a + best_b), m + s * best_b};
    Polyline halo{Element::right_angle, LineRole::mark, corner, false, pen(r_halo, ink(pal_.background, 1.0f))};
    halo.lit = false;
    fig_.primitives.push_back(std::move(halo));
    std::vector<glm::vec3> front;
    for (const glm::vec3& p : corner) front.push_back(p + 2.0f * r_halo * toward_eye);
    line(Element::right_angle, LineRole::mark, std::move(front), r_mark, ink(pal_.ink, a));
  }

  /// §3.1: the radii that make the arc φ an angle (C to its ends), where no projection v₀*, v₁*
  /// already draws them; thin, in the arc's colour.
  void arc_radii(float ra, float a) {
    if (show_.projections) return;
    const glm::vec3 end = ra * (std::cos(phi_) * u_plane_ + std::sin(phi_) * w_plane_);
    line(Element::arc, LineRole::line, {ra * u_plane_, glm::vec3(0.0f), end}, r_thin_, ink(pal_.arc, a));
  }

  /// §4 in D: the rhombus of v₀* and v₁* — its diagonals v₁* + v₀* (from C, in d⁺'s colour: it is
  /// d⁺'s projection) and v₁* − v₀* (from v₀*'s tip, in d⁻'s colour), its sides thin — and the half
  /// angle φ/2 from v₀* to the diagonal v₁* + v₀*, which halves φ.
  void half_angle() {
    if (!has_point_ || !has_axis_ || !shown(&FigureElements::half_angle) || !nonzero(in_.v0_star) || !(phi_ > 1e-4f))
      return;
    const float a = fade(&FigureElements::half_angle);
    const glm::vec3 s0 = *in_.v0_star, s1 = *v1_star_, sum = s0 + s1;
    line(Element::half_angle, LineRole::line, {s0, sum, s1}, 0.8f * r_thin_, ink(pal_.rhombus, a));
    if (glm::length(sum) > tiny_)
      arrow(Element::half_angle, glm::vec3(0.0f), sum, thin_arrow(), ink(pal_.d_plus, a));
    if (glm::length(s1 - s0) > tiny_) arrow(Element::half_angle, s0, s1, thin_arrow(), ink(pal_.d_minus, a));
    const float rh = 0.4f * glm::length(s0);
    fig_.primitives.push_back(Arc{Element::half_angle, LineRole::line, glm::vec3(0.0f), u_plane_, w_plane_, rh, 0.0f,
                                  0.5f * phi_, false, pen(0.8f * r_main_, ink(pal_.arc, a)), std::nullopt});
    const glm::vec3 mid = rh * (std::cos(0.25f * phi_) * u_plane_ + std::sin(0.25f * phi_) * w_plane_);
    label(LabelId::half_phi, Element::half_angle, in_.motion ? "φ(t)/2" : "φ/2", mid, glm::normalize(mid), pal_.arc, a);
  }

  void projections() {
    if (!has_point_ || !has_axis_ || !shown(&FigureElements::projections) || !nonzero(in_.v0_star)) return;
    const float a = fade(&FigureElements::projections);
    const glm::vec3 s0 = *in_.v0_star, s1 = *v1_star_;
    const glm::vec3 c0 = pal_.v0_star, c1 = pal_.v1_star;
    arrow(Element::projections, glm::vec3(0.0f), s0, thin_arrow(), ink(c0, a));
    arrow(Element::projections, glm::vec3(0.0f), s1, thin_arrow(), ink(c1, a));
    const float dash = 7.0f * fig_.line_width_px / 3.0f * wpp_, gap = 0.7f * dash;
    for (const auto& [p, q] : {std::pair(*in_.v0, s0), std::pair(*v1_, s1)}) {
      Pen drop = pen(0.7f * r_thin_, ink(pal_.drop, a));
      drop.dash = Dash{length(dash), length(gap)};
      fig_.primitives.push_back(Polyline{Element::projections, LineRole::drop, {p, q}, false, drop});
    }
    label(LabelId::v0_star, Element::projections, "v₀*", s0, glm::normalize(s0), c0, a);
    label(LabelId::v1_star, Element::projections, "v₁*", s1, glm::normalize(s1), c1, a);
  }

  void arc() {
    if (!has_point_ || !has_axis_ || !shown(&FigureElements::arc) || !nonzero(in_.v0_star) || !(phi_ > 1e-4f)) return;
    const float a = fade(&FigureElements::arc);
    const float ra = 0.75f * glm::length(*in_.v0_star);
    const float r_arc = 0.8f * r_main_;
    const float head = std::min(8.0f * r_arc, 0.35f * ra * phi_);
    fig_.primitives.push_back(Arc{Element::arc, LineRole::line, glm::vec3(0.0f), u_plane_, w_plane_, ra, 0.0f, phi_,
                                  false, pen(r_arc, ink(pal_.arc, a)), Arc::Head{length(head), length(3.0f * r_arc)}});
    const float t = 0.5f * phi_;
    const glm::vec3 mid = ra * (std::cos(t) * u_plane_ + std::sin(t) * w_plane_);
    label(LabelId::phi, Element::arc, in_.motion ? "φ(t)" : "φ", mid, glm::normalize(mid), pal_.arc, a);
    arc_radii(ra, a);
  }

 private:
  struct ArrowSize {
    float shaft_radius, head_radius, head_length;  // world
  };
  ArrowSize main_arrow() const { return {r_main_, 3.3f * r_main_, 10.0f * r_main_}; }
  ArrowSize thin_arrow() const { return {r_thin_, 3.6f * r_thin_, 10.0f * r_thin_}; }
  ArrowSize axis_arrow() const { return {0.8f * r_main_, 3.4f * r_main_, 10.0f * r_main_}; }

  /// Staged animations: the opacity of each element (1 unless it is fading in).
  float fade(bool FigureElements::*element) const {
    for (const ElementFade& f : in_.fades)
      if (f.element == element) return std::clamp(f.opacity, 0.0f, 1.0f);
    return 1.0f;
  }
  bool shown(bool FigureElements::*element) const { return show_.*element && fade(element) > 0.0f; }
  bool nonzero(const std::optional<glm::vec3>& v) const { return v && glm::length(*v) > tiny_; }
  /// `p` lies inside the body's bounding sphere of its drawn pose, within half its radius of the
  /// body's surface points (a cheap "on the body" test for placing marks).
  bool inside_body(glm::vec3 p) const {
    if (!show_.body) return false;
    const float reach = 0.25f * body_.radius * scale_;
    for (const glm::vec3& q : body_.positions)
      if (glm::length(in_.body_pose * (scale_ * q) - p) < reach) return true;
    return false;
  }
  bool draw_ghost() const { return show_.ghost && !is_identity(in_.body_pose); }
  static glm::vec3 unit_or_zero(glm::vec3 v) { return glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0.0f); }
  /// Colours of an element fading in (opacity a < 1) are mixed towards the background.
  glm::vec4 ink(glm::vec3 c, float a) const { return opaque(glm::mix(pal_.background, c, a)); }

  /// A world length at the target depth, with its pixels. (Widths are stored as 2 × radius:
  /// doubling is exact in float, so a tessellation's radius is the model's to the bit.)
  Length length(float world) const { return Length{world / wpp_, world}; }
  Pen pen(float radius, glm::vec4 color) const { return Pen{color, length(2.0f * radius), std::nullopt}; }

  void line(Element e, LineRole role, std::vector<glm::vec3> points, float radius, glm::vec4 color) {
    fig_.primitives.push_back(Polyline{e, role, std::move(points), false, pen(radius, color)});
  }
  /// A whole circle about ω through `centre`, starting at u_plane.
  void circle(Element e, LineRole role, glm::vec3 centre, float r, float line_radius, glm::vec4 color) {
    fig_.primitives.push_back(
        Arc{e, role, centre, u_plane_, w_plane_, r, 0.0f, kTwoPi, true, pen(line_radius, color), std::nullopt});
  }
  void arrow(Element e, glm::vec3 from, glm::vec3 to, const ArrowSize& size, glm::vec4 color) {
    fig_.primitives.push_back(
        Arrow{e, from, to, pen(size.shaft_radius, color), length(size.head_radius), length(size.head_length)});
  }
  void dot(Element e, glm::vec3 centre, float radius, glm::vec4 color) {
    fig_.primitives.push_back(Dot{e, centre, length(radius), color});
  }
  void label(LabelId id, Element e, const char* text, glm::vec3 at, glm::vec3 away, glm::vec3 color, float alpha) {
    if (show_.labels && alpha > 0.0f)
      fig_.labels.push_back(
          LabelAnchor{id, text, at, away, readable_ink(color, pal_.background, kLabelInkContrast),
                      alpha * fade(&FigureElements::labels), e, label_priority(id)});
  }

  /// A body in `pose`: its surface, then its outline.
  void body(Element e, const glm::mat3& pose, glm::vec3 main, glm::vec3 accent, float alpha, glm::vec3 edge,
            float edge_r) {
    Surface s;
    s.element = e;
    s.closed = body_.closed;
    s.back_alpha = kBackFaceAlpha;
    s.positions.reserve(body_.positions.size());
    s.normals.reserve(body_.positions.size());
    s.colors.reserve(body_.positions.size());
    for (std::size_t i = 0; i < body_.positions.size(); ++i) {
      s.positions.push_back(pose * (scale_ * body_.positions[i]));
      s.normals.push_back(glm::normalize(pose * body_.normals[i]));
      s.colors.emplace_back(body_.part[i] ? accent : main, alpha);
    }
    s.indices = body_.indices;
    fig_.primitives.push_back(std::move(s));
    if (!o_.body.edges) return;
    // Textbook line conventions: silhouette edges (between a face towards the eye
    // and one away from it, and an open surface's rim) are stroked kSilhouetteWidth × the
    // body's edge width, inner (crease) edges kCreaseWidth ×; every part that lies behind a
    // body's surface is stroked lighter (kHiddenLighten towards the background) and thinner
    // (kHiddenWidth × the crease width), over the surface that hides it (Polyline::hidden).
    std::vector<std::pair<glm::vec3, glm::vec3>> silhouettes, creases;
    for (std::size_t i = 0; i < body_.edges.size(); ++i) {
      const glm::vec3 a = pose * (scale_ * body_.edges[i].first), b = pose * (scale_ * body_.edges[i].second);
      const glm::vec3 to_eye = fig_.camera.perspective ? fig_.camera.eye - 0.5f * (a + b) : fig_.camera.to_eye;
      const auto& [n0, n1] = body_.edge_normals[i];
      const bool silhouette = (glm::dot(pose * n0, to_eye) > 0.0f) != (glm::dot(pose * n1, to_eye) > 0.0f);
      (silhouette ? silhouettes : creases).emplace_back(a, b);
    }
    // The hidden-edge convention (docs/figure-model.md): the far edges of a translucent body are
    // seen through it, thin and light; an opaque body hides its own, as a solid does — no hidden
    // pen, so the depth test leaves them out (drawn lighter over an opaque face they read as
    // seen edges, measured at 1.04:1 in the dark theme).
    const glm::vec4 hidden_color = opaque(glm::mix(edge, pal_.background, kHiddenLighten));
    const std::optional<Pen> hidden =
        alpha < 1.0f ? std::optional<Pen>(pen(kHiddenWidth * kCreaseWidth * edge_r, hidden_color)) : std::nullopt;
    for (auto* segs : {&silhouettes, &creases})
      for (auto& chain : chain_segments(*segs)) {
        const float w = segs == &silhouettes ? kSilhouetteWidth : kCreaseWidth;
        fig_.primitives.push_back(
            Polyline{e, LineRole::outline, std::move(chain), false, pen(w * edge_r, opaque(edge)), hidden});
      }
  }

  /// Where D cuts the body: the plane visibly passes through it.
  void section(float a) {
    const glm::vec3 n_body = glm::transpose(in_.body_pose) * omega_;
    std::vector<std::pair<glm::vec3, glm::vec3>> segs;
    for (const auto& [p, q] : plane_section(body_.positions, body_.indices, n_body))
      segs.emplace_back(in_.body_pose * (scale_ * p), in_.body_pose * (scale_ * q));
    for (auto& chain : chain_segments(segs))
      line(Element::plane, LineRole::section, std::move(chain), r_edge_,
           ink(pal_.section, a * fade(&FigureElements::body)));
  }

  /// How far the axis runs below C (along −ω): just past the lowest point of what is drawn
  /// (a bare half-axis would take a third of the picture), never longer than the top half.
  float axis_tail() const {
    float low = 0.0f;
    auto reach = [&](glm::vec3 p) { low = std::max(low, -glm::dot(p, omega_)); };
    if (show_.body || draw_ghost())
      for (const glm::vec3& p : body_.positions) {
        if (draw_ghost() || in_.motion) reach(scale_ * p);
        reach(in_.matrix * (scale_ * p));
      }
    if (has_point_) {
      reach(*in_.v0);
      reach(*in_.v1);
      if (show_.d_plus || show_.rhombus) reach(*in_.d_plus);
    }
    return std::clamp(low + 0.15f * scene_r_, 0.3f * scene_r_, axis_half_);
  }

  /// The points auto-fit frames: everything that is drawn, the body at both ends of the motion
  /// (identity and A; a still without ghost: A only), never at body_pose — every frame of an animation A(t) gets the same
  /// camera, so the picture does not breathe.
  std::vector<glm::vec3> skeleton_points() const {
    std::vector<glm::vec3> skeleton{glm::vec3(0.0f)};
    // The body at rest (identity) only where it is drawn: the ghost, or an animation's frames.
    // A still frames what it shows, tightly.
    const bool rest_drawn = draw_ghost() || in_.motion.has_value();
    if (show_.body || draw_ghost())
      for (const glm::vec3& p : body_.positions) {
        if (rest_drawn) skeleton.push_back(scale_ * p);
        skeleton.push_back(in_.matrix * (scale_ * p));
      }
    if (has_point_) {
      skeleton.push_back(*in_.v0);
      skeleton.push_back(*in_.v1);
      if (show_.d_plus || show_.rhombus) skeleton.push_back(*in_.d_plus);
    }
    if (has_axis_ && show_.axis) {
      skeleton.push_back(axis_half_ * omega_);
      skeleton.push_back(-axis_tail_ * omega_);
    }
    if (has_axis_ && has_point_ && show_.path && in_.v0_star) {  // the circle of P about the axis
      const glm::vec3 u = any_perpendicular(omega_), w = glm::cross(omega_, u);
      for (const glm::vec3& p :
           arc_points(glm::dot(*in_.v0, omega_) * omega_, u, w, glm::length(*in_.v0_star), 0.0f, kTwoPi, 32))
        skeleton.push_back(p);
    }
    if (has_axis_ && show_.plane) {
      const glm::vec3 u = any_perpendicular(omega_), w = glm::cross(omega_, u);
      for (const glm::vec3& p : arc_points({}, u, w, plane_r_, 0.0f, kTwoPi, 32)) skeleton.push_back(p);
    }
    if (show_.frame)
      for (int k = 0; k < 3; ++k) {
        glm::vec3 e(0.0f);
        e[k] = triad_len_;
        skeleton.push_back(e);
      }
    if (in_.motion && has_point_ && has_axis_ && (show_.d_plus || show_.rhombus)) {
      // d⁺(t) = v₀ + A(t) v₀ sweeps a circle arc about v₀ + (ω·v₀)ω: frame it all, not just its ends.
      const float phi_end = *in_.angle_rad;
      for (int k = 0; k <= 24; ++k)
        skeleton.push_back(*in_.v0 + rotate_about(*in_.v0, omega_, phi_end * static_cast<float>(k) / 24.0f));
    }
    if (o_.camera.fit_every_azimuth) {
      // The skeleton turned through every angle about z (every 5°: the framing differs by < 0.4 %).
      const std::size_t n = skeleton.size();
      for (int k = 1; k < 72; ++k) {
        const float a = kTwoPi * static_cast<float>(k) / 72.0f, c = std::cos(a), s = std::sin(a);
        for (std::size_t i = 0; i < n; ++i) {
          const glm::vec3 p = skeleton[i];
          skeleton.emplace_back(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
        }
      }
    }
    return skeleton;
  }

  const FigureInput& in_;
  const FigureOptions& o_;
  const FigureElements& show_;
  const BodyGeometry& body_;
  Figure& fig_;
  const Palette& pal_;
  float scale_ = 1, scene_r_ = 1, tiny_ = 0, plane_r_ = 1, axis_half_ = 1, axis_tail_ = 1, triad_len_ = 1;
  bool has_point_ = false, has_axis_ = false;
  glm::vec3 omega_{0, 0, 1};
  std::optional<glm::vec3> v1_, d_plus_, d_minus_, v1_star_;
  glm::vec3 u_plane_{1, 0, 0}, w_plane_{0, 1, 0};
  float phi_whole_ = 0, phi_ = 0;
  float wpp_ = 1, r_main_ = 1, r_thin_ = 1, r_edge_ = 1;
};

}  // namespace

Figure build_figure(const FigureInput& in, const FigureOptions& o, const BodyGeometry& body) {
  validate(o);
  Figure fig;
  const int ss = o.output.supersample;
  fig.palette = make_palette(o.style);
  fig.transparent_background = o.style.transparent_background;
  fig.supersample = ss;
  fig.line_width_px = out_px(o.style.line_width_px, 3.0f, o.output, 1.5f) * static_cast<float>(ss);
  fig.label_font_px = out_px(o.style.label_font_px, 22.0f, o.output, kMinTextPx) * static_cast<float>(ss);
  fig.label_typeface = o.style.label_typeface;
  fig.vector_decoration = o.style.vector_decoration;
  fig.overlay_scale = static_cast<float>(o.output.height * ss) / 720.0f * o.overlay.scale;
  fig.label_memory = in.label_memory;

  Builder b(in, o, body, fig);
  b.frame_camera();
  b.bodies();
  b.fixed_point();
  b.frame();
  b.axis();
  b.plane();
  b.eigenbasis();
  b.path();
  b.rhombus();
  b.v0();
  b.v1();
  b.points();
  b.compare_point();
  b.d_plus();
  b.d_minus();
  b.right_angle();
  b.projections();
  b.arc();
  b.half_angle();
  move_hidden_anchors(fig);
  return fig;
}

std::vector<Element> Figure::elements() const {
  std::vector<Element> out;
  for (const Primitive& p : primitives)
    if (std::find(out.begin(), out.end(), element_of(p)) == out.end()) out.push_back(element_of(p));
  return out;
}

const Disc* Figure::plane() const {
  for (const Primitive& p : primitives)
    if (const Disc* d = std::get_if<Disc>(&p); d && d->element == Element::plane) return d;
  return nullptr;
}

}  // namespace rotviz::render::figure
