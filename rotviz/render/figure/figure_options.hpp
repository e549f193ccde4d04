// SPDX-License-Identifier: MIT
#pragma once
/// FigureOptions: the plain-data description of one figure in render terms.
///
/// app/ fills it from a scene file and flags; render/ never parses anything. Every member has a
/// default, and the default-constructed FigureOptions is the built-in figure: a light textbook
/// figure of the whole of notes §1–3 (body, axis ω, v₀, v₁, the rhombus with d⁺ and d⁻, the
/// invariant plane D with v₀*, v₁* and the arc φ), 1280×720.
///
/// Conventions
/// - World = frame F: right-handed, z up, the fixed point C at the origin. Lengths are in the
///   units of the scene (the units of v₀).
/// - Pixel sizes (line width, font size) are pixels of the *output* image, i.e. after the
///   supersampling downsample. Where a size is std::nullopt it follows the output height
///   (the given value at 720 px tall, proportionally otherwise), so a 3840×2160 figure looks
///   like the same 1280×720 figure at a higher resolution.
/// - Angles are degrees here (they come from people); render converts once.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rotviz/render/figure/label_text.hpp"

namespace rotviz::render::figure {

/// Which elements of notes §1–3 are drawn. Each is independent; an element whose data does not
/// exist for the rotation at hand (the axis, plane and arc at φ = 0) is skipped, not faked.
struct FigureElements {
  bool frame = true;           ///< fixed frame F: a small x/y/z triad (dark grey, labelled) at C
  bool fixed_point = true;     ///< the point C (a small sphere at the origin)
  bool body = true;            ///< body B in its final pose (body_pose passed to the renderer)
  bool ghost = false;          ///< body B in its initial pose (identity), faint
  bool axis = true;            ///< rotation axis ω through C, both directions, arrowhead on +ω
  bool point = true;           ///< the points P₀ and P₁ (small spheres)
  bool v0 = true;              ///< arrow C → P₀
  bool v1 = true;              ///< arrow C → P₁ = A v₀
  bool path = true;            ///< circular path of P about the axis (full circle, thin)
  bool rhombus = true;         ///< the rhombus sides P₀ → P₀+P₁ → P₁ (thin lines)
  bool d_plus = true;          ///< diagonal d⁺ = v₁ + v₀, arrow from C
  bool d_minus = true;         ///< diagonal d⁻ = v₁ − v₀, arrow from P₀ to P₁
  bool right_angle = true;     ///< right-angle mark where d⁺ and d⁻ cross
  bool plane = true;           ///< invariant plane D ⟂ ω through C (translucent disc)
  bool projections = true;     ///< v₀*, v₁* (projections onto D) with dashed drop lines P → P*
  bool arc = true;             ///< arc of the angle φ from v₀* to v₁* in D
  bool eigenbasis = false;     ///< in-plane eigen-basis c₂, c₃ (arrows in D)
  /// §4 in D: the sides v₁* − v₀* and v₁* + v₀* of tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*| (the
  /// rhombus of v₀*, v₁*: its diagonals are the projections of d⁻ and d⁺) and the half angle φ/2
  bool half_angle = false;
  bool labels = true;          ///< text labels v₀, v₁, d⁺, d⁻, ω, φ, D, C, c₂, c₃
};

/// The elements by their scene-file names ([show] keys, animation stages), in declaration order.
struct ElementName {
  const char* name;
  bool FigureElements::*member;
};
inline constexpr ElementName kElementNames[] = {
    {"frame", &FigureElements::frame},     {"fixed_point", &FigureElements::fixed_point},
    {"body", &FigureElements::body},       {"ghost", &FigureElements::ghost},
    {"axis", &FigureElements::axis},       {"point", &FigureElements::point},
    {"v0", &FigureElements::v0},           {"v1", &FigureElements::v1},
    {"path", &FigureElements::path},       {"rhombus", &FigureElements::rhombus},
    {"d_plus", &FigureElements::d_plus},   {"d_minus", &FigureElements::d_minus},
    {"right_angle", &FigureElements::right_angle}, {"plane", &FigureElements::plane},
    {"projections", &FigureElements::projections}, {"arc", &FigureElements::arc},
    {"eigenbasis", &FigureElements::eigenbasis},   {"half_angle", &FigureElements::half_angle},
    {"labels", &FigureElements::labels}};

enum class BodyKind {
  standard,      ///< the built-in body: a 2.0×1.2×0.6 plate with a fin on its +x end and a
                 ///< tinted +z face, so no symmetry hides the rotation
  reference_box, ///< the plain 2.0×1.2×0.6 box of shared/peers/REFERENCE.md
  mesh,          ///< BodyOptions::mesh, given by the app (e.g. read from a .obj)
};

/// A triangle mesh in body coordinates (C at the origin), counter-clockwise = outside.
struct BodyMesh {
  std::vector<float> positions;       ///< x, y, z per vertex
  std::vector<std::uint32_t> indices; ///< three per triangle, each < positions.size() / 3
};

struct BodyOptions {
  BodyKind kind = BodyKind::standard;
  BodyMesh mesh;                       ///< used only when kind == BodyKind::mesh
  float scale = 1.0f;                  ///< uniform scale about C, > 0
  /// Opacity of the final pose, in (0, 1]. Translucent by default so that v₀, v₁ and the
  /// rhombus, which start at corners *inside* the body, stay readable.
  float opacity = 0.45f;
  float ghost_opacity = 0.18f;         ///< opacity of the initial-pose ghost, in (0, 1]
  bool edges = true;                   ///< draw the body's feature edges (crease angle > 30°)
};

enum class Projection { orthographic, perspective };

/// Camera on a sphere about the scene centre, matplotlib-compatible: azimuth from +x towards +y
/// in the xy-plane, elevation above it, z up. REFERENCE.md: elevation 15°, azimuth 20°.
struct CameraOptions {
  /// Default: a view of the reference rotation (ω ∝ (0.3, 0.5, 0.81), v₀ = (1, 0.6, 0.3)) that
  /// shows the rhombus nearly face-on and the disc D open (e·ω ≈ 0.6).
  double azimuth_deg = -80.0;
  double elevation_deg = 40.0;
  /// Distance from the scene centre (world units). nullopt = auto-fit: the whole figure fits
  /// inside the frame with `margin` to spare. For orthographic views the distance only places
  /// the near/far planes; the framing follows the scene bounds either way.
  std::optional<double> distance;
  Projection projection = Projection::orthographic;
  double fov_deg = 30.0;               ///< vertical field of view, perspective only, in (0, 120)
  double margin = 0.06;                ///< auto-fit: free border, as a fraction of the smaller image side
  /// Auto-fit for a view from any azimuth at this elevation (camera orbits): the figure is
  /// framed as if turned through every angle about z, so each frame of the orbit gets the same
  /// scale and centre and the picture does not breathe.
  bool fit_every_azimuth = false;
};

enum class Theme {
  light,  ///< white background, dark ink — for print and lecture notes
  dark,   ///< near-black background, light ink — for slides
};

struct StyleOptions {
  Theme theme = Theme::light;
  bool transparent_background = false; ///< background alpha 0 (the PNG keeps an alpha channel)
  bool colorblind_safe = false;        ///< Okabe–Ito palette instead of the default one
  /// Width of the vector shafts and lines, output pixels. nullopt = 3.0 px at a 720 px smaller
  /// image side, proportionally otherwise, at least 1.5 px.
  /// Thin lines (rhombus sides, path, drop lines) are drawn at 0.6 of it.
  std::optional<float> line_width_px;
  /// Label font size, output pixels. nullopt = 22 px at a 720 px smaller image side,
  /// proportionally otherwise, at least 11 px (kMinTextPx).
  std::optional<float> label_font_px;
  /// The label font: a fontconfig family or a font file (rotviz/render/figure/label_font.hpp).
  std::string label_typeface = "STIXGeneral";
  /// How the labels of vectors (v, d, ω, c) are marked (rotviz/render/figure/label_text.hpp).
  VectorDecoration vector_decoration = VectorDecoration::plain;
};

enum class Corner { top_left, top_right, bottom_left, bottom_right };

/// The sections of the panel, in the order a scene lists them (`[overlay] rows`; what each says:
/// rotviz/render/figure/panel.hpp). The default is the general set: matrix, angle_axis, gibbs,
/// residual; the other four give a section of the notes its own identities with their numbers.
enum class PanelSection {
  matrix,        ///< A, det A, ‖AᵀA − I‖
  angle_axis,    ///< φ, ω, λ₁, λ₂,₃ with the eigenvalue circle
  gibbs,         ///< b and B (§4, eq. (1))
  residual,      ///< ‖d⁻ − B d⁺‖
  rhombus,       ///< §2: d⁺·d⁻ = 0, |v₀| = |v₁|, B d⁺ = d⁻
  eigenvectors,  ///< §3: c₂, c₃ and the eigenvalues they belong to
  euler,         ///< §3.1: the Euler angles the rotation was given in
  tan_half,      ///< §4: tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*| = |b|
};

struct PanelSectionName {
  const char* name;
  PanelSection section;
};
inline constexpr PanelSectionName kPanelSectionNames[] = {
    {"matrix", PanelSection::matrix},       {"angle_axis", PanelSection::angle_axis},
    {"gibbs", PanelSection::gibbs},         {"residual", PanelSection::residual},
    {"rhombus", PanelSection::rhombus},     {"eigenvectors", PanelSection::eigenvectors},
    {"euler", PanelSection::euler},         {"tan_half", PanelSection::tan_half}};

/// The Euler angles a rotation was given in (rotation.euler, --euler), for the panel's euler
/// section: the order as written ("ZYX": upper case intrinsic) and the angles in degrees.
struct GivenEulerAngles {
  std::string order;
  std::array<double, 3> angles_deg{};
};

/// The baked-in ImGui panel (A, φ, ω, b, B, eigenvalues, residuals).
struct OverlayOptions {
  bool enabled = true;
  Corner corner = Corner::top_left;
  float scale = 1.0f;                  ///< multiplies the automatic size (∝ output height), > 0
  /// The panel's sections, in order, each at most once (an animation frame adds its block after them).
  std::vector<PanelSection> rows = {PanelSection::matrix, PanelSection::angle_axis, PanelSection::gibbs,
                                    PanelSection::residual};
  /// Set when the rotation was given as Euler angles (the euler section prints them).
  std::optional<GivenEulerAngles> euler;
};

struct OutputOptions {
  int width = 1280;                    ///< output pixels, 1..8192
  int height = 720;                    ///< output pixels, 1..8192
  /// Render at supersample × the size and downsample (box filter in linear light, print quality).
  /// 1..4; combined with 4× MSAA. width·supersample and height·supersample must be ≤ 8192.
  int supersample = 1;
};

struct FigureOptions {
  FigureElements show;
  BodyOptions body;
  CameraOptions camera;
  StyleOptions style;
  OverlayOptions overlay;
  OutputOptions output;
};

}  // namespace rotviz::render::figure
