// SPDX-License-Identifier: MIT
/// The figure model without a GL context (rotviz/render/figure/figure.hpp, primitives.hpp,
/// labels.hpp): which elements a scene has, where its primitives are in world coordinates,
/// their sizes in pixels, the label anchors and their placement.

#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <cmath>
#include <variant>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/labels.hpp"
#include "rotviz/render/figure/visibility.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render::figure {
namespace {

Figure build(const core::RotationAnalysis& a, const Eigen::Matrix3d& pose, const FigureOptions& o) {
  return build_figure(figure_input(a, pose), o, make_body(o.body));
}
Figure reference_figure(FigureOptions o = testing::reference_options()) {
  return build(testing::reference_analysis(), testing::reference_matrix(), o);
}

template <class T>
std::vector<const T*> all_of(const Figure& fig, Element e) {
  std::vector<const T*> out;
  for (const Primitive& p : fig.primitives)
    if (const T* x = std::get_if<T>(&p); x && x->element == e) out.push_back(x);
  return out;
}

::testing::AssertionResult near(glm::vec3 got, const Eigen::Vector3d& want, double tol = 1e-6) {
  const double err = std::max({std::abs(got.x - want.x()), std::abs(got.y - want.y()), std::abs(got.z - want.z())});
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << got.x << ", " << got.y << ", " << got.z << ") vs (" << want.x()
                                       << ", " << want.y() << ", " << want.z() << "), error " << err;
}

TEST(FigureModel, ReferenceSceneHasExactlyItsElements) {
  const Figure fig = reference_figure();
  // REFERENCE.md: body, axis, plane (disc, rim, the section through the body), rhombus, v₀,
  // v₁, d⁺, d⁻, arc — in drawing order; no triad, C, ghost, points, path, mark or projections.
  const std::vector<Element> want{Element::body, Element::axis, Element::plane, Element::rhombus, Element::v0,
                                  Element::v1,   Element::d_plus, Element::d_minus, Element::arc};
  EXPECT_EQ(fig.elements(), want);
  EXPECT_TRUE(fig.labels.empty());  // reference_options has labels off
  // The default figure adds what the reference leaves out.
  const Figure def = build(testing::reference_analysis(), testing::reference_matrix(), FigureOptions{});
  const std::vector<Element> elements = def.elements();
  for (Element e : {Element::frame, Element::fixed_point, Element::point, Element::path, Element::right_angle,
                    Element::projections})
    EXPECT_NE(std::find(elements.begin(), elements.end(), e), elements.end()) << element_name(e);
  EXPECT_EQ(std::find(elements.begin(), elements.end(), Element::ghost), elements.end());
}

TEST(FigureModel, DiscDIsPerpendicularToTheAxisThroughC) {
  const core::RotationAnalysis a = testing::reference_analysis();
  const Figure fig = reference_figure();
  const Disc* d = fig.plane();
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(near(d->normal, *a.axis));
  EXPECT_TRUE(near(d->centre, Eigen::Vector3d::Zero()));
  EXPECT_LT(d->color.a, 1.0f);  // translucent
  // Its rim: a whole circle of the disc's radius, in D.
  const auto rims = all_of<Arc>(fig, Element::plane);
  ASSERT_EQ(rims.size(), 1u);
  EXPECT_TRUE(rims[0]->closed);
  EXPECT_EQ(rims[0]->role, LineRole::rim);
  EXPECT_FLOAT_EQ(rims[0]->radius, d->radius);
  EXPECT_NEAR(glm::dot(rims[0]->u, d->normal), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(rims[0]->v, d->normal), 0.0f, 1e-6f);
  // The section: where D cuts the opaque box, every point in D and on the box's surface.
  const auto sections = all_of<Polyline>(fig, Element::plane);
  ASSERT_FALSE(sections.empty());
  for (const Polyline* s : sections) {
    EXPECT_EQ(s->role, LineRole::section);
    for (const glm::vec3& p : s->points) EXPECT_NEAR(glm::dot(p, d->normal), 0.0f, 1e-5f);
  }
}

TEST(FigureModel, ArrowsEndWhereTheNotesPutThem) {
  const core::RotationAnalysis a = testing::reference_analysis();
  const core::Rhombus& r = *a.rhombus;
  const Figure fig = reference_figure();
  auto the_arrow = [&](Element e) {
    const auto arrows = all_of<Arrow>(fig, e);
    EXPECT_EQ(arrows.size(), 1u) << element_name(e);
    return *arrows.at(0);
  };
  const Arrow v0 = the_arrow(Element::v0), v1 = the_arrow(Element::v1);
  const Arrow dp = the_arrow(Element::d_plus), dm = the_arrow(Element::d_minus);
  EXPECT_TRUE(near(v0.from, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(near(v0.to, r.v0));
  EXPECT_TRUE(near(v1.to, r.v1));
  EXPECT_TRUE(near(v1.to, testing::reference_matrix() * r.v0));  // v₁ = A v₀
  EXPECT_TRUE(near(dp.to, r.v0 + r.v1));                          // d⁺ from C
  EXPECT_TRUE(near(dm.from, r.v0));                               // d⁻ from P₀ to P₁
  EXPECT_TRUE(near(dm.to, r.v1));
  // The axis: both directions through C, head on +ω; below C it runs only just past the
  // lowest drawn point (a bare half-axis took a third of the picture), never longer than above.
  const Arrow axis = the_arrow(Element::axis);
  EXPECT_TRUE(near(glm::normalize(axis.to), *a.axis));
  EXPECT_TRUE(near(glm::normalize(-axis.from), *a.axis));
  EXPECT_LT(glm::length(axis.from), glm::length(axis.to));
  float lowest = 0.0f;
  for (const Primitive& p : fig.primitives)
    if (const Surface* s = std::get_if<Surface>(&p))
      for (const glm::vec3& q : s->positions) lowest = std::max(lowest, -glm::dot(q, glm::normalize(axis.to)));
  EXPECT_GT(glm::length(axis.from), lowest);
}

TEST(FigureModel, ArcRunsInDFromV0StarByPhi) {
  const core::RotationAnalysis a = testing::reference_analysis();
  const Figure fig = reference_figure();
  const auto arcs = all_of<Arc>(fig, Element::arc);
  ASSERT_EQ(arcs.size(), 1u);
  const Arc& arc = *arcs[0];
  EXPECT_FLOAT_EQ(arc.t0, 0.0f);
  EXPECT_NEAR(arc.t1, *a.angle_rad, 1e-6);
  ASSERT_TRUE(arc.head.has_value());
  const Eigen::Vector3d w = *a.axis;
  const Eigen::Vector3d v0s = a.rhombus->v0 - w.dot(a.rhombus->v0) * w, v1s = a.rhombus->v1 - w.dot(a.rhombus->v1) * w;
  EXPECT_TRUE(near(arc.u, v0s.normalized()));
  EXPECT_TRUE(near(glm::cross(arc.u, arc.v), w));  // the positive sense about ω
  // The tip, at t1, points along v₁*.
  const glm::vec3 tip = arc.centre + arc.radius * (std::cos(arc.t1) * arc.u + std::sin(arc.t1) * arc.v);
  EXPECT_TRUE(near(glm::normalize(tip), v1s.normalized(), 1e-5));
  EXPECT_NEAR(arc.radius, 0.75 * v0s.norm(), 1e-5);
}

TEST(FigureModel, SizesAreInPixelsAndWorldAlike) {
  FigureOptions o;  // 1280 × 720: 3 px lines
  const Figure fig = build(testing::reference_analysis(), testing::reference_matrix(), o);
  const float wpp = fig.camera.world_per_pixel;
  int checked = 0;
  for (const Primitive& p : fig.primitives) {
    const Pen* pen = std::visit(
        [](const auto& x) -> const Pen* {
          if constexpr (requires { x.pen; }) return &x.pen;
          return nullptr;
        },
        p);
    if (!pen) continue;
    EXPECT_NEAR(pen->width.px * wpp, pen->width.world, 1e-5f * pen->width.world);
    ++checked;
  }
  EXPECT_GT(checked, 20);
  const Arrow v0 = *all_of<Arrow>(fig, Element::v0).at(0);
  EXPECT_NEAR(v0.pen.width.px, 3.0f, 1e-4f);  // a vector shaft: the line width
  const Polyline rhombus = *all_of<Polyline>(fig, Element::rhombus).at(0);
  EXPECT_NEAR(rhombus.pen.width.px, 0.6f * 3.0f, 1e-4f);  // thin lines: 0.6 of it
  // Drop lines: real dash patterns, 7 px dashes (at 3 px lines) and 0.7 of that as gaps.
  const auto drops = all_of<Polyline>(fig, Element::projections);
  ASSERT_EQ(drops.size(), 2u);
  for (const Polyline* d : drops) {
    ASSERT_TRUE(d->pen.dash.has_value());
    EXPECT_EQ(d->role, LineRole::drop);
    EXPECT_NEAR(d->pen.dash->on.px, 7.0f, 1e-3f);
    EXPECT_NEAR(d->pen.dash->off.px, 0.7f * 7.0f, 1e-3f);
  }
  // Twice the output size: the same pixels (supersampling doubles framebuffer pixels).
  o.output.width = 2560, o.output.height = 1440;
  const Figure big = build(testing::reference_analysis(), testing::reference_matrix(), o);
  EXPECT_NEAR(all_of<Arrow>(big, Element::v0).at(0)->pen.width.px, 6.0f, 1e-3f);
}

TEST(FigureModel, BodySurfacesSayWhetherTheyAreClosedAndTranslucent) {
  const Figure opaque = reference_figure();  // the opaque reference box
  const auto boxes = all_of<Surface>(opaque, Element::body);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_TRUE(boxes[0]->closed);
  EXPECT_FALSE(boxes[0]->translucent());
  EXPECT_EQ(boxes[0]->triangle_count(), 12u);
  for (const glm::vec3& n : boxes[0]->normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);

  FigureOptions o;  // the standard body as glass, at grid 1 like an opaque one: box and fin one closed surface
  o.body.edges = true;
  const Figure glass = build(testing::reference_analysis(), testing::reference_matrix(), o);
  const auto bodies = all_of<Surface>(glass, Element::body);
  ASSERT_EQ(bodies.size(), 1u);
  EXPECT_TRUE(bodies[0]->translucent());
  EXPECT_TRUE(bodies[0]->closed);
  EXPECT_FLOAT_EQ(bodies[0]->back_alpha, 0.4f);
  // Its posed corners are A times the body's own.
  const BodyGeometry g = make_body(o.body);
  const glm::mat3 A = to_glm(testing::reference_matrix());
  for (std::size_t i = 0; i < g.positions.size(); i += 97)
    EXPECT_LT(glm::length(bodies[0]->positions[i] - A * g.positions[i]), 1e-5f);
  // Its outline: polylines of the body, role outline.
  const auto outline = all_of<Polyline>(glass, Element::body);
  ASSERT_FALSE(outline.empty());
  for (const Polyline* l : outline) EXPECT_EQ(l->role, LineRole::outline);
  // A user's mesh is never claimed closed.
  o.body.kind = BodyKind::mesh;
  o.body.mesh.positions = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  o.body.mesh.indices = {0, 1, 2};
  o.body.opacity = 1.0f;
  EXPECT_FALSE(all_of<Surface>(build(testing::reference_analysis(), testing::reference_matrix(), o),
                               Element::body).at(0)->closed);
}

TEST(FigureModel, LabelsAnchorAtTheirElements) {
  const core::RotationAnalysis a = testing::reference_analysis();
  const FigureOptions o;  // labels on
  const Figure fig = build(a, testing::reference_matrix(), o);
  auto anchor = [&](LabelId id) {
    const auto it = std::find_if(fig.labels.begin(), fig.labels.end(), [&](const LabelAnchor& l) { return l.id == id; });
    EXPECT_NE(it, fig.labels.end()) << static_cast<int>(id);
    return *it;
  };
  const LabelAnchor v0 = anchor(LabelId::v0), v1 = anchor(LabelId::v1), omega = anchor(LabelId::omega);
  EXPECT_TRUE(near(v0.world, a.rhombus->v0));
  EXPECT_TRUE(near(v1.world, a.rhombus->v1));
  EXPECT_EQ(v0.element, Element::v0);
  EXPECT_EQ(omega.element, Element::axis);
  EXPECT_TRUE(near(omega.world, Eigen::Vector3d(glm::length(omega.world) * *a.axis)));
  EXPECT_EQ(omega.world, all_of<Arrow>(fig, Element::axis).at(0)->to);  // at the axis' tip
  const LabelAnchor dm = anchor(LabelId::d_minus);
  EXPECT_TRUE(near(dm.world, a.rhombus->v0 + 0.75 * (a.rhombus->v1 - a.rhombus->v0), 1e-5));
  EXPECT_EQ(anchor(LabelId::phi).element, Element::arc);
  EXPECT_EQ(anchor(LabelId::v0_star).element, Element::projections);
  for (const LabelAnchor& l : fig.labels) EXPECT_EQ(l.priority, label_priority(l.id)) << l.text;

  // Placed with a fixed box per label: inside the picture, apart, off the panel.
  const auto placed = place_figure_labels(
      fig, [](const LabelAnchor&) { return glm::vec2(30.0f, 24.0f); },
      std::vector<Rect>{Rect{fig.panel_reserve->min, fig.panel_reserve->max}},
      LabelLayout{Rect{{0, 0}, {1280, 720}}, 5.0f, 2.0f});
  ASSERT_EQ(placed.size(), fig.labels.size());
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (placed[i].dropped) {  // only a less important label gives way
      EXPECT_GE(fig.labels[i].priority, kDroppablePriority) << fig.labels[i].text;
      continue;
    }
    if (placed[i].leader)  // short: at most kMaxLeaderHeights × the label's height
      EXPECT_LE(glm::length((*placed[i].leader)[1] - (*placed[i].leader)[0]), kMaxLeaderHeights * 24.0f + 1e-3f);
    EXPECT_TRUE((Rect{{0, 0}, {1280, 720}}).contains(placed[i].box)) << fig.labels[i].text;
    for (std::size_t k = i + 1; k < placed.size(); ++k)
      if (!placed[k].dropped) {
        EXPECT_FALSE(placed[i].box.overlaps(placed[k].box)) << fig.labels[i].text << " " << fig.labels[k].text;
      }
  }
}

TEST(FigureModel, LabelsKeepOffTheFiguresLines) {
  // One label whose preferred spot (to the right of its anchor) is crossed by a thick line.
  LabelRequest r;
  r.anchor = {100, 100};
  r.away = {1, 0};
  r.size = {20, 16};
  const LabelLayout layout{Rect{{0, 0}, {400, 300}}, 4.0f, 2.0f};
  const ScreenSegment line{{114, 40}, {114, 160}, 3.0f};
  const auto free_spot = place_labels(std::span(&r, 1), {}, layout);
  ASSERT_EQ(free_spot.size(), 1u);
  EXPECT_LT(free_spot[0].box.min.x, 114.0f);  // without the line it would sit across it
  EXPECT_GT(free_spot[0].box.max.x, 114.0f);
  const auto placed = place_labels(std::span(&r, 1), {}, std::span(&line, 1), layout);
  EXPECT_TRUE(placed[0].clear);
  const Rect b = placed[0].box.expanded(line.half_width);
  EXPECT_TRUE(b.max.x <= 114.0f || b.min.x >= 114.0f) << b.min.x << " " << b.max.x;

  // Walled in on three sides, a short wall across its preferred spot: the label finds a free spot
  // near its anchor inside the walls; a leader, if any, is short and crosses no wall.
  const ScreenSegment walls[] = {{{80, 60}, {80, 140}, 2.0f}, {{80, 60}, {180, 60}, 2.0f}, {{80, 140}, {180, 140}, 2.0f},
                                 {{104, 90}, {104, 110}, 2.0f}};
  const auto far = place_labels(std::span(&r, 1), {}, walls, layout);
  EXPECT_TRUE(far[0].clear);
  EXPECT_TRUE((Rect{{80, 60}, {180, 140}}).contains(far[0].box));
  if (far[0].leader) EXPECT_LE(glm::length((*far[0].leader)[1] - (*far[0].leader)[0]), kMaxLeaderHeights * r.size.y);

  // Two labels at one anchor and no room: the less important one is dropped, the other kept.
  LabelRequest a = r, c = r;
  a.priority = 0;
  c.priority = kDroppablePriority;
  const LabelRequest both[] = {a, c};
  const LabelLayout cramped{Rect{{90, 90}, {115, 110}}, 1.0f, 2.0f};
  const auto crowd = place_labels(both, {}, cramped);
  EXPECT_FALSE(crowd[0].dropped);
  EXPECT_TRUE(crowd[1].dropped);
  EXPECT_TRUE(crowd[1].box.empty());
}

TEST(FigureModel, HiddenAnchorsMoveToAVisiblePointOrAreLeftOut) {
  // The opaque reference box hides C (its centre) and the arc φ (inside it) — REFERENCE.md's
  // figure, labels on.
  FigureOptions o = testing::reference_options();
  o.show.labels = true;
  o.show.fixed_point = true;
  const Figure fig = reference_figure(o);
  for (const LabelAnchor& l : fig.labels) {
    if (l.id == LabelId::fixed_point || l.id == LabelId::phi) {
      EXPECT_TRUE(l.hidden) << l.text;
    } else {
      EXPECT_FALSE(l.hidden) << l.text;
      EXPECT_TRUE(anchor_visible(fig, l.world)) << l.text;
    }
  }
  // The same figure with glass: nothing hidden, C stays at C.
  o.body.opacity = 0.5f;
  const Figure glass = reference_figure(o);
  for (const LabelAnchor& l : glass.labels) EXPECT_FALSE(l.hidden) << l.text;
  // However large the body, ω's tip lies beyond it (the axis is sized from the body's radius).
  o.body.opacity = 1.0f;
  o.body.scale = 3.0f;
  const Figure big = reference_figure(o);
  const auto omega = std::find_if(big.labels.begin(), big.labels.end(), [](const LabelAnchor& l) { return l.id == LabelId::omega; });
  ASSERT_NE(omega, big.labels.end());
  EXPECT_TRUE(anchor_visible(big, omega->world));
}

TEST(FigureModel, DegenerateRotationsEmitOnlyWhatExists) {
  const Eigen::Vector3d p(1.0, 0.5, 0.0);
  const FigureOptions o;
  // φ = 0: no axis, no plane, no arc, no d⁻ (zero length), no projections.
  const Figure id = build(core::analyze(Eigen::Matrix3d::Identity(), p), Eigen::Matrix3d::Identity(), o);
  const std::vector<Element> e0 = id.elements();
  for (Element e : {Element::axis, Element::plane, Element::arc, Element::d_minus, Element::projections})
    EXPECT_EQ(std::find(e0.begin(), e0.end(), e), e0.end()) << element_name(e);
  EXPECT_EQ(id.plane(), nullptr);
  // φ = π about z with v₀ in D: d⁺ = 0, so no d⁺ and no rhombus; the arc is a half circle.
  const Eigen::Matrix3d half = core::rotation_from_axis_angle(Eigen::Vector3d::UnitZ(), M_PI);
  const Figure pi = build(core::analyze(half, p), half, o);
  const std::vector<Element> e1 = pi.elements();
  for (Element e : {Element::d_plus, Element::rhombus, Element::right_angle})
    EXPECT_EQ(std::find(e1.begin(), e1.end(), e), e1.end()) << element_name(e);
  ASSERT_EQ(all_of<Arc>(pi, Element::arc).size(), 1u);
  EXPECT_NEAR(all_of<Arc>(pi, Element::arc)[0]->t1, M_PI, 1e-6);
  ASSERT_NE(pi.plane(), nullptr);
  EXPECT_TRUE(near(pi.plane()->normal, Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace rotviz::render::figure
