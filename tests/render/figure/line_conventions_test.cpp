// SPDX-License-Identifier: MIT
/// Issue 11's textbook line conventions in the figure model (rotviz/render/figure/figure.cpp
/// body()): a body's silhouette edges get a wider pen than its inner (crease) edges, and every
/// outline carries a hidden pen, lighter and thinner, for its parts behind a body's surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render::figure {
namespace {

float cross2(glm::vec2 o, glm::vec2 a, glm::vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Andrew's monotone chain: the convex hull, counter-clockwise.
std::vector<glm::vec2> hull(std::vector<glm::vec2> p) {
  std::sort(p.begin(), p.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<glm::vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

float distance_to_boundary(const std::vector<glm::vec2>& h, glm::vec2 q) {
  float best = 1e30f;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const glm::vec2 a = h[i], b = h[(i + 1) % h.size()], d = b - a;
    const float t = std::clamp(glm::dot(q - a, d) / glm::dot(d, d), 0.0f, 1.0f);
    best = std::min(best, glm::length(q - (a + t * d)));
  }
  return best;
}

TEST(LineConventions, SilhouettesOfAConvexBodyAreItsHullAndWider) {
  FigureOptions o = testing::reference_options();  // the opaque reference box: convex
  o.body.edges = true;
  // A general direction, three faces seen (from the reference scene's camera, −140°/50°, the
  // test counts two creases and one hull edge as narrow as a crease).
  o.camera.azimuth_deg = 20.0;
  o.camera.elevation_deg = 15.0;
  const Figure fig = build_figure(figure_input(testing::reference_analysis(), testing::reference_matrix()), o,
                                  make_body(o.body));
  std::vector<glm::vec2> corners;
  std::vector<const Polyline*> outline;
  for (const Primitive& p : fig.primitives) {
    if (const auto* s = std::get_if<Surface>(&p); s && s->element == Element::body)
      for (const glm::vec3& q : s->positions) corners.push_back(glm::vec2(fig.camera.to_pixel(q)));
    if (const auto* l = std::get_if<Polyline>(&p); l && l->element == Element::body && l->role == LineRole::outline)
      outline.push_back(l);
  }
  ASSERT_FALSE(corners.empty());
  ASSERT_FALSE(outline.empty());
  const std::vector<glm::vec2> h = hull(corners);
  float silhouette_w = 0.0f, crease_w = 1e30f;
  int silhouettes = 0, creases = 0;
  for (const Polyline* l : outline) {
    // The hidden-edge convention (issue 22): an opaque body hides its own back edges.
    EXPECT_FALSE(l->hidden.has_value()) << "an opaque body's outline has no hidden pen";
    for (std::size_t i = 0; i + 1 < l->points.size(); ++i) {
      const glm::vec2 a(fig.camera.to_pixel(l->points[i])), b(fig.camera.to_pixel(l->points[i + 1]));
      const bool on_hull = distance_to_boundary(h, a) < 0.5f && distance_to_boundary(h, b) < 0.5f &&
                           distance_to_boundary(h, 0.5f * (a + b)) < 0.5f;
      if (on_hull) {
        ++silhouettes;
        silhouette_w = std::max(silhouette_w, l->pen.width.px);
      } else {
        ++creases;
        crease_w = std::min(crease_w, l->pen.width.px);
      }
    }
  }
  EXPECT_GE(silhouettes, 4);  // a box's outline seen from a general direction: 6 edges
  EXPECT_GE(creases, 3);      // the 3 edges meeting at the corner nearest the eye (and the hidden ones)
  // Every hull segment is wide, every inner one narrow: the narrowest silhouette stroke is wider
  // than the widest crease stroke.
  float narrowest_silhouette = 1e30f, widest_crease = 0.0f;
  for (const Polyline* l : outline)
    for (std::size_t i = 0; i + 1 < l->points.size(); ++i) {
      const glm::vec2 a(fig.camera.to_pixel(l->points[i])), b(fig.camera.to_pixel(l->points[i + 1]));
      const bool on_hull = distance_to_boundary(h, 0.5f * (a + b)) < 0.5f && distance_to_boundary(h, a) < 0.5f &&
                           distance_to_boundary(h, b) < 0.5f;
      (on_hull ? narrowest_silhouette : widest_crease) =
          on_hull ? std::min(narrowest_silhouette, l->pen.width.px) : std::max(widest_crease, l->pen.width.px);
    }
  EXPECT_GT(narrowest_silhouette, 1.3f * widest_crease);
  EXPECT_GT(silhouette_w, crease_w);
}

TEST(LineConventions, HiddenPenIsLighterTowardsTheBackground) {
  for (Theme theme : {Theme::light, Theme::dark}) {
    FigureOptions o = testing::reference_options();
    o.body.edges = true;
    o.body.opacity = 0.5f;  // glass: its far edges are seen through it (an opaque body has none)
    o.style.theme = theme;
    const Figure fig = build_figure(figure_input(testing::reference_analysis(), testing::reference_matrix()), o,
                                    make_body(o.body));
    int n = 0;
    for (const Primitive& p : fig.primitives)
      if (const auto* l = std::get_if<Polyline>(&p); l && l->role == LineRole::outline) {
        ++n;
        const glm::vec3 bg = fig.palette.background;
        ASSERT_TRUE(l->hidden.has_value()) << "a translucent body's outline has a hidden pen";
        EXPECT_LT(l->hidden->width.px, l->pen.width.px) << "hidden parts are thinner";
        EXPECT_LT(glm::length(glm::vec3(l->hidden->color) - bg), 0.85f * glm::length(glm::vec3(l->pen.color) - bg))
            << "theme " << static_cast<int>(theme);
      }
    EXPECT_GT(n, 0);
  }
}

}  // namespace
}  // namespace rotviz::render::figure
