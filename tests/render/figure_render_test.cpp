// SPDX-License-Identifier: MIT
/// Rendering tests on the reference figure (shared/peers/REFERENCE.md): pixels at known projected
/// positions, depth testing, translucency against D, determinism, the overlay hook, options.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/palette.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render {
namespace {

struct Rgba {
  int r, g, b, a;
};
Rgba at(const image::Image& img, glm::vec3 px) {
  const int x = static_cast<int>(px.x), y = static_cast<int>(px.y);
  EXPECT_TRUE(x >= 0 && y >= 0 && x < img.width && y < img.height) << "pixel " << x << "," << y << " off the image";
  const std::uint8_t* p = img.pixel(std::clamp(x, 0, img.width - 1), std::clamp(y, 0, img.height - 1));
  return {p[0], p[1], p[2], p[3]};
}
std::string str(Rgba c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ", " +
         std::to_string(c.a) + ")";
}

/// Lit body colour: a positive multiple of REFERENCE's (0.80, 0.76, 0.66) (Lambert scales all
/// channels alike). 0.035 of slack in the ratios: 8-bit rounding of dark faces and the faint
/// specular term (≤ 0.1 white) move them by less than that.
::testing::AssertionResult is_body_colour(Rgba c) {
  if (c.r < 40) return ::testing::AssertionFailure() << str(c) << " is too dark for the body";
  const double g = c.g / double(c.r), b = c.b / double(c.r);
  // The light palette's body hue (shading scales its channels alike): g/r and b/r.
  const glm::vec3 body = figure::make_palette(figure::StyleOptions{}).body;
  if (std::abs(g - body.g / body.r) > 0.035 || std::abs(b - body.b / body.r) > 0.035)
    return ::testing::AssertionFailure() << str(c) << " is not the body colour (g/r " << g << ", b/r " << b << ")";
  return ::testing::AssertionSuccess();
}

class FigureRender : public ::testing::Test {
 protected:
  static gl::Renderer& renderer() {
    static gl::Renderer r;
    return r;
  }
  static figure::FigureInput reference_input() {
    return figure::figure_input(testing::reference_analysis(), testing::reference_matrix());
  }
  /// A point of the drawn body: the centre of the face of the box (2.0 × 1.2 × 0.6, posed by A)
  /// that faces the camera most.
  static glm::vec3 most_visible_face_centre(const figure::Camera& cam) {
    const glm::mat3 a = figure::to_glm(testing::reference_matrix());
    const glm::vec3 centres[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 0.6f, 0}, {0, -0.6f, 0}, {0, 0, 0.3f}, {0, 0, -0.3f}};
    glm::vec3 best{};
    float best_dot = -2.0f;
    for (const glm::vec3& c : centres) {
      const float d = glm::dot(glm::normalize(a * c), cam.to_eye);
      if (d > best_dot) best_dot = d, best = a * c;
    }
    return best;
  }
};

TEST_F(FigureRender, ReferenceHasTheRequestedSizeAndContent) {
  const figure::FigureOptions o = testing::reference_options();
  const image::Image img = renderer().render(reference_input(), o);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  ASSERT_EQ(img.rgba.size(), 1280u * 720u * 4u);
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4)
    if (img.rgba[i] != 255 || img.rgba[i + 1] != 255 || img.rgba[i + 2] != 255) ++drawn;
  // The framed figure (body, disc of radius 1.3·scene) covers a large part of the frame: 15 % from
  // the scene file's camera (−140°, 50°: D seen from above, the box along it), 20 % and more from
  // the older 20°/15°.
  EXPECT_GT(drawn, img.rgba.size() / 4 / 10) << "less than a tenth of the pixels drawn";
  EXPECT_LT(drawn, img.rgba.size() / 4 * 9 / 10) << "background almost gone: framing is off";
}

TEST_F(FigureRender, CornerIsBackgroundAndVisibleFaceIsBody) {
  figure::FigureOptions o = testing::reference_options();
  o.show.plane = false;  // nothing in front of the body
  const image::Image img = renderer().render(reference_input(), o);
  const figure::Figure fig = renderer().build(reference_input(), o);
  const Rgba corner = at(img, {1.5f, 1.5f, 0});
  EXPECT_EQ(corner.r, 255);
  EXPECT_EQ(corner.g, 255);
  EXPECT_EQ(corner.b, 255);
  EXPECT_EQ(corner.a, 255);
  EXPECT_TRUE(is_body_colour(at(img, fig.camera.to_pixel(most_visible_face_centre(fig.camera)))));
}

TEST_F(FigureRender, AxisNearItsTipHasTheAxisColour) {
  figure::FigureOptions o = testing::reference_options();
  o.show.labels = true;  // the ω label anchor is the tip of the axis
  const figure::Figure fig = renderer().build(reference_input(), o);
  const image::Image img = renderer().render(reference_input(), o);
  const figure::LabelAnchor* omega = nullptr;
  for (const figure::LabelAnchor& l : fig.labels)
    if (l.id == figure::LabelId::omega) omega = &l;
  ASSERT_NE(omega, nullptr);
  // 10 % back from the tip: on the shaft, above D and clear of the body. Axis ink is 0.15 grey,
  // lit at most to 0.15·1.0 + 0.1 highlight ≈ 64/255.
  const Rgba c = at(img, fig.camera.to_pixel(0.9f * omega->world));
  EXPECT_LT(std::max({c.r, c.g, c.b}), 90) << str(c);
  EXPECT_LT(std::abs(c.r - c.b), 12) << str(c) << " is not grey";
}

TEST_F(FigureRender, OpaqueBodyHidesTheArrowInsideIt) {
  // v₁ = A v₀ is a corner of the drawn body, so the arrow C → v₁ runs inside it.
  figure::FigureOptions o = testing::reference_options();
  o.show.plane = false;
  o.show.d_plus = false;
  o.show.rhombus = false;
  o.show.arc = false;
  const figure::FigureInput in = reference_input();
  const figure::Figure fig = renderer().build(in, o);
  const glm::vec3 px = fig.camera.to_pixel(0.5f * *in.v1);
  const Rgba hidden = at(renderer().render(in, o), px);
  EXPECT_TRUE(is_body_colour(hidden)) << "the v1 arrow shows through the opaque body";
  o.show.body = false;  // control: the same point is the arrow's red (0.85, 0.18, 0.15) without it
  const figure::Figure bodiless = renderer().build(in, o);  // auto-fit frames the smaller scene anew
  const Rgba shown = at(renderer().render(in, o), bodiless.camera.to_pixel(0.5f * *in.v1));
  EXPECT_GT(shown.r, shown.g + 60) << str(shown);
  EXPECT_GT(shown.r, shown.b + 60) << str(shown);
}

TEST_F(FigureRender, PlaneTintsTheBodyOnlyOnItsFarSide) {
  // The disc D (alpha 0.35, blue) is drawn over the body where the body is behind it, and is
  // hidden by the body where the body is in front: sample the visible face on both sides of D.
  figure::FigureOptions o = testing::reference_options();
  // A view in which D crosses the box's two largest faces, both turned towards the eye (from the
  // reference scene's camera, −140°/50°, neither is).
  o.camera.azimuth_deg = 20.0;
  o.camera.elevation_deg = 15.0;
  o.show.v0 = o.show.v1 = o.show.d_plus = o.show.d_minus = o.show.rhombus = o.show.arc = false;
  o.show.axis = true;  // keeps the framing of the reference; the axis is thin and is not sampled
  const figure::FigureInput in = reference_input();
  const figure::Figure fig = renderer().build(in, o);
  const image::Image img = renderer().render(in, o);
  const glm::vec3 omega = *in.axis;
  const float eye_side = glm::dot(omega, fig.camera.to_eye);
  int near_checked = 0, far_checked = 0;
  // Walk across the face centres of the box; classify each by its side of D.
  const glm::mat3 a = figure::to_glm(testing::reference_matrix());
  for (float u = -0.8f; u <= 0.8f; u += 0.2f)
    for (float v = -0.5f; v <= 0.5f; v += 0.25f)
      for (const glm::vec3& local : {glm::vec3(u, v, 0.3f), glm::vec3(u, v, -0.3f)}) {
        const glm::vec3 n = a * glm::vec3(0, 0, local.z > 0 ? 1 : -1);
        if (glm::dot(n, fig.camera.to_eye) < 0.2f) continue;  // face not towards us
        const glm::vec3 p = a * local;
        const float side = glm::dot(omega, p) * (eye_side > 0 ? 1.0f : -1.0f);
        if (std::abs(side) < 0.1f) continue;  // too close to the section line
        glm::vec3 q = fig.camera.to_pixel(p);
        // the disc must cover the point's pixel on screen for the far side to be tinted
        const glm::vec3 ray_hit = p - (glm::dot(omega, p) / glm::dot(omega, fig.camera.to_eye)) * fig.camera.to_eye;
        const bool under_disc = glm::length(ray_hit) < 0.95f * 1.3f * 1.2083f;
        const Rgba c = at(img, q);
        if (side > 0) {
          EXPECT_TRUE(is_body_colour(c)) << "near side at " << u << "," << v;
          ++near_checked;
        } else if (under_disc) {
          EXPECT_GT(c.b, c.r) << "far side not tinted by D: " << str(c) << " at " << u << "," << v;
          ++far_checked;
        }
      }
  EXPECT_GT(near_checked, 3);
  EXPECT_GT(far_checked, 3);
}

TEST_F(FigureRender, SameInputGivesIdenticalPixels) {
  const figure::FigureOptions o;  // the default figure: translucent body, every kind of primitive
  const image::Image a = renderer().render(reference_input(), o);
  const image::Image b = renderer().render(reference_input(), o);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a.rgba == b.rgba);
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(FigureDeterminism, SamePixelsWithOneAndTwoLlvmpipeThreads) {
  // llvmpipe reads LP_NUM_THREADS when its screen is created: one process per setting.
  const std::string tool = ROTVIZ_FIGURE_DUMP;
  const std::string base = ::testing::TempDir() + "rotviz_det_" + std::to_string(::getpid());
  for (const char* n : {"1", "2"}) {
    const std::string cmd = "LP_NUM_THREADS=" + std::string(n) + " '" + tool + "' '" + base + "_" + n + ".rgba'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const std::string one = slurp(base + "_1.rgba"), two = slurp(base + "_2.rgba");
  std::remove((base + "_1.rgba").c_str());
  std::remove((base + "_2.rgba").c_str());
  ASSERT_EQ(one.size(), 2u * 1280u * 720u * 4u);
  EXPECT_TRUE(one == two) << "pixels differ between LP_NUM_THREADS=1 and 2";
}

TEST_F(FigureRender, TransparentBackgroundHasAlphaZeroOutsideTheFigure) {
  figure::FigureOptions o = testing::reference_options();
  o.style.transparent_background = true;
  o.show.plane = false;
  const image::Image img = renderer().render(reference_input(), o);
  const figure::Figure fig = renderer().build(reference_input(), o);
  EXPECT_EQ(at(img, {1.5f, 1.5f, 0}).a, 0);
  const Rgba body = at(img, fig.camera.to_pixel(most_visible_face_centre(fig.camera)));
  EXPECT_EQ(body.a, 255);
  EXPECT_TRUE(is_body_colour(body));
}

TEST_F(FigureRender, SupersampledFigureHasTheOutputSizeAndLooksTheSame) {
  figure::FigureOptions o = testing::reference_options();
  o.output.width = 320;
  o.output.height = 180;
  const image::Image plain = renderer().render(reference_input(), o);
  o.output.supersample = 2;
  const image::Image ss = renderer().render(reference_input(), o);
  ASSERT_EQ(ss.width, 320);
  ASSERT_EQ(ss.height, 180);
  // Same framing and widths in output pixels: mean absolute difference of a few levels
  // (edges anti-aliased differently), far below that of a shifted or rescaled figure.
  double diff = 0;
  for (std::size_t i = 0; i < ss.rgba.size(); ++i) diff += std::abs(int(ss.rgba[i]) - int(plain.rgba[i]));
  EXPECT_LT(diff / static_cast<double>(ss.rgba.size()), 3.0);
}

TEST_F(FigureRender, LabelAnchorsProjectInsideTheImage) {
  figure::FigureOptions o;
  o.show.eigenbasis = true;
  const figure::Figure fig = renderer().build(reference_input(), o);
  for (figure::LabelId id : {figure::LabelId::v0, figure::LabelId::v1, figure::LabelId::d_plus, figure::LabelId::d_minus, figure::LabelId::omega, figure::LabelId::phi,
                     figure::LabelId::plane, figure::LabelId::fixed_point, figure::LabelId::c2, figure::LabelId::c3}) {
    const auto it = std::find_if(fig.labels.begin(), fig.labels.end(), [&](const figure::LabelAnchor& l) { return l.id == id; });
    ASSERT_NE(it, fig.labels.end()) << "no anchor for label " << static_cast<int>(id);
    const glm::vec3 p = fig.camera.to_pixel(it->world);
    EXPECT_TRUE(p.x >= 0 && p.y >= 0 && p.x < fig.camera.width && p.y < fig.camera.height) << it->text;
  }
  o.show.labels = false;
  EXPECT_TRUE(renderer().build(reference_input(), o).labels.empty());
}

TEST_F(FigureRender, OverlayPassDrawsIntoTheImageBeforeReadback) {
  figure::FigureOptions o = testing::reference_options();
  int calls = 0;
  const image::Image img = renderer().render(reference_input(), o, [&](const gl::OverlayFrame& f) {
    ++calls;
    EXPECT_EQ(f.width, 1280);
    EXPECT_EQ(f.height, 720);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, f.height - 10, 10, 10);  // GL's y is up: the top-left 10 × 10 pixels
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  });
  EXPECT_EQ(calls, 1);
  const Rgba c = at(img, {5, 5, 0});
  EXPECT_EQ(c.r, 255);
  EXPECT_EQ(c.g, 0);
  EXPECT_EQ(c.b, 0);
  EXPECT_EQ(at(img, {15, 15, 0}).g, 255) << "the overlay leaked outside its rectangle";
}

TEST_F(FigureRender, OutOfRangeOptionsThrowNamingTheField) {
  figure::FigureOptions o;
  o.output.supersample = 5;
  try {
    renderer().render(reference_input(), o);
    FAIL() << "supersample 5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("output.supersample"), std::string::npos) << e.what();
  }
  o = figure::FigureOptions{};
  o.output.width = 0;
  EXPECT_THROW(renderer().render(reference_input(), o), std::invalid_argument);
  o = figure::FigureOptions{};
  o.body.opacity = 0.0f;
  EXPECT_THROW(renderer().render(reference_input(), o), std::invalid_argument);
}

TEST_F(FigureRender, AnimationFramesShareOneCamera) {
  // Auto-fit uses the body at identity and at A, not at A(t): frames do not zoom or shift.
  const figure::FigureOptions o;
  const core::RotationAnalysis a = testing::reference_analysis();
  const figure::Figure last = renderer().build(figure::figure_input(a, testing::reference_matrix()), o);
  const Eigen::Matrix3d half = core::rotation_from_axis_angle(*a.axis, 0.5 * *a.angle_rad);
  const figure::Figure middle = renderer().build(figure::figure_input(a, half), o);
  EXPECT_TRUE(last.camera.view_projection() == middle.camera.view_projection());
  EXPECT_NE(gl::tessellate(last).opaque.vertices.size(), 0u);
}

TEST_F(FigureRender, DegenerateRotationsRenderWhatExists) {
  figure::FigureOptions o;
  o.output.width = 320;
  o.output.height = 180;
  o.show.eigenbasis = true;
  const Eigen::Vector3d v0(1.0, 0.6, 0.3);
  auto labels_of = [&](const Eigen::Matrix3d& a, const Eigen::Vector3d& p) {
    const core::RotationAnalysis an = core::analyze(a, p);
    const image::Image img = renderer().render(an, o, a);
    EXPECT_EQ(img.width, 320);
    std::vector<figure::LabelId> ids;
    for (const figure::LabelAnchor& l : renderer().build(figure::figure_input(an, a), o).labels) ids.push_back(l.id);
    return ids;
  };
  auto has = [](const std::vector<figure::LabelId>& ids, figure::LabelId id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  // φ = 0: no axis, no D, no arc, d⁻ = 0; v₀ = v₁ and d⁺ = 2v₀ remain.
  const auto identity = labels_of(Eigen::Matrix3d::Identity(), v0);
  ASSERT_TRUE(core::analyze(Eigen::Matrix3d::Identity(), v0).classification == core::Classification::rotation);
  EXPECT_FALSE(has(identity, figure::LabelId::omega));
  EXPECT_FALSE(has(identity, figure::LabelId::plane));
  EXPECT_FALSE(has(identity, figure::LabelId::phi));
  EXPECT_FALSE(has(identity, figure::LabelId::d_minus));
  EXPECT_TRUE(has(identity, figure::LabelId::d_plus));
  // φ = π about z with v₀ in D: d⁺ = 0 (not drawn), d⁻ = −2v₀, the arc is a half circle.
  const Eigen::Matrix3d half_turn = core::rotation_from_axis_angle(Eigen::Vector3d::UnitZ(), M_PI);
  const auto pi = labels_of(half_turn, Eigen::Vector3d(1.0, 0.5, 0.0));
  EXPECT_FALSE(has(pi, figure::LabelId::d_plus));
  EXPECT_TRUE(has(pi, figure::LabelId::d_minus));
  EXPECT_TRUE(has(pi, figure::LabelId::phi));
  EXPECT_TRUE(has(pi, figure::LabelId::c2));
  // v₀ on the axis: v₀* = 0, so no projections, path or arc; the axis and D remain.
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  const auto on_axis = labels_of(testing::reference_matrix(), 1.2 * axis);
  EXPECT_FALSE(has(on_axis, figure::LabelId::phi));
  EXPECT_FALSE(has(on_axis, figure::LabelId::v0_star));
  EXPECT_TRUE(has(on_axis, figure::LabelId::omega));
  EXPECT_TRUE(has(on_axis, figure::LabelId::plane));
}

TEST_F(FigureRender, UserMeshBodyIsDrawnAndBadIndicesAreRejected) {
  figure::FigureOptions o = testing::reference_options();
  o.show.plane = false;
  o.body.kind = figure::BodyKind::mesh;
  // A tetrahedron around C, big enough to cover the centre of the image.
  o.body.mesh.positions = {1.2f, 0, -0.4f, -0.6f, 1.0f, -0.4f, -0.6f, -1.0f, -0.4f, 0, 0, 1.2f};
  o.body.mesh.indices = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};
  const image::Image img = renderer().render(reference_input(), o);
  const figure::Figure fig = renderer().build(reference_input(), o);
  const glm::vec3 centre = fig.camera.to_pixel(glm::vec3(0.0f));
  EXPECT_TRUE(is_body_colour(at(img, centre + glm::vec3(0, 25, 0))));
  o.body.mesh.indices.back() = 4;
  EXPECT_THROW(renderer().render(reference_input(), o), std::invalid_argument);
}

TEST(EigenGlm, MatrixAndVectorKeepTheirMeaning) {
  const Eigen::Matrix3d a = testing::reference_matrix();
  const Eigen::Vector3d v(1.0, 0.6, 0.3);
  const glm::vec3 lhs = figure::to_glm(a) * figure::to_glm(v);
  const glm::vec3 rhs = figure::to_glm(Eigen::Vector3d(a * v));
  EXPECT_LT(glm::length(lhs - rhs), 1e-6f);
  EXPECT_FLOAT_EQ(figure::to_glm(a)[0][1], static_cast<float>(a(1, 0)));  // column 0, row 1
}

TEST(FigureInputFromCore, NonRotationIsRefused) {
  const Eigen::Matrix3d reflection = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW(figure::figure_input(core::analyze(reflection), reflection), std::invalid_argument);
}

}  // namespace
}  // namespace rotviz::render
