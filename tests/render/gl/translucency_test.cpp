// SPDX-License-Identifier: MIT
// Translucency against a ground truth (issues 11 and 19): two translucent boxes that cross,
// rendered by the raster backend — layered by the BSP tree, and by depth peeling, its fallback
// for large meshes — against a CPU ray cast of the same triangles with an exact per-sample sort
// of every hit; two coplanar translucent faces, composited in the figure's order, without
// shimmer; and the hidden-line convention of the GL backend (a box behind an opaque plane: its
// hidden edge present, lighter and thinner).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "rotviz/render/figure/camera.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/palette.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/render/vector/cairo_writer.hpp"
#include "rotviz/render/vector/document.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render::gl {
namespace {

Renderer& renderer() { return testing::shared_renderer(); }

/// A closed box, outward counter-clockwise, flat normals, one colour, in `pose` about `centre`.
figure::Surface box(glm::vec3 half, const glm::mat3& pose, glm::vec3 centre, glm::vec4 color, float back_alpha) {
  figure::Surface s;
  s.element = figure::Element::body;
  s.closed = true;
  s.back_alpha = back_alpha;
  s.lit = false;
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {-1.0f, 1.0f}) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // u × v = n
      const glm::vec3 c = n * half, du = u * half, dv = v * half;
      const glm::vec3 q[4] = {c - du - dv, c + du - dv, c + du + dv, c - du + dv};
      const auto first = static_cast<std::uint32_t>(s.positions.size());
      for (const glm::vec3& p : q) {
        s.positions.push_back(centre + pose * p);
        s.normals.push_back(pose * n);
        s.colors.push_back(color);
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(first + i);
    }
  return s;
}

figure::Figure figure_of(std::vector<figure::Primitive> prims, int w, int h) {
  figure::Figure fig;
  figure::StyleOptions style;
  fig.palette = figure::make_palette(style);
  fig.palette.background = glm::vec3(1.0f);
  std::vector<glm::vec3> skeleton;
  for (const figure::Primitive& p : prims)
    if (const auto* s = std::get_if<figure::Surface>(&p)) skeleton.insert(skeleton.end(), s->positions.begin(), s->positions.end());
  figure::CameraOptions cam;
  cam.azimuth_deg = 30;
  cam.elevation_deg = 20;
  fig.camera = figure::make_camera(cam, skeleton, w, h);
  fig.primitives = std::move(prims);
  return fig;
}

/// The colour at window sample (sx, sy) (GL window coordinates, y up): every hit of the ray
/// sorted by depth, composited front to back (premultiplied; back faces × back_alpha) over the
/// background. Möller–Trumbore per triangle.
glm::vec3 ray_cast(const figure::Figure& fig, double sx, double sy) {
  const glm::mat4 inv = glm::inverse(fig.camera.view_projection());
  const auto at = [&](double z) {
    const glm::vec4 p = inv * glm::vec4(static_cast<float>(2 * sx / fig.camera.width - 1),
                                        static_cast<float>(2 * sy / fig.camera.height - 1), static_cast<float>(z), 1.0f);
    return glm::dvec3(glm::vec3(p) / p.w);
  };
  const glm::dvec3 o = at(-1), dir = at(1) - o;
  struct Hit {
    double t;
    glm::vec4 c;
  };
  std::vector<Hit> hits;
  for (const figure::Primitive& p : fig.primitives) {
    const auto* s = std::get_if<figure::Surface>(&p);
    if (!s) continue;
    for (std::size_t k = 0; k + 2 < s->indices.size(); k += 3) {
      const glm::dvec3 a(s->positions[s->indices[k]]), b(s->positions[s->indices[k + 1]]),
          c(s->positions[s->indices[k + 2]]);
      const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(dir, e2);
      const double det = glm::dot(e1, pv);
      if (std::abs(det) < 1e-12) continue;
      const glm::dvec3 tv = o - a;
      const double u = glm::dot(tv, pv) / det;
      const glm::dvec3 qv = glm::cross(tv, e1);
      const double v = glm::dot(dir, qv) / det;
      const double t = glm::dot(e2, qv) / det;
      if (u < 0 || v < 0 || u + v > 1 || t < 0 || t > 1) continue;
      glm::vec4 col = s->colors[s->indices[k]];
      const bool front = glm::dot(glm::dvec3(s->normals[s->indices[k]]), -dir) > 0;
      if (!front) col.a *= s->back_alpha;
      hits.push_back({t, col});
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.t < y.t; });
  glm::dvec3 acc(0.0);
  double acc_a = 0;
  for (const Hit& hit : hits) {
    acc += (1 - acc_a) * static_cast<double>(hit.c.a) * glm::dvec3(glm::vec3(hit.c));
    acc_a += (1 - acc_a) * hit.c.a;
  }
  return glm::vec3(acc + (1 - acc_a) * glm::dvec3(fig.palette.background));
}

/// Sets the renderer's BSP budget for one scope (0: depth peeling), the default after it.
struct BspBudget {
  explicit BspBudget(std::size_t triangles) { renderer().set_bsp_budget(triangles); }
  ~BspBudget() { renderer().set_bsp_budget(Renderer::kDefaultBspBudget); }
  BspBudget(const BspBudget&) = delete;
  BspBudget& operator=(const BspBudget&) = delete;
};

/// The two ways of layering translucency, each against the ray cast.
class CrossingBoxes : public ::testing::TestWithParam<bool> {};  // true: the BSP tree

TEST_P(CrossingBoxes, MatchAnExactPerSampleSort) {
  const bool bsp = GetParam();
  const BspBudget budget(bsp ? Renderer::kDefaultBspBudget : 0);
  const glm::mat3 tilt = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.9f, glm::vec3(0.3f, 0.4f, 1.0f)));
  std::vector<figure::Primitive> prims;
  prims.emplace_back(box({1.0f, 0.35f, 0.3f}, glm::mat3(1.0f), glm::vec3(0.0f), {0.85f, 0.3f, 0.2f, 0.5f}, 0.4f));
  prims.emplace_back(box({0.9f, 0.3f, 0.4f}, tilt, glm::vec3(0.1f, 0.0f, 0.05f), {0.2f, 0.4f, 0.9f, 0.45f}, 0.4f));
  const figure::Figure fig = figure_of(std::move(prims), 160, 120);
  image::Image img;
  renderer().render_figure_into(img, fig);
  ASSERT_EQ(img.width, 160);
  if (bsp) {
    EXPECT_EQ(renderer().last_peel_layers(), 0);
    EXPECT_EQ(renderer().last_translucent_order().triangles_in, 24u);
    EXPECT_GT(renderer().last_translucent_order().triangles_out, 24u) << "the boxes cross: the tree must cut faces";
  } else {
    // Two boxes, two walls each on a ray: 4 layers where they overlap, then one empty layer.
    EXPECT_EQ(renderer().last_peel_layers(), 5);
    EXPECT_EQ(renderer().last_translucent_order().triangles_in, 0u);
  }

  // 4× MSAA's standard sample pattern (llvmpipe's); a pixel is compared where its four
  // samples agree (no edge or crossing line inside it): there the only error is 8-bit rounding
  // of each peeled layer and of the accumulation (≤ ½ level each, under the transmittance of
  // the layers in front): at most 4 levels with ≤ 8 layers.
  const std::array<glm::dvec2, 4> samples{{{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}}};
  int compared = 0, deep = 0, worst = 0;
  for (int row = 0; row < img.height; ++row)
    for (int x = 0; x < img.width; ++x) {
      const int gy = img.height - 1 - row;  // GL's row
      // The four samples, the centre and the corners: all alike, or the pixel is not compared
      // (the rasteriser snaps vertices to 1/256 px, so near an edge a sample may fall either side).
      glm::vec3 c[9];
      for (int k = 0; k < 4; ++k) c[k] = ray_cast(fig, x + samples[k].x, gy + samples[k].y);
      const glm::dvec2 more[5] = {{0.5, 0.5}, {0.02, 0.02}, {0.98, 0.02}, {0.02, 0.98}, {0.98, 0.98}};
      for (int k = 0; k < 5; ++k) c[4 + k] = ray_cast(fig, x + more[k].x, gy + more[k].y);
      bool flat = true;
      for (int k = 1; k < 9; ++k) flat = flat && glm::length(c[k] - c[0]) < 1.0f / 255;
      if (!flat) continue;
      ++compared;
      const std::uint8_t* px = &img.rgba[(static_cast<std::size_t>(row) * img.width + x) * 4];
      int diff = 0;
      for (int ch = 0; ch < 3; ++ch) diff = std::max(diff, std::abs(px[ch] - static_cast<int>(std::lround(c[0][ch] * 255))));
      worst = std::max(worst, diff);
      EXPECT_LE(diff, 4) << "pixel (" << x << ", " << row << ")";
      if (glm::length(c[0] - fig.palette.background) > 0.5f) ++deep;  // behind several layers
    }
  EXPECT_GT(compared, 160 * 120 * 3 / 4);
  EXPECT_GT(deep, 500) << "the boxes must overlap in many pixels for the test to mean anything";
  RecordProperty("worst_level_difference", worst);
}

INSTANTIATE_TEST_SUITE_P(Translucency, CrossingBoxes, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Bsp" : "DepthPeeling"; });

/// A flat unlit quad [u0, u1] × [v0, v1] in the plane spanned by unit u, v through the origin,
/// triangulated along one diagonal or the other (so that two coplanar quads' depths are
/// interpolated over different triangles, as a body's face and its ghost's may be).
figure::Surface quad(glm::vec3 u, glm::vec3 v, glm::vec2 lo, glm::vec2 hi, glm::vec4 color, bool other_diagonal) {
  figure::Surface s;
  s.element = figure::Element::body;
  s.lit = false;
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  for (const glm::vec2 q : {lo, glm::vec2(hi.x, lo.y), hi, glm::vec2(lo.x, hi.y)}) {
    s.positions.push_back(q.x * u + q.y * v);
    s.normals.push_back(n);
    s.colors.push_back(color);
  }
  s.indices = other_diagonal ? std::vector<std::uint32_t>{1, 2, 3, 1, 3, 0} : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
  return s;
}

/// Two translucent faces in one plane (euler_steps' stage 1: the body's face on its ghost's):
/// where they overlap, every pixel is the later face over the earlier one over the background
/// — one colour, not a moiré of stripes where one or the other wins a depth compare.
TEST(Translucency, CoplanarFacesDoNotShimmer) {
  const glm::vec3 u = glm::normalize(glm::vec3(1.0f, 0.2f, -0.3f));
  const glm::vec3 v = glm::normalize(glm::cross(glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f)), u));
  const glm::vec4 red{0.9f, 0.2f, 0.2f, 0.5f}, blue{0.2f, 0.3f, 0.9f, 0.5f};
  std::vector<figure::Primitive> prims;
  prims.emplace_back(quad(u, v, {-1.0f, -0.8f}, {0.5f, 0.8f}, red, false));
  prims.emplace_back(quad(u, v, {-0.5f, -0.6f}, {1.0f, 0.9f}, blue, true));
  const figure::Figure fig = figure_of(std::move(prims), 320, 240);
  image::Image img;
  renderer().render_figure_into(img, fig);
  if (const char* dump = std::getenv("ROTVIZ_TEST_DUMP")) image::save_png(std::string(dump) + "/coplanar.png", img);
  const glm::vec3 bg = fig.palette.background;
  const glm::vec3 under = glm::vec3(red) * red.a + (1.0f - red.a) * bg;
  const glm::vec3 expected = glm::vec3(blue) * blue.a + (1.0f - blue.a) * under;
  // Each pixel centre's point on the plane, in (u, v): compared inside the overlap, 0.05 in.
  const glm::mat4 inv = glm::inverse(fig.camera.view_projection());
  const glm::vec3 n = glm::cross(u, v);
  int compared = 0, worst = 0, lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (int row = 0; row < img.height; ++row)
    for (int x = 0; x < img.width; ++x) {
      const float ndc_x = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(img.width) - 1.0f;
      const float ndc_y = 1.0f - 2.0f * (static_cast<float>(row) + 0.5f) / static_cast<float>(img.height);
      glm::vec4 a = inv * glm::vec4(ndc_x, ndc_y, -1.0f, 1.0f), b = inv * glm::vec4(ndc_x, ndc_y, 1.0f, 1.0f);
      const glm::vec3 o = glm::vec3(a) / a.w, d = glm::vec3(b) / b.w - o;
      const glm::vec3 p = o - (glm::dot(n, o) / glm::dot(n, d)) * d;
      const float pu = glm::dot(p, u), pv = glm::dot(p, v);
      if (pu < -0.45f || pu > 0.45f || pv < -0.55f || pv > 0.75f) continue;
      ++compared;
      const std::uint8_t* px = &img.rgba[(static_cast<std::size_t>(row) * img.width + x) * 4];
      for (int ch = 0; ch < 3; ++ch) {
        worst = std::max(worst, std::abs(px[ch] - static_cast<int>(std::lround(expected[ch] * 255))));
        lo[ch] = std::min(lo[ch], static_cast<int>(px[ch]));
        hi[ch] = std::max(hi[ch], static_cast<int>(px[ch]));
      }
    }
  EXPECT_GT(compared, 5000) << "the faces must overlap in many pixels";
  EXPECT_LE(worst, 2) << "the overlap is the later face over the earlier one";
  for (int ch = 0; ch < 3; ++ch) EXPECT_LE(hi[ch] - lo[ch], 1) << "channel " << ch << ": stripes in the overlap";
}

/// The vector backend (BSP order) shows the same layering as the PNG's depth peeling: the
/// crossing boxes above, rasterised by cairo (the painter a PDF viewer runs), against the PNG,
/// in every pixel whose 3 × 3 neighbourhood in the PNG is flat (no edge: the two backends
/// anti-alias edges differently). Tolerance: 4 levels (the PNG's 8-bit layers and cairo's 8-bit
/// compositing of the same alphas) in 99 % of them; 12 in all — where the BSP cut a
/// translucent face into fragments cairo anti-aliases each fragment's edge, so the 1-px seam
/// between them is composited at partial coverage twice (measured: < 1 % of the pixels, ≤ 11).
TEST(Translucency, TheVectorBackendLayersLikeThePng) {
  const glm::mat3 tilt = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.9f, glm::vec3(0.3f, 0.4f, 1.0f)));
  std::vector<figure::Primitive> prims;
  prims.emplace_back(box({1.0f, 0.35f, 0.3f}, glm::mat3(1.0f), glm::vec3(0.0f), {0.85f, 0.3f, 0.2f, 0.5f}, 0.4f));
  prims.emplace_back(box({0.9f, 0.3f, 0.4f}, tilt, glm::vec3(0.1f, 0.0f, 0.05f), {0.2f, 0.4f, 0.9f, 0.45f}, 0.4f));
  const figure::Figure fig = figure_of(std::move(prims), 320, 240);
  image::Image png;
  renderer().render_figure_into(png, fig);
  vector::VectorDocument doc;
  doc.pages.push_back(vector::hidden_surface_removal(vector::vector_scene(fig)));
  const image::Image vec = vector::rasterize(doc);
  ASSERT_EQ(vec.width, png.width);
  ASSERT_EQ(vec.height, png.height);
  auto at = [](const image::Image& im, int x, int y, int c) {
    return static_cast<int>(im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4 + c]);
  };
  int compared = 0, layered = 0, worst = 0, off = 0;
  for (int y = 1; y + 1 < png.height; ++y)
    for (int x = 1; x + 1 < png.width; ++x) {
      bool flat = true;
      for (int dy = -1; dy <= 1 && flat; ++dy)
        for (int dx = -1; dx <= 1 && flat; ++dx)
          for (int c = 0; c < 3; ++c) flat = flat && std::abs(at(png, x + dx, y + dy, c) - at(png, x, y, c)) <= 1;
      if (!flat) continue;
      ++compared;
      int diff = 0;
      for (int c = 0; c < 3; ++c) diff = std::max(diff, std::abs(at(png, x, y, c) - at(vec, x, y, c)));
      worst = std::max(worst, diff);
      off += diff > 4;
      EXPECT_LE(diff, 12) << "pixel (" << x << ", " << y << ")";
      if (at(png, x, y, 0) < 200) ++layered;
    }
  EXPECT_GT(compared, 320 * 240 / 2);
  EXPECT_LT(off, compared / 100) << "pixels more than 4 levels off";
  EXPECT_GT(layered, 2000) << "the boxes must cover much of the picture";
  RecordProperty("worst_level_difference", worst);
}

TEST(Translucency, AnOpaqueFigureLayersNothing) {
  figure::FigureOptions o;
  o.body.opacity = 1.0f;
  renderer().render(testing::reference_analysis(), o, testing::reference_matrix());
  EXPECT_EQ(renderer().last_peel_layers(), 0);
  EXPECT_EQ(renderer().last_translucent_order().triangles_in, 0u);
}

/// The translucent reference figure goes through the tree within the budget, peels above it.
TEST(Translucency, TheBudgetChoosesTheTreeOrPeeling) {
  figure::FigureOptions o;
  o.body.opacity = 0.45f;
  renderer().render(testing::reference_analysis(), o, testing::reference_matrix());
  EXPECT_EQ(renderer().last_peel_layers(), 0);
  const std::size_t triangles = renderer().last_translucent_order().triangles_in;
  EXPECT_GT(triangles, 0u);
  const BspBudget budget(triangles / 2);
  renderer().render(testing::reference_analysis(), o, testing::reference_matrix());
  EXPECT_GE(renderer().last_peel_layers(), 3);
  EXPECT_EQ(renderer().last_translucent_order().triangles_in, 0u);
}

/// A grey opaque plane (two-sided) in front of the left half of a box whose outline has a
/// hidden pen: behind the plane the edge is drawn in the hidden pen's colour and width.
TEST(HiddenLines, AnEdgeBehindAnOpaquePlaneIsLighterAndThinner) {
  std::vector<figure::Primitive> prims;
  figure::Surface b = box({0.8f, 0.5f, 0.5f}, glm::mat3(1.0f), glm::vec3(0.0f), {0.9f, 0.9f, 0.9f, 1.0f}, 1.0f);
  prims.emplace_back(b);
  figure::Figure fig = figure_of(std::move(prims), 320, 240);
  const figure::Camera& cam = fig.camera;
  // The plane: facing the eye, 1.5 in front of the centre, covering the screen left of the
  // middle of the edge below.
  const glm::vec3 edge_mid(0.0f, 0.5f, 0.5f);
  figure::Surface plane;
  plane.element = figure::Element::body;
  plane.lit = false;
  const glm::vec3 c = 1.5f * cam.to_eye + glm::dot(edge_mid, cam.right) * cam.right, r = cam.right * 3.0f,
                  u = cam.up * 3.0f;
  plane.positions = {c - r - u, c - u, c + u, c - r + u};
  plane.normals.assign(4, cam.to_eye);
  plane.colors.assign(4, glm::vec4(0.6f, 0.6f, 0.6f, 1.0f));
  plane.indices = {0, 1, 2, 0, 2, 3};
  fig.primitives.emplace_back(plane);
  // One edge of the box on its front, crossing the image: the edge y = 0.5, z = 0.5 (at azimuth
  // 30°, elevation 20° both its faces, +y and +z, face the eye).
  const float wpp = cam.world_per_pixel;
  figure::Polyline edge{figure::Element::body, figure::LineRole::outline, {{-0.8f, 0.5f, 0.5f}, {0.8f, 0.5f, 0.5f}}, false,
                figure::Pen{{0, 0, 0, 1}, {4.0f, 4.0f * wpp}, std::nullopt},
                figure::Pen{{0.3f, 0.3f, 0.3f, 1}, {2.0f, 2.0f * wpp}, std::nullopt}};
  fig.primitives.emplace_back(edge);
  // The edge at the back (y = −0.5, z = −0.5; both its faces turn away): hidden by the box itself.
  figure::Polyline back = edge;
  back.points = {{-0.8f, -0.5f, -0.5f}, {0.8f, -0.5f, -0.5f}};
  fig.primitives.emplace_back(back);
  image::Image img;
  renderer().render_figure_into(img, fig);
  if (const char* dump = std::getenv("ROTVIZ_TEST_DUMP")) image::save_png(std::string(dump) + "/hidden_lines.png", img);

  // Stroke weight across the line at screen point p: Σ over a perpendicular walk of how far
  // each pixel is from the surface colour towards `ink`, in pixels; and the darkest pixel.
  auto px = [&](int x, int y) {
    const std::uint8_t* q = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
    return glm::vec3(q[0], q[1], q[2]) / 255.0f;
  };
  struct Profile {
    float weight;
    glm::vec3 core;
  };
  auto across = [&](glm::vec3 a, glm::vec3 b, float t, glm::vec3 surface, glm::vec3 ink) {
    const glm::vec2 pa = cam.to_pixel(a), pb = cam.to_pixel(b);
    const glm::vec2 p = pa + t * (pb - pa), n = glm::normalize(glm::vec2(-(pb - pa).y, (pb - pa).x));
    Profile out{0.0f, surface};
    float best = 0.0f;
    for (int k = -8; k <= 8; ++k) {
      const glm::vec2 q = p + static_cast<float>(k) * n;
      const glm::vec3 col = px(static_cast<int>(q.x), static_cast<int>(q.y));
      const float s = glm::clamp(glm::dot(surface - col, surface - ink) / glm::dot(surface - ink, surface - ink), 0.0f, 1.0f);
      out.weight += s;  // one pixel of perpendicular distance per step
      if (s > best) best = s, out.core = col;
    }
    return out;
  };
  const glm::vec3 plane_c(0.6f), box_c(0.9f), black(0.0f), grey(0.3f);
  const glm::vec3 fa = edge.points[0], fb = edge.points[1];
  const glm::vec3 mid = cam.to_pixel(0.5f * (fa + fb));
  // Points of the front edge left and right of the plane's border (screen centre).
  const bool x_to_the_right = cam.to_pixel(fb).x > cam.to_pixel(fa).x;
  const float t_left = x_to_the_right ? 0.2f : 0.8f, t_right = 1.0f - t_left;
  ASSERT_LT(cam.to_pixel(glm::mix(fa, fb, t_left)).x, mid.x - 10);
  ASSERT_GT(cam.to_pixel(glm::mix(fa, fb, t_right)).x, mid.x + 10);
  const Profile visible = across(fa, fb, t_right, box_c, black);
  const Profile hidden = across(fa, fb, t_left, plane_c, grey);
  EXPECT_LT(glm::length(visible.core - black), 0.15f) << "the visible edge is in its pen's colour";
  EXPECT_LT(glm::length(hidden.core - grey), 0.1f) << "behind the plane the edge is present, in the hidden pen's colour";
  EXPECT_GT(visible.weight, 3.0f);
  EXPECT_LT(hidden.weight, 2.6f);
  EXPECT_GT(hidden.weight, 1.2f);
  // Without the plane, the back edge: behind the box's own faces, drawn over them in the hidden pen.
  fig.primitives.erase(fig.primitives.begin() + 1);
  renderer().render_figure_into(img, fig);
  const Profile back_hidden = across(back.points[0], back.points[1], 0.5f, box_c, grey);
  EXPECT_LT(glm::length(back_hidden.core - grey), 0.1f);
  EXPECT_LT(back_hidden.weight, 2.6f);
}

}  // namespace
}  // namespace rotviz::render::gl
