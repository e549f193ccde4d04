// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/figure.hpp"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotviz::render {

namespace {

/// Lengths below this (relative to the scene size) are "zero": the arrow is not drawn
/// (d⁻ at φ = 0, d⁺ at φ = π with v₀ in D, v₀* with v₀ on the axis).
constexpr float kTinyRelative = 1e-5f;

/// Opacity factor of the inside (back faces) of a translucent body. At 1 a translucent body is
/// two full layers deep and looks muddy; at 0.4 it reads as one tinted solid whose far walls
/// still show.
constexpr float kBackFaceAlpha = 0.4f;


glm::vec4 opaque(glm::vec3 c) { return {c, 1.0f}; }

float out_px_at_720(const std::optional<float>& v, float fallback, int out_height) {
  return v ? *v : fallback * static_cast<float>(out_height) / 720.0f;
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

/// The overlay panel at overlay_scale 1 (a 720 px tall framebuffer), measured from
/// rotviz/render/gl/overlay.cpp's layout, 12 px from the picture's edges: 424 × 282 px for a still of a
/// general rotation (A, det, ‖AᵀA − I‖, φ, ω, λ with the unit circle, b, B, residual), 301 px
/// tall with the animation lines (t, φ(t), frame k/N); 461 px wide at φ = 0 (no axis to name),
/// 512 × 243 px at φ = π (b, B do not exist). Reserved: each with a few pixels to spare; the
/// figure's own auto-fit margin then keeps its distance from it. An animation frame's panel
/// (FigureInput::motion) adds A(t), φ(t) of a compared path, the timeline and a stage caption
/// (wrapped to the panel's width, at most two lines of kMaxCaptionChars): kPanelMotionH more.
constexpr float kPanelEdgePx = 12.0f;
constexpr float kPanelReserveW = 432.0f, kPanelReserveH = 310.0f;
constexpr float kPanelMotionH = 150.0f;
constexpr float kPanelReserveNoAxisW = 470.0f;
constexpr float kPanelReserveNoGibbsW = 520.0f, kPanelReserveNoGibbsH = 252.0f;

}  // namespace

std::optional<PixelRect> overlay_panel_reserve(const FigureOptions& o, const FigureInput& in) {
  if (!o.overlay.enabled) return std::nullopt;
  const float w0 = !in.has_gibbs ? kPanelReserveNoGibbsW : !in.axis ? kPanelReserveNoAxisW : kPanelReserveW;
  const float h0 = (in.has_gibbs ? kPanelReserveH : kPanelReserveNoGibbsH) + (in.motion ? kPanelMotionH : 0.0f);
  const float W = static_cast<float>(o.output.width * o.output.supersample);
  const float H = static_cast<float>(o.output.height * o.output.supersample);
  const float s = H / 720.0f * o.overlay.scale;
  const float edge = kPanelEdgePx * s, w = w0 * s, h = h0 * s;
  const bool left = o.overlay.corner == Corner::top_left || o.overlay.corner == Corner::bottom_left;
  const bool top = o.overlay.corner == Corner::top_left || o.overlay.corner == Corner::top_right;
  PixelRect r;
  r.min.x = left ? 0.0f : W - edge - w;
  r.max.x = left ? edge + w : W;
  r.min.y = top ? 0.0f : H - edge - h;
  r.max.y = top ? edge + h : H;
  return r;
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

Figure build_figure(const FigureInput& in, const FigureOptions& o, const BodyGeometry& body) {
  validate(o);
  Figure fig;
  const FigureElements& show = o.show;
  const int ss = o.output.supersample;
  const int fb_w = o.output.width * ss, fb_h = o.output.height * ss;
  fig.palette = make_palette(o.style);
  const Palette& pal = fig.palette;
  fig.transparent_background = o.style.transparent_background;
  fig.supersample = ss;
  fig.line_width_px = out_px_at_720(o.style.line_width_px, 3.0f, o.output.height) * static_cast<float>(ss);
  fig.label_font_px = out_px_at_720(o.style.label_font_px, 22.0f, o.output.height) * static_cast<float>(ss);
  fig.overlay_scale = static_cast<float>(fb_h) / 720.0f * o.overlay.scale;

  // ---- what exists for this rotation --------------------------------------------------------
  const float scale = o.body.scale;
  const float body_r = body.radius * scale;
  const bool has_point = in.v0.has_value();
  const float point_r = has_point ? glm::length(*in.v0) : 0.0f;
  const float scene_r = std::max({body_r, point_r, has_point ? 0.5f * glm::length(*in.d_plus) : 0.0f, 1e-3f});
  const float tiny = kTinyRelative * scene_r;
  const bool has_axis = in.axis.has_value() && in.angle_rad.has_value();
  const glm::vec3 omega = has_axis ? *in.axis : glm::vec3(0, 0, 1);
  const float plane_r = 1.25f * scene_r;
  const float axis_half = 1.12f * plane_r;
  const float triad_len = 0.45f * scene_r;
  auto nonzero = [&](const std::optional<glm::vec3>& v) { return v && glm::length(*v) > tiny; };

  // ---- the moment drawn: A itself (a still) or A(t) (an animation frame) ----------------------
  // v₁, d±, v₁* and the arc follow body_pose in a frame; the camera frames the whole motion.
  const std::optional<FigureMotion>& motion = in.motion;
  std::optional<glm::vec3> v1 = in.v1, d_plus = in.d_plus, d_minus = in.d_minus, v1_star = in.v1_star;
  if (motion && has_point) {
    v1 = in.body_pose * *in.v0;
    d_plus = *v1 + *in.v0;
    d_minus = *v1 - *in.v0;
    if (in.v1_star) v1_star = *v1 - glm::dot(*v1, omega) * omega;
  }
  // Staged animations: the opacity of each element (1 unless it is fading in).
  auto fade = [&](bool FigureElements::*element) {
    for (const ElementFade& f : in.fades)
      if (f.element == element) return std::clamp(f.opacity, 0.0f, 1.0f);
    return 1.0f;
  };
  auto shown = [&](bool FigureElements::*element) { return show.*element && fade(element) > 0.0f; };

  // ---- the camera, fitted to the skeleton of everything that is drawn --------------------------
  std::vector<glm::vec3> skeleton{glm::vec3(0.0f)};
  const bool draw_ghost = show.ghost && !is_identity(in.body_pose);
  // The body at both ends of the motion (identity and A), never at body_pose: every frame of an
  // animation A(t) gets the same camera, so the picture does not breathe.
  if (show.body || draw_ghost)
    for (const glm::vec3& p : body.positions) {
      skeleton.push_back(scale * p);
      skeleton.push_back(in.matrix * (scale * p));
    }
  if (has_point) {
    skeleton.push_back(*in.v0);
    skeleton.push_back(*in.v1);
    if (show.d_plus || show.rhombus) skeleton.push_back(*in.d_plus);
  }
  if (has_axis && show.axis) {
    skeleton.push_back(axis_half * omega);
    skeleton.push_back(-axis_half * omega);
  }
  if (has_axis && has_point && show.path && in.v0_star) {  // the circle of P about the axis
    const glm::vec3 u = any_perpendicular(omega), w = glm::cross(omega, u);
    for (const glm::vec3& p : arc_points(glm::dot(*in.v0, omega) * omega, u, w, glm::length(*in.v0_star), 0.0f,
                                         6.2831853f, 32))
      skeleton.push_back(p);
  }
  if (has_axis && show.plane) {
    const glm::vec3 u = any_perpendicular(omega), w = glm::cross(omega, u);
    for (const glm::vec3& p : arc_points({}, u, w, plane_r, 0.0f, 6.2831853f, 32)) skeleton.push_back(p);
  }
  if (show.frame)
    for (int k = 0; k < 3; ++k) {
      glm::vec3 e(0.0f);
      e[k] = triad_len;
      skeleton.push_back(e);
    }
  if (motion && has_point && has_axis && (show.d_plus || show.rhombus)) {
    // d⁺(t) = v₀ + A(t) v₀ sweeps a circle arc about v₀ + (ω·v₀)ω: frame it all, not just its ends.
    const float phi_end = *in.angle_rad;
    for (int k = 0; k <= 24; ++k)
      skeleton.push_back(*in.v0 + rotate_about(*in.v0, omega, phi_end * static_cast<float>(k) / 24.0f));
  }
  if (o.camera.fit_every_azimuth) {
    // The skeleton turned through every angle about z (every 5°: the framing differs by < 0.4 %).
    const std::size_t n = skeleton.size();
    for (int k = 1; k < 72; ++k) {
      const float a = 6.2831853f * static_cast<float>(k) / 72.0f, c = std::cos(a), s = std::sin(a);
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = skeleton[i];
        skeleton.emplace_back(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
      }
    }
  }
  fig.panel_reserve = overlay_panel_reserve(o, in);
  fig.camera = make_camera(o.camera, skeleton, fb_w, fb_h, fig.panel_reserve);
  const float wpp = fig.camera.world_per_pixel;

  // ---- sizes from pixels ---------------------------------------------------------------------
  const float r_main = 0.5f * fig.line_width_px * wpp;   // vector shafts
  const float r_thin = 0.6f * r_main;                    // rhombus sides, path, drop lines, rims
  const float r_edge = 0.42f * r_main;                   // body outlines
  const ArrowStyle main_arrow{r_main, 3.3f * r_main, 10.0f * r_main};
  const ArrowStyle thin_arrow{r_thin, 3.6f * r_thin, 10.0f * r_thin};
  const ArrowStyle axis_arrow{0.8f * r_main, 3.4f * r_main, 10.0f * r_main};
  TriangleMesh& om = fig.opaque;
  TriangleMesh& tm = fig.translucent;
  auto unit_or_zero = [](glm::vec3 v) { return glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0.0f); };

  // ---- bodies --------------------------------------------------------------------------------
  // Colours of an element fading in (opacity a < 1) are mixed towards the background.
  auto ink = [&](glm::vec3 c, float a) { return opaque(glm::mix(pal.background, c, a)); };
  auto add_body = [&](const glm::mat3& pose, glm::vec3 main, glm::vec3 accent, float alpha, glm::vec3 edge,
                      float edge_r) {
    // A user's mesh may be open or wound either way: never culled.
    TriangleMesh& m = alpha < 1.0f ? tm : o.body.kind == BodyKind::mesh ? fig.opaque_two_sided : om;
    const auto first = static_cast<std::uint32_t>(m.vertices.size());
    for (std::size_t i = 0; i < body.positions.size(); ++i)
      m.add_vertex(pose * (scale * body.positions[i]), glm::normalize(pose * body.normals[i]),
                   glm::vec4(body.part[i] ? accent : main, alpha));
    for (std::uint32_t i : body.indices) m.indices.push_back(first + i);
    if (o.body.edges) {
      std::vector<std::pair<glm::vec3, glm::vec3>> segs;
      segs.reserve(body.edges.size());
      for (const auto& [a, b] : body.edges) segs.emplace_back(pose * (scale * a), pose * (scale * b));
      for (const auto& chain : chain_segments(segs)) add_tube(om, chain, edge_r, opaque(edge), false, 6);
    }
  };
  const float a_ghost = fade(&FigureElements::ghost), a_body = fade(&FigureElements::body);
  if (draw_ghost && a_ghost > 0.0f)
    add_body(glm::mat3(1.0f), pal.ghost, pal.ghost, o.body.ghost_opacity * a_ghost,
             glm::mix(pal.background, pal.ghost_edge, a_ghost), 0.8f * r_edge);
  if (shown(&FigureElements::body)) {
    if (motion && motion->compare_pose) {  // the other path's body: tinted glass, behind the sorting
      const glm::vec3 tint = glm::mix(pal.body, pal.compare, 0.6f);
      add_body(*motion->compare_pose, tint, tint, std::min(o.body.opacity, 0.35f) * a_body,
               glm::mix(pal.background, pal.compare, a_body), 0.8f * r_edge);
    }
    add_body(in.body_pose, pal.body, pal.body_accent, o.body.opacity * a_body,
             glm::mix(pal.background, pal.body_edge, a_body), r_edge);
  }
  auto label = [&](LabelId id, const char* text, glm::vec3 at, glm::vec3 away, glm::vec3 color, float alpha) {
    if (show.labels && alpha > 0.0f)
      fig.labels.push_back(LabelAnchor{id, text, at, away, color, alpha * fade(&FigureElements::labels)});
  };

  // ---- C and the frame F ----------------------------------------------------------------------
  if (shown(&FigureElements::fixed_point)) {
    const float a = fade(&FigureElements::fixed_point);
    add_sphere(om, glm::vec3(0.0f), 2.0f * r_main, ink(pal.ink, a), 12, 24);
    const glm::vec3 away = has_point && nonzero(d_plus) ? -glm::normalize(*d_plus) : -fig.camera.up;
    label(LabelId::fixed_point, "C", glm::vec3(0.0f), away, pal.ink, a);
  }
  if (shown(&FigureElements::frame)) {
    const float a = fade(&FigureElements::frame);
    static const char* const names[3] = {"x", "y", "z"};
    static const LabelId ids[3] = {LabelId::x, LabelId::y, LabelId::z};
    for (int k = 0; k < 3; ++k) {
      glm::vec3 e(0.0f);
      e[k] = 1.0f;
      add_arrow(om, glm::vec3(0.0f), triad_len * e, thin_arrow, ink(pal.frame, a));
      label(ids[k], names[k], triad_len * e, e, pal.frame, a);
    }
  }

  // ---- axis, plane D, eigen-basis -----------------------------------------------------------
  if (has_axis && shown(&FigureElements::axis)) {
    const float a = fade(&FigureElements::axis);
    add_arrow(om, -axis_half * omega, axis_half * omega, axis_arrow, ink(pal.ink, a));
    label(LabelId::omega, "ω", axis_half * omega, omega, pal.ink, a);
  }
  const glm::vec3 u_plane = has_point && nonzero(in.v0_star) ? glm::normalize(*in.v0_star) : any_perpendicular(omega);
  const glm::vec3 w_plane = glm::cross(omega, u_plane);
  const float phi_whole = in.angle_rad.value_or(0.0f);
  const float phi = motion ? motion->angle_rad : phi_whole;  // the angle drawn: φ, or φ(t) in a frame
  if (has_axis && shown(&FigureElements::plane)) {
    const float a = fade(&FigureElements::plane);
    // One ring: the disc is drawn as one block between the far and near halves of the bodies
    // (translucent_in_draw_order), never sorted triangle by triangle; 128 segments as its rim.
    add_disc(fig.plane_disc, glm::vec3(0.0f), omega, plane_r, glm::vec4(pal.plane, pal.plane_alpha * a), 0.0f, 1,
             128);
    fig.plane_normal = omega;
    const auto rim = arc_points({}, u_plane, w_plane, plane_r, 0.0f, 6.2831853f, 128);
    add_tube(om, rim, r_thin, ink(pal.plane_edge, a), true, 6);
    const float t = phi_whole * 0.5f + 3.14159265f + 0.6f;  // φ of A, not φ(t): D's label stays put
    const glm::vec3 at = plane_r * (std::cos(t) * u_plane + std::sin(t) * w_plane);
    label(LabelId::plane, "D", at, glm::normalize(at), pal.plane_edge, a);
    if (shown(&FigureElements::body)) {  // where D cuts the body: the plane visibly passes through it
      const glm::vec3 n_body = glm::transpose(in.body_pose) * omega;
      std::vector<std::pair<glm::vec3, glm::vec3>> segs;
      for (const auto& [p, q] : plane_section(body.positions, body.indices, n_body))
        segs.emplace_back(in.body_pose * (scale * p), in.body_pose * (scale * q));
      for (const auto& chain : chain_segments(segs))
        add_tube(om, chain, r_edge, ink(pal.section, a * fade(&FigureElements::body)), false, 6);
    }
  }
  if (has_axis && shown(&FigureElements::eigenbasis) && in.c2 && in.c3) {
    const float a = fade(&FigureElements::eigenbasis);
    const float len = 0.75f * plane_r;
    add_arrow(om, glm::vec3(0.0f), len * *in.c2, main_arrow, ink(pal.c2, a));
    add_arrow(om, glm::vec3(0.0f), len * *in.c3, main_arrow, ink(pal.c3, a));
    label(LabelId::c2, "c₂", len * *in.c2, *in.c2, pal.c2, a);
    label(LabelId::c3, "c₃", len * *in.c3, *in.c3, pal.c3, a);
  }

  // ---- the point, its path, the rhombus -------------------------------------------------------
  if (has_point) {
    const glm::vec3 v0 = *in.v0, v1p = *v1, dp = *d_plus, dm = *d_minus;
    if (has_axis && shown(&FigureElements::path) && nonzero(in.v0_star)) {
      const float a = fade(&FigureElements::path);
      const glm::vec3 centre = glm::dot(v0, omega) * omega;
      const float r = glm::length(*in.v0_star);
      add_tube(om, arc_points(centre, u_plane, w_plane, r, 0.0f, 6.2831853f, 160), 0.8f * r_thin, ink(pal.path, a),
               true, 6);
      if (motion && phi > 1e-4f) {  // the part of the path P has travelled so far, in v₁'s colour
        const int n = std::max(4, static_cast<int>(phi / 6.2831853f * 160.0f));
        add_tube(om, arc_points(centre, u_plane, w_plane, r, 0.0f, phi, n), 1.5f * r_thin,
                 ink(glm::mix(pal.background, pal.v1, 0.7f), a), false, 6);
      }
    }
    if (shown(&FigureElements::rhombus) && nonzero(d_plus)) {
      const glm::vec3 sides[3] = {v0, dp, v1p};
      add_tube(om, sides, r_thin, ink(pal.rhombus, fade(&FigureElements::rhombus)), false, 8);
    }
    if (shown(&FigureElements::v0)) {
      const float a = fade(&FigureElements::v0);
      add_arrow(om, glm::vec3(0.0f), v0, main_arrow, ink(pal.v0, a));
      label(LabelId::v0, "v₀", v0, unit_or_zero(v0), pal.v0, a);
    }
    if (shown(&FigureElements::v1)) {
      const float a = fade(&FigureElements::v1);
      add_arrow(om, glm::vec3(0.0f), v1p, main_arrow, ink(pal.v1, a));
      label(LabelId::v1, "v₁", v1p, unit_or_zero(v1p), pal.v1, a);
    }
    if (shown(&FigureElements::point)) {
      const float a = fade(&FigureElements::point);
      add_sphere(om, v0, 1.7f * r_main, ink(pal.v0, a), 10, 20);
      add_sphere(om, v1p, 1.7f * r_main, ink(pal.v1, a), 10, 20);
    }
    if (motion && motion->compare_pose && shown(&FigureElements::body)) {
      // Where the other path has taken P by now: a point and a thin arrow in its tint.
      const float a = fade(&FigureElements::body);
      const glm::vec3 pc = *motion->compare_pose * v0;
      add_arrow(om, glm::vec3(0.0f), pc, thin_arrow, ink(pal.compare, a));
      add_sphere(om, pc, 1.4f * r_main, ink(pal.compare, a), 10, 20);
      label(LabelId::compare, motion->compare_name, pc, unit_or_zero(pc), pal.compare, a);
    }
    if (shown(&FigureElements::d_plus) && nonzero(d_plus)) {
      const float a = fade(&FigureElements::d_plus);
      add_arrow(om, glm::vec3(0.0f), dp, main_arrow, ink(pal.d_plus, a));
      label(LabelId::d_plus, "d⁺", dp, glm::normalize(dp), pal.d_plus, a);
    }
    if (shown(&FigureElements::d_minus) && nonzero(d_minus)) {
      const float a = fade(&FigureElements::d_minus);
      add_arrow(om, v0, v1p, main_arrow, ink(pal.d_minus, a));
      const glm::vec3 at = v0 + 0.75f * dm;
      const glm::vec3 dn = glm::normalize(dm);
      label(LabelId::d_minus, "d⁻", at, unit_or_zero(at - glm::dot(at, dn) * dn), pal.d_minus, a);
    }
    if (shown(&FigureElements::right_angle) && nonzero(d_plus) && nonzero(d_minus)) {
      const glm::vec3 m = 0.5f * dp;
      const glm::vec3 a = -glm::normalize(dp), b = glm::normalize(dm);
      const float s = std::min(12.0f * fig.line_width_px / 3.0f * wpp,
                               0.3f * std::min(0.5f * glm::length(dp), 0.5f * glm::length(dm)));
      const glm::vec3 mark[3] = {m + s * a, m + s * (a + b), m + s * b};
      add_tube(om, mark, 0.7f * r_thin, ink(pal.ink, fade(&FigureElements::right_angle)), false, 6);
    }
    if (has_axis && shown(&FigureElements::projections) && nonzero(in.v0_star)) {
      const float a = fade(&FigureElements::projections);
      const glm::vec3 s0 = *in.v0_star, s1 = *v1_star;
      const glm::vec3 c0 = glm::mix(pal.v0, pal.background, 0.35f), c1 = glm::mix(pal.v1, pal.background, 0.35f);
      add_arrow(om, glm::vec3(0.0f), s0, thin_arrow, ink(c0, a));
      add_arrow(om, glm::vec3(0.0f), s1, thin_arrow, ink(c1, a));
      const float dash = 7.0f * fig.line_width_px / 3.0f * wpp, gap = 0.7f * dash;
      add_dashed_tube(om, v0, s0, 0.7f * r_thin, dash, gap, ink(pal.drop, a));
      add_dashed_tube(om, v1p, s1, 0.7f * r_thin, dash, gap, ink(pal.drop, a));
      label(LabelId::v0_star, "v₀*", s0, glm::normalize(s0), c0, a);
      label(LabelId::v1_star, "v₁*", s1, glm::normalize(s1), c1, a);
    }
    if (has_axis && shown(&FigureElements::arc) && nonzero(in.v0_star) && phi > 1e-4f) {
      const float a = fade(&FigureElements::arc);
      const float ra = 0.75f * glm::length(*in.v0_star);
      const float r_arc = 0.8f * r_main;
      const float head = std::min(8.0f * r_arc, 0.35f * ra * phi);
      const float t_head = phi - head / ra;
      const int n = std::max(8, static_cast<int>(phi / 6.2831853f * 128.0f));
      add_tube(om, arc_points({}, u_plane, w_plane, ra, 0.0f, t_head + 0.2f * head / ra, n), r_arc, ink(pal.arc, a),
               false, 8);
      const glm::vec3 tip = ra * (std::cos(phi) * u_plane + std::sin(phi) * w_plane);
      const glm::vec3 base = ra * (std::cos(t_head) * u_plane + std::sin(t_head) * w_plane);
      add_cone(om, base, tip, 3.0f * r_arc, ink(pal.arc, a), 20);
      const float t = 0.5f * phi;
      const glm::vec3 mid = ra * (std::cos(t) * u_plane + std::sin(t) * w_plane);
      label(LabelId::phi, motion ? "φ(t)" : "φ", mid, glm::normalize(mid), pal.arc, a);
    }
  }
  return fig;
}

TriangleMesh translucent_in_draw_order(const Figure& fig) {
  const Camera& cam = fig.camera;
  const bool has_plane = !fig.plane_disc.indices.empty();
  const glm::vec3 n = fig.plane_normal;
  auto depth_of = [&](glm::vec3 c) { return cam.perspective ? -glm::length(c - cam.eye) : glm::dot(c, cam.to_eye); };
  auto to_eye_at = [&](glm::vec3 c) { return cam.perspective ? cam.eye - c : cam.to_eye; };
  const float eye_side = has_plane ? (cam.perspective ? glm::dot(n, cam.eye) : glm::dot(n, cam.to_eye)) : 1.0f;

  struct Tri {
    Vertex v[3];
    float depth;
  };
  enum { far_back, far_front, near_back, near_front, kGroups };
  std::vector<Tri> groups[kGroups];
  auto classify = [&](const Vertex& a, const Vertex& b, const Vertex& c, bool near) {
    const glm::vec3 centre = (a.position + b.position + c.position) / 3.0f;
    const bool front = glm::dot(a.normal, to_eye_at(centre)) > 0.0f;
    Tri tri{{a, b, c}, depth_of(centre)};
    if (!front)  // the far wall of a glass body: fainter, so one layer reads as the body's tint
      for (Vertex& v : tri.v) v.color.a *= kBackFaceAlpha;
    groups[(near ? 2 : 0) + (front ? 1 : 0)].push_back(tri);
  };
  auto lerp = [](const Vertex& a, const Vertex& b, float t) {
    Vertex v = a;
    v.position = a.position + t * (b.position - a.position);
    return v;
  };
  const TriangleMesh& m = fig.translucent;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vertex* v[3] = {&m.vertices[m.indices[t]], &m.vertices[m.indices[t + 1]], &m.vertices[m.indices[t + 2]]};
    if (!has_plane) {
      classify(*v[0], *v[1], *v[2], true);
      continue;
    }
    // Side of D relative to the eye: > 0 near, ≤ 0 far. A vertex on D takes its neighbours' side.
    float d[3];
    for (int k = 0; k < 3; ++k) d[k] = glm::dot(n, v[k]->position) * (eye_side >= 0.0f ? 1.0f : -1.0f);
    const bool any_near = d[0] > 0 || d[1] > 0 || d[2] > 0, any_far = d[0] < 0 || d[1] < 0 || d[2] < 0;
    if (!(any_near && any_far)) {
      classify(*v[0], *v[1], *v[2], any_near);
      continue;
    }
    // Rotate so that vertex 0 is alone on its side, then cut the two edges from it.
    int lone = 0;
    for (int k = 0; k < 3; ++k) {
      const bool k_near = d[k] > 0, o1 = d[(k + 1) % 3] > 0, o2 = d[(k + 2) % 3] > 0;
      if (k_near != o1 && k_near != o2) lone = k;
    }
    const Vertex& a = *v[lone];
    const Vertex& b = *v[(lone + 1) % 3];
    const Vertex& c = *v[(lone + 2) % 3];
    const float da = d[lone], db = d[(lone + 1) % 3], dc = d[(lone + 2) % 3];
    const Vertex ab = lerp(a, b, da / (da - db)), ac = lerp(a, c, da / (da - dc));
    const bool a_near = da > 0;
    classify(a, ab, ac, a_near);
    classify(ab, b, c, !a_near);
    classify(ab, c, ac, !a_near);
  }
  TriangleMesh out;
  auto emit_group = [&](std::vector<Tri>& g) {
    std::stable_sort(g.begin(), g.end(), [](const Tri& x, const Tri& y) { return x.depth < y.depth; });
    for (const Tri& tri : g)
      for (const Vertex& vert : tri.v) {
        out.indices.push_back(static_cast<std::uint32_t>(out.vertices.size()));
        out.vertices.push_back(vert);
      }
  };
  emit_group(groups[far_back]);
  emit_group(groups[far_front]);
  if (has_plane) {  // the disc is flat: its triangles never overlap each other, no order needed
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), fig.plane_disc.vertices.begin(), fig.plane_disc.vertices.end());
    for (std::uint32_t i : fig.plane_disc.indices) out.indices.push_back(base + i);
  }
  emit_group(groups[near_back]);
  emit_group(groups[near_front]);
  return out;
}

}  // namespace rotviz::render
