// SPDX-License-Identifier: MIT
// Hidden-surface removal (rotviz/render/vector/hidden_surface.hpp) on hand-made scenes whose
// right pixels are known, rasterised by cairo (rasterize(): the painter the PDF viewer runs),
// and the seam count of a flat face (from_figure.hpp's merging). CPU only, no GL.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "rotviz/render/vector/cairo_writer.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"

namespace rotviz::render::vector {
namespace {

constexpr int kW = 400, kH = 400;

/// Orthographic, looking down −z from +z: world (x, y) ∈ [−2, 2]² fills the picture, x right,
/// y up; larger z is nearer the eye.
figure::Camera top_camera() {
  figure::Camera c;
  c.view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
  c.projection = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 1.0f, 20.0f);
  c.eye = {0, 0, 10};
  c.to_eye = {0, 0, 1};
  c.width = kW;
  c.height = kH;
  c.world_per_pixel = 4.0f / kW;
  return c;
}

glm::ivec2 px(float x, float y) { return {static_cast<int>((x + 2.0f) / 4.0f * kW), static_cast<int>((2.0f - y) / 4.0f * kH)}; }

glm::ivec4 at(const image::Image& img, glm::ivec2 p) {
  const std::uint8_t* q = &img.rgba[(static_cast<std::size_t>(p.y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(p.x)) * 4];
  return {q[0], q[1], q[2], q[3]};
}

::testing::AssertionResult near(glm::ivec4 got, glm::vec3 want, int tol = 2) {
  const glm::ivec3 w(glm::round(want * 255.0f));
  for (int k = 0; k < 3; ++k)
    if (std::abs(got[k] - w[k]) > tol)
      return ::testing::AssertionFailure() << "got (" << got.r << ", " << got.g << ", " << got.b << "), want (" << w.r
                                           << ", " << w.g << ", " << w.b << ")";
  return ::testing::AssertionSuccess();
}

image::Image paint(const VectorScene& scene, DrawList* list = nullptr) {
  VectorDocument doc;
  doc.pages.push_back(hidden_surface_removal(scene));
  if (list) *list = doc.pages[0];
  return rasterize(doc);
}

Polygon quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec4 color, std::uint32_t group) {
  return Polygon{{a, b, c, d}, color, group, 0.0f};
}

/// The six faces of the axis-aligned box [lo, hi], in `color`.
void add_box(VectorScene& s, glm::vec3 lo, glm::vec3 hi, glm::vec4 color) {
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& q : f) s.polygons.push_back(quad(p[q[0]], p[q[1]], p[q[2]], p[q[3]], color, static_cast<std::uint32_t>(s.polygons.size() + 100)));
}

const glm::vec3 kWhite(1.0f), kRed(0.8f, 0.1f, 0.1f), kBlue(0.1f, 0.2f, 0.9f), kGreen(0.1f, 0.7f, 0.2f);

/// An arrow along y = 0 at depth z from x0 to x1: a stroke and a filled head.
void add_arrow(VectorScene& s, float x0, float x1, float z0, float z1) {
  s.strokes.push_back(Stroke{{{x0, 0, z0}, {x1 - 0.2f, 0, z1}}, glm::vec4(kBlue, 1), 8.0f, false, true, {}});
  s.polygons.push_back(Polygon{{{x1 - 0.25f, -0.12f, z1}, {x1, 0, z1}, {x1 - 0.25f, 0.12f, z1}}, glm::vec4(kBlue, 1), 1, 0});
}

TEST(HiddenSurface, OpaqueBoxInFrontOfAnArrowHidesItsMiddle) {
  for (bool box_first : {true, false}) {  // input order must not matter
    VectorScene s;
    s.camera = top_camera();
    if (box_first) add_box(s, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, glm::vec4(kRed, 1));
    add_arrow(s, -1.6f, 1.6f, -1.0f, -1.0f);  // behind the box
    if (!box_first) add_box(s, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, glm::vec4(kRed, 1));
    const image::Image img = paint(s);
    for (float x : {-0.45f, -0.2f, 0.0f, 0.2f, 0.45f}) EXPECT_TRUE(near(at(img, px(x, 0)), kRed)) << "x = " << x << " (hidden part shows)";
    for (float x : {-1.5f, -1.0f, -0.6f, 0.6f, 1.0f}) EXPECT_TRUE(near(at(img, px(x, 0)), kBlue)) << "x = " << x;
    EXPECT_TRUE(near(at(img, px(1.5f, 0)), kBlue)) << "the arrowhead";
    EXPECT_TRUE(near(at(img, px(0, 0.7f)), kWhite));
  }
}

// What an opaque face painted later covers entirely is left out of the list (the picture is
// the same, a writer has less to write); what shows beside it stays. A cut end under the face
// is marked covered (a writer may draw it round), an end in the open is not.
TEST(HiddenSurface, WhatOpaqueFacesCoverEntirelyIsLeftOut) {
  VectorScene s;
  s.camera = top_camera();
  add_box(s, {-0.8f, -0.8f, -0.5f}, {0.8f, 0.8f, 0.5f}, glm::vec4(kRed, 1));
  s.polygons.push_back(quad({-0.4f, -0.4f, -1.0f}, {0.4f, -0.4f, -1.0f}, {0.4f, 0.4f, -1.0f}, {-0.4f, 0.4f, -1.0f},
                            glm::vec4(kGreen, 1), 7));  // behind the box, inside its outline
  s.polygons.push_back(quad({0.6f, -0.4f, -1.0f}, {1.4f, -0.4f, -1.0f}, {1.4f, 0.4f, -1.0f}, {0.6f, 0.4f, -1.0f},
                            glm::vec4(kBlue, 1), 8));  // behind it, a part beside it
  // A butt stroke from behind the box (z = −1.5 at x = −1.5) out to the right in front of it.
  s.strokes.push_back(Stroke{{{-1.5f, 1.2f, -1.0f}, {0.0f, 1.2f, -1.0f}}, glm::vec4(kBlue, 1), 6.0f, false, false, {}});
  s.strokes.push_back(Stroke{{{-0.5f, 0.0f, -1.0f}, {0.5f, 0.0f, -1.0f}}, glm::vec4(kBlue, 1), 6.0f, false, false, {}});
  DrawList list;
  const image::Image img = paint(s, &list);
  int green = 0, blue_fills = 0, inner_lines = 0, outer_lines = 0;
  for (const DrawItem& item : list.items) {
    if (const Fill* f = std::get_if<Fill>(&item)) {
      green += f->color == glm::vec4(kGreen, 1);
      blue_fills += f->color == glm::vec4(kBlue, 1);
    } else {
      const Line& l = std::get<Line>(item);
      (std::abs(l.a.y - px(0, 0).y) < 1.0 ? inner_lines : outer_lines) += 1;
      EXPECT_FALSE(l.covered_a || l.covered_b) << "an end in the open";
    }
  }
  EXPECT_EQ(green, 0) << "the face the box hides is still painted";
  EXPECT_EQ(inner_lines, 0) << "the stroke the box hides is still painted";
  EXPECT_EQ(blue_fills, 1) << "the face beside the box is gone";
  EXPECT_EQ(outer_lines, 1);
  EXPECT_TRUE(near(at(img, px(1.2f, 0.0f)), kBlue)) << "the part beside the box";
  EXPECT_TRUE(near(at(img, px(0.0f, 0.0f)), kRed));

  // A stroke from the open to behind the box: cut at the plane of its left face; the part
  // behind is hidden, the part in the open ends at the box's outline (covered there).
  VectorScene t;
  t.camera = top_camera();
  add_box(t, {-0.8f, -0.8f, -0.5f}, {0.8f, 0.8f, 0.5f}, glm::vec4(kRed, 1));
  t.strokes.push_back(Stroke{{{-1.5f, 0.0f, -1.0f}, {0.0f, 0.0f, -1.0f}}, glm::vec4(kBlue, 1), 6.0f, false, false, {}});
  DrawList cut;
  paint(t, &cut);
  int covered = 0, lines = 0;
  for (const DrawItem& item : cut.items)
    if (const Line* l = std::get_if<Line>(&item)) ++lines, covered += l->covered_a + l->covered_b;
  EXPECT_EQ(lines, 1) << "the part behind the face is hidden entirely";
  EXPECT_EQ(covered, 1) << "the cut end under the face";
}

TEST(HiddenSurface, ArrowInFrontOfTheBoxIsDrawnOverIt) {
  VectorScene s;
  s.camera = top_camera();
  add_arrow(s, -1.6f, 1.6f, 1.0f, 1.0f);
  add_box(s, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, glm::vec4(kRed, 1));
  const image::Image img = paint(s);
  for (float x : {-0.45f, 0.0f, 0.45f}) EXPECT_TRUE(near(at(img, px(x, 0)), kBlue)) << "x = " << x;
  EXPECT_TRUE(near(at(img, px(0, 0.3f)), kRed));
}

TEST(HiddenSurface, ArrowThroughTheBoxIsCutWhereItEnters) {
  // From behind (z = −1.5) at x = −1.5 to in front (z = +1.5) at x = 1.5: z = x. It pierces the
  // front face z = 0.5 at x = 0.5 — hidden for x < 0.5 inside the box, drawn over it beyond.
  VectorScene s;
  s.camera = top_camera();
  add_box(s, {-0.8f, -0.5f, -0.5f}, {0.8f, 0.5f, 0.5f}, glm::vec4(kRed, 1));
  s.strokes.push_back(Stroke{{{-1.5f, 0, -1.5f}, {1.5f, 0, 1.5f}}, glm::vec4(kBlue, 1), 8.0f, false, true, {}});
  const image::Image img = paint(s);
  for (float x : {-0.7f, -0.3f, 0.2f, 0.44f}) EXPECT_TRUE(near(at(img, px(x, 0)), kRed)) << "x = " << x;
  for (float x : {0.56f, 0.7f, 1.0f, -1.0f}) EXPECT_TRUE(near(at(img, px(x, 0)), kBlue)) << "x = " << x;
}

TEST(HiddenSurface, PlaneThroughTheBodyTintsOnlyTheHalfBehindIt) {
  // D: the plane z = 2x, translucent; the box's front face z = 0.5 lies in front of D for
  // x < 0.25 (untinted) and behind it for x > 0.25 (tinted by D's alpha).
  VectorScene s;
  s.camera = top_camera();
  add_box(s, {-0.8f, -0.8f, -0.5f}, {0.8f, 0.8f, 0.5f}, glm::vec4(kRed, 1));
  const float a = 0.4f;
  s.polygons.push_back(quad({-0.9f, -1.5f, -1.8f}, {0.9f, -1.5f, 1.8f}, {0.9f, 1.5f, 1.8f}, {-0.9f, 1.5f, -1.8f},
                            glm::vec4(kBlue, a), 7));
  DrawList list;
  const image::Image img = paint(s, &list);
  const glm::vec3 tinted = glm::mix(kRed, kBlue, a), plane_on_white = glm::mix(kWhite, kBlue, a);
  for (float x : {-0.7f, -0.3f, 0.0f, 0.2f}) EXPECT_TRUE(near(at(img, px(x, 0.3f)), kRed)) << "x = " << x << " (in front of D)";
  for (float x : {0.3f, 0.5f, 0.75f}) EXPECT_TRUE(near(at(img, px(x, 0.3f)), tinted)) << "x = " << x << " (behind D)";
  EXPECT_TRUE(near(at(img, px(0.0f, 1.2f)), plane_on_white));  // D alone, over the background
  // The cut: on the row y = 0.3 the colour changes at x = 0.25 (column 225), within a pixel.
  const int row = px(0, 0.3f).y;
  int first_tinted = -1;
  for (int x = px(-0.7f, 0).x; x < px(0.75f, 0).x; ++x)
    if (near(at(img, {x, row}), tinted, 8)) {
      first_tinted = x;
      break;
    }
  EXPECT_NEAR(first_tinted, px(0.25f, 0).x, 1);
  // Real transparency: the translucent pieces are filled with alpha, not mixed colours.
  bool translucent_fill = false;
  for (const DrawItem& item : list.items)
    if (const Fill* f = std::get_if<Fill>(&item)) translucent_fill |= f->color.a == a;
  EXPECT_TRUE(translucent_fill);
  VectorDocument doc;
  doc.pages.push_back(list);
  const auto pdf = write_pdf(doc);
  EXPECT_NE(std::string(pdf.begin(), pdf.end()).find("/ca 0.4"), std::string::npos) << "no PDF fill alpha";
}

TEST(HiddenSurface, TrianglesOverlappingCyclicallyAreSplit) {
  // T1 lies in z = x, T2 in z = −x: T2 is in front left of x = 0, T1 right of it. Their
  // centroids have the same depth, so no whole-object order can draw this.
  VectorScene s;
  s.camera = top_camera();
  s.polygons.push_back(Polygon{{{-1, -0.5f, -1}, {1, -0.5f, 1}, {0, 0.8f, 0}}, glm::vec4(kRed, 1), 1, 0});
  s.polygons.push_back(Polygon{{{-1, 0.5f, 1}, {1, 0.5f, -1}, {0, -0.8f, 0}}, glm::vec4(kGreen, 1), 2, 0});
  const image::Image img = paint(s);
  EXPECT_TRUE(near(at(img, px(-0.3f, 0)), kGreen));
  EXPECT_TRUE(near(at(img, px(-0.05f, 0)), kGreen));
  EXPECT_TRUE(near(at(img, px(0.05f, 0)), kRed));
  EXPECT_TRUE(near(at(img, px(0.3f, 0)), kRed));
}

TEST(HiddenSurface, DashesAreCutInWorldSpace) {
  VectorScene s;
  s.camera = top_camera();
  s.strokes.push_back(Stroke{{{-1, 0, 0}, {1, 0, 0}}, glm::vec4(kBlue, 1), 6.0f, false, false, {0.2f, 0.2f}});
  DrawList list;
  const image::Image img = paint(s, &list);
  EXPECT_EQ(list.items.size(), 5u);  // 2 / 0.4 = 5 dashes
  EXPECT_TRUE(near(at(img, px(-0.9f, 0)), kBlue));
  EXPECT_TRUE(near(at(img, px(-0.7f, 0)), kWhite));
  EXPECT_TRUE(near(at(img, px(-0.5f, 0)), kBlue));
}

/// A flat square face of n × n cells, two triangles each, one vertex per corner (as a Surface holds it).
figure::Surface grid_face(int n, glm::vec4 color) {
  figure::Surface m;
  m.element = figure::Element::body;
  m.closed = false;
  auto corner = [&](int i, int j) {
    m.positions.push_back({-1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(n), -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(n), 0.0f});
    m.normals.push_back({0, 0, 1});
    m.colors.push_back(color);
    m.indices.push_back(static_cast<std::uint32_t>(m.positions.size() - 1));
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      corner(i, j), corner(i + 1, j), corner(i + 1, j + 1);
      corner(i, j), corner(i + 1, j + 1), corner(i, j + 1);
    }
  return m;
}

/// Pixels inside the face (2 px in from its edge) that are not the face's colour.
int seam_pixels(const image::Image& img, glm::vec3 color, int scale) {
  int seams = 0;
  const int lo = px(-1.0f, 1.0f).x * scale + 2, hi = px(1.0f, -1.0f).x * scale - 2;
  for (int y = lo; y < hi; ++y)
    for (int x = lo; x < hi; ++x) seams += !near(at(img, {x, y}), color, 1);
  return seams;
}

TEST(HiddenSurface, FlatFaceHasNoHairlineSeamsAt4x) {
  const glm::vec3 face(0.3f, 0.5f, 0.7f);
  figure::Figure fig;
  fig.camera = top_camera();
  fig.palette.background = glm::vec3(1.0f);
  fig.primitives.push_back(grid_face(8, glm::vec4(face, 1)));
  const VectorScene scene = vector_scene(fig);
  ASSERT_EQ(scene.polygons.size(), 1u) << "the 128 coplanar triangles of one colour merge into one polygon";
  const glm::vec3 lit(scene.polygons[0].color);  // the face as lit (a Surface is Lambert-lit)
  VectorDocument doc;
  doc.pages.push_back(hidden_surface_removal(scene));
  EXPECT_EQ(seam_pixels(rasterize(doc, 0, 4.0), lit, 4), 0);

  // Control: the same triangles filled one by one do show seams (so the count can see them).
  VectorScene loose = scene;
  loose.polygons.clear();
  const figure::Surface& m = std::get<figure::Surface>(fig.primitives[0]);
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    loose.polygons.push_back(Polygon{{m.positions[m.indices[t]], m.positions[m.indices[t + 1]], m.positions[m.indices[t + 2]]},
                                     glm::vec4(lit, 1), static_cast<std::uint32_t>(t), 0.0f});
  VectorDocument loose_doc;
  loose_doc.pages.push_back(hidden_surface_removal(loose));
  EXPECT_GT(seam_pixels(rasterize(loose_doc, 0, 4.0), lit, 4), 100);
}

/// Issue 11's hidden-line convention: a stroke with a hidden pen behind a body's face (a quad
/// that occludes lines, in front of the middle of the line) is drawn there in the hidden pen,
/// over the face; outside it in its own pen; a face that does not occlude lines (D) hides it.
TEST(HiddenSurface, HiddenPartsOfAnOutlineAreDrawnLighterAndThinnerOverTheFace) {
  for (bool occludes : {true, false}) {
    VectorScene s;
    s.camera = top_camera();
    Polygon face = quad({-0.5f, -1, 1}, {0.5f, -1, 1}, {0.5f, 1, 1}, {-0.5f, 1, 1}, glm::vec4(kWhite * 0.6f, 1.0f), 1);
    face.occludes_lines = occludes;
    s.polygons.push_back(face);
    Stroke line{{{-1.5f, 0, 0}, {1.5f, 0, 0}}, glm::vec4(0, 0, 0, 1), 6.0f, false, true, {}};
    line.hidden = Stroke::Hidden{glm::vec4(kBlue, 1.0f), 2.0f};
    s.strokes.push_back(line);
    DrawList list;
    const image::Image img = paint(s, &list);
    EXPECT_TRUE(near(at(img, px(-1.0f, 0)), glm::vec3(0.0f))) << "visible: its own pen";
    EXPECT_TRUE(near(at(img, px(1.0f, 0)), glm::vec3(0.0f)));
    if (!occludes) {
      EXPECT_TRUE(near(at(img, px(0, 0)), kWhite * 0.6f)) << "behind a face that hides lines only as faces do";
      continue;
    }
    EXPECT_TRUE(near(at(img, px(0, 0)), kBlue, 40)) << "behind the face: present, in the hidden pen";
    // Thinner: 2 px against 6 px; 3 px above the centre line the face shows again.
    EXPECT_TRUE(near(at(img, px(0, 0) + glm::ivec2(0, -3)), kWhite * 0.6f));
    EXPECT_TRUE(near(at(img, px(-1.0f, 0) + glm::ivec2(0, -2)), glm::vec3(0.0f)));
    // Painted after the face it lies behind.
    std::size_t fill = 0, hidden = 0;
    for (std::size_t k = 0; k < list.items.size(); ++k) {
      if (std::holds_alternative<Fill>(list.items[k])) fill = k;
      if (const auto* l = std::get_if<Line>(&list.items[k]); l && l->width_px == 2.0f) hidden = k;
    }
    EXPECT_GT(hidden, fill);
  }
}

}  // namespace
}  // namespace rotviz::render::vector
