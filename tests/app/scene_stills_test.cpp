// SPDX-License-Identifier: MIT
// The shipped scenes' stills draw what their section is about (issue 22), measured on the
// figure `rotviz render` builds from the scene file (still_request, build_figure):
// the reference camera shows d⁺ ⊥ d⁻ as a right angle on screen, and path_comparison's still
// shows the two paths' bodies apart, not at their common end A.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <variant>

#include <glm/glm.hpp>

#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/visibility.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::app {
namespace {

render::figure::Figure still_figure(const Scene& scene) {
  const FigureRequest r = still_request(scene);
  return render::figure::build_figure(r.input, r.options, render::figure::make_body(r.options.body));
}

/// The arrow of element `e` as drawn, projected: its screen direction (pixels, y down).
std::optional<glm::vec2> screen_direction(const render::figure::Figure& fig, render::figure::Element e) {
  for (const render::figure::Primitive& p : fig.primitives)
    if (const auto* a = std::get_if<render::figure::Arrow>(&p); a && a->element == e)
      return glm::vec2(fig.camera.to_pixel(a->to)) - glm::vec2(fig.camera.to_pixel(a->from));
  return std::nullopt;
}

/// The acute angle between the screen lines of d⁺ and d⁻, in degrees.
double diagonals_screen_angle_deg(const render::figure::Figure& fig) {
  const auto p = screen_direction(fig, render::figure::Element::d_plus), m = screen_direction(fig, render::figure::Element::d_minus);
  if (!p || !m) return -1;
  const double c = std::abs(glm::dot(*p, *m)) / (glm::length(*p) * glm::length(*m));
  return std::acos(std::min(1.0, c)) * 180.0 / M_PI;
}

TEST(SceneStills, TheReferenceCameraShowsTheDiagonalsAtARightAngle) {
  Scene scene = load_scene(ROTVIZ_SCENES_DIR "/reference.toml");
  const render::figure::Figure fig = still_figure(scene);
  const double angle = diagonals_screen_angle_deg(fig);
  EXPECT_GE(angle, 80.0) << "d⁺ and d⁻ are " << angle << "° apart on screen";  // 83.7° at azimuth −140°, elevation 50°
  // Neither diagonal is seen end on: each keeps most of its length on screen.
  for (const render::figure::Element e : {render::figure::Element::d_plus, render::figure::Element::d_minus}) {
    for (const render::figure::Primitive& p : fig.primitives)
      if (const auto* a = std::get_if<render::figure::Arrow>(&p); a && a->element == e) {
        const float world = glm::length(a->to - a->from) / fig.camera.world_per_pixel;
        EXPECT_GE(glm::length(*screen_direction(fig, e)), 0.75f * world) << render::figure::element_name(e);
      }
  }
  // The camera before issue 22 (azimuth 20°, elevation 15°) showed them 8° apart: the measure sees it.
  scene.figure.camera.azimuth_deg = 20;
  scene.figure.camera.elevation_deg = 15;
  EXPECT_LT(diagonals_screen_angle_deg(still_figure(scene)), 10.0);
}

TEST(SceneStills, TheReferenceFixtureHasTheSceneFilesCamera) {
  const Scene scene = load_scene(ROTVIZ_SCENES_DIR "/reference.toml");
  const render::figure::FigureOptions o = render::testing::reference_options();
  EXPECT_EQ(o.camera.azimuth_deg, scene.figure.camera.azimuth_deg);
  EXPECT_EQ(o.camera.elevation_deg, scene.figure.camera.elevation_deg);
  EXPECT_EQ(o.camera.projection, scene.figure.camera.projection);
  EXPECT_EQ(o.body.kind, scene.figure.body.kind);
  EXPECT_EQ(o.body.opacity, scene.figure.body.opacity);
}

/// True when the opaque body of `fig` covers the screen point `q` (pixels): a ray from the eye
/// through it meets the body, so some point of that ray in front of the body is hidden.
bool on_opaque_body(const render::figure::Figure& fig, glm::vec2 q) {
  for (const render::figure::Primitive& p : fig.primitives) {
    const auto* s = std::get_if<render::figure::Surface>(&p);
    if (!s || s->translucent()) continue;
    for (std::size_t t = 0; t + 2 < s->indices.size(); t += 3) {
      glm::vec2 v[3];
      for (int k = 0; k < 3; ++k) v[k] = glm::vec2(fig.camera.to_pixel(s->positions[s->indices[t + k]]));
      auto side = [&](int a, int b) { return (v[b].x - v[a].x) * (q.y - v[a].y) - (v[b].y - v[a].y) * (q.x - v[a].x); };
      const float d0 = side(0, 1), d1 = side(1, 2), d2 = side(2, 0);
      if ((d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0)) return true;
    }
  }
  return false;
}

TEST(SceneStills, TheReferencesV1LabelSitsBesideItsVisibleTipOffTheBox) {
  // v₁'s tip is a corner of the opaque box and its shaft lies inside it: the label goes beside
  // the tip, outside the box (on the box face, beside the hidden shaft, it named the box).
  const Scene scene = load_scene(ROTVIZ_SCENES_DIR "/reference.toml");
  const render::figure::Figure fig = still_figure(scene);
  const render::figure::FigureLabels labels = render::figure::lay_out_labels(fig);
  bool seen = false;
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {
    if (fig.labels[i].element != render::figure::Element::v1) continue;
    seen = true;
    ASSERT_TRUE(anchor_visible(fig, fig.labels[i].world));
    const render::figure::LaidOutLabel& l = labels.labels.at(i);
    ASSERT_TRUE(l.drawn);
    const render::figure::Rect& b = l.box;
    int on_box = 0;
    for (int y = 0; y <= 4; ++y)
      for (int x = 0; x <= 4; ++x) on_box += on_opaque_body(fig, glm::mix(b.min, b.max, glm::vec2(x / 4.0f, y / 4.0f)));
    EXPECT_LE(on_box, 2) << "v₁'s label lies on the opaque box (" << on_box << " of 25 points)";
    const glm::vec2 tip = l.anchor;
    const glm::vec2 near = glm::clamp(tip, b.min, b.max);
    EXPECT_LE(glm::length(near - tip), b.max.y - b.min.y) << "v₁'s label is not beside its tip";
  }
  EXPECT_TRUE(seen);
}

TEST(SceneStills, PathComparisonsStillShowsBothBodiesHalfWay) {
  const Scene scene = load_scene(ROTVIZ_SCENES_DIR "/path_comparison.toml");
  ASSERT_TRUE(scene.animation.compare);
  const FigureRequest r = still_request(scene);
  ASSERT_TRUE(r.extras.t.has_value());
  EXPECT_EQ(*r.extras.t, 0.5);
  ASSERT_TRUE(r.input.motion && r.input.motion->compare_pose);
  // 140°: the geodesic body at 70°, the Cayley body at 2 atan(0.5 tan 70°) = 107.9°.
  EXPECT_NEAR(*r.extras.angle_t_rad * 180 / M_PI, 70.0, 1e-9);
  EXPECT_NEAR(*r.extras.compare_angle_rad * 180 / M_PI, 107.895, 1e-3);
  const render::figure::Figure fig = still_figure(scene);
  // Both bodies are drawn, and the two points P(t) are far apart on screen.
  std::optional<glm::vec2> p1, compare;
  bool body = false, other = false;
  for (const render::figure::Primitive& p : fig.primitives) {
    if (const auto* s = std::get_if<render::figure::Surface>(&p)) {
      body = body || s->element == render::figure::Element::body;
      other = other || s->element == render::figure::Element::compare;
    }
    if (const auto* a = std::get_if<render::figure::Arrow>(&p)) {
      if (a->element == render::figure::Element::v1) p1 = glm::vec2(fig.camera.to_pixel(a->to));
      if (a->element == render::figure::Element::compare) compare = glm::vec2(fig.camera.to_pixel(a->to));
    }
  }
  EXPECT_TRUE(body && other);
  ASSERT_TRUE(p1 && compare);
  EXPECT_GT(glm::length(*p1 - *compare), 0.1f * static_cast<float>(fig.camera.height));
  // Another scene's still stays the pose A.
  EXPECT_FALSE(still_request(load_scene(ROTVIZ_SCENES_DIR "/reference.toml")).input.motion.has_value());
}

}  // namespace
}  // namespace rotviz::app
