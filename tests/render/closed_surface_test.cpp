// SPDX-License-Identifier: MIT
/// Every opaque primitive is a closed, outward-wound surface (tests/render/closed_surface.hpp),
/// and so is everything a figure puts in its culled opaque mesh: back-face culling then removes
/// only triangles that its front faces hide. Also the disc D's triangulation.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/gl/meshes.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/closed_surface.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render {
namespace {

using testing::check_surface;

const glm::vec4 kInk(0.2f, 0.3f, 0.4f, 1.0f);

/// Closed surfaces: every edge matched by its reverse. Pieces may share edges (two runs of a
/// tube meet at a corner with coincident ring vertices), each of them closed.
::testing::AssertionResult closed_surfaces(const gl::TriangleMesh& m) {
  const testing::SurfaceReport r = check_surface(m);
  if (r.closed_and_outward()) return ::testing::AssertionSuccess() << r.str();
  return ::testing::AssertionFailure() << r.str();
}
/// One closed surface: every edge exactly once each way.
::testing::AssertionResult one_closed_surface(const gl::TriangleMesh& m) {
  const testing::SurfaceReport r = check_surface(m);
  if (r.closed_and_outward() && r.pieces == 1 && r.repeated_edges == 0) return ::testing::AssertionSuccess() << r.str();
  return ::testing::AssertionFailure() << r.str();
}

TEST(ClosedSurface, CheckerTellsOpenAndInsideOutApart) {
  gl::TriangleMesh sphere;
  gl::add_sphere(sphere, glm::vec3(0.0f), 1.0f, kInk, 4, 8);
  EXPECT_TRUE(one_closed_surface(sphere));
  gl::TriangleMesh open = sphere;
  open.indices.resize(open.indices.size() - 3);
  EXPECT_FALSE(one_closed_surface(open));
  gl::TriangleMesh inside_out = sphere;
  for (std::size_t t = 0; t < inside_out.indices.size(); t += 3)
    std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
  for (gl::Vertex& v : inside_out.vertices) v.normal = -v.normal;  // normals agree: only the volume tells
  const testing::SurfaceReport r = check_surface(inside_out);
  EXPECT_EQ(r.unmatched_edges, 0u);
  EXPECT_EQ(r.inside_out_pieces, 1u) << r.str();
  gl::TriangleMesh flipped_piece = sphere;  // one triangle wound the other way
  std::swap(flipped_piece.indices[1], flipped_piece.indices[2]);
  EXPECT_FALSE(one_closed_surface(flipped_piece));
  gl::TriangleMesh cone;  // its base cap repeats the side's rim vertices (other normals)
  gl::add_cone(cone, glm::vec3(0.0f), {0, 0, 1}, 0.5f, kInk, 8);
  EXPECT_TRUE(one_closed_surface(cone));
  gl::TriangleMesh cracked = cone;  // a cap vertex one ulp off the rim: a possible crack, not shared
  gl::Vertex& last = cracked.vertices.back();
  last.position.x = std::nextafter(last.position.x, 2.0f);
  EXPECT_FALSE(one_closed_surface(cracked));
}

TEST(ClosedSurface, TubesAreClosedWithCapsAndJoints) {
  const glm::vec3 straight[2] = {{0, 0, 0}, {1, 0.2f, 0.1f}};
  const glm::vec3 corner[3] = {{0, 0, 0}, {0.1f, 0, 0}, {0.1f, 0.1f, 0}};  // the right-angle mark
  const glm::vec3 rhombus[3] = {{1, 0.6f, 0.3f}, {0.4f, 1.5f, 0.9f}, {-0.6f, 0.9f, 0.6f}};
  const glm::vec3 square[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const glm::vec3 z_axis[2] = {{0, 0, -1}, {0, 0, 1}};
  const auto arc = figure::arc_points({}, {1, 0, 0}, {0, 1, 0}, 1.0f, 0.0f, 2.0f, 40);
  const auto circle = figure::arc_points({0, 0, 0.3f}, {0, 0.6f, 0.8f}, {1, 0, 0}, 1.3f, 0.0f, 6.2831853f, 128);
  struct Case {
    const char* name;
    std::vector<glm::vec3> points;
    bool closed;
  };
  const std::vector<Case> cases{
      {"straight", {std::begin(straight), std::end(straight)}, false},
      {"along z", {std::begin(z_axis), std::end(z_axis)}, false},
      {"right-angle mark", {std::begin(corner), std::end(corner)}, false},
      {"rhombus sides", {std::begin(rhombus), std::end(rhombus)}, false},
      {"arc", arc, false},
      {"circle (closed)", circle, true},
      {"square (closed, corners)", {std::begin(square), std::end(square)}, true},
      {"square (open)", {std::begin(square), std::end(square)}, false},
      {"two points (closed)", {std::begin(straight), std::end(straight)}, true},
  };
  for (const Case& c : cases)
    for (int sides : {6, 8, 10}) {
      gl::TriangleMesh m;
      gl::add_tube(m, c.points, 0.01f, kInk, c.closed, sides);
      EXPECT_TRUE(closed_surfaces(m)) << c.name << ", " << sides << " sides";
    }
}

TEST(ClosedSurface, DashesConesSpheresArrowsAreClosed) {
  for (float len : {1.0f, 0.05f, 0.013f}) {  // many dashes, a few, one shorter than a dash
    gl::TriangleMesh m;
    gl::add_dashed_tube(m, {0.2f, 0.1f, 0.9f}, glm::vec3(0.2f, 0.1f, 0.9f) + len * glm::vec3(0.6f, 0, -0.8f), 0.004f,
                    0.02f, 0.014f, kInk);
    const testing::SurfaceReport r = check_surface(m);
    EXPECT_TRUE(r.closed_and_outward() && r.repeated_edges == 0) << "dashed tube of " << len << ": " << r.str();
  }
  gl::TriangleMesh cone;
  gl::add_cone(cone, {0.1f, 0.2f, 0.3f}, {0.5f, -0.2f, 0.9f}, 0.07f, kInk, 20);
  EXPECT_TRUE(one_closed_surface(cone)) << "cone";
  for (auto [rings, segments] : {std::pair{2, 3}, {4, 10}, {10, 20}, {12, 24}}) {
    gl::TriangleMesh m;
    gl::add_sphere(m, {0.3f, -0.2f, 0.1f}, 0.05f, kInk, rings, segments);
    EXPECT_TRUE(one_closed_surface(m)) << "sphere " << rings << " × " << segments;
  }
  const gl::ArrowStyle style{0.01f, 0.033f, 0.1f};
  const glm::vec3 tips[] = {{1, 0.6f, 0.3f}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0.05f, 0.02f, 0}};
  for (const glm::vec3& tip : tips) {  // the last one short: its head is shortened
    gl::TriangleMesh m;
    gl::add_arrow(m, glm::vec3(0.0f), tip, style, kInk);
    EXPECT_TRUE(closed_surfaces(m)) << "arrow to " << tip.x << ", " << tip.y << ", " << tip.z;
    EXPECT_EQ(check_surface(m).pieces, 2u) << "shaft and head";
  }
}

TEST(ClosedSurface, OpaqueBodiesAreClosed) {
  // Grid 1 is what an opaque body gets (body_grid): the box, and box and fin as one surface.
  EXPECT_TRUE(one_closed_surface(testing::mesh_of(figure::reference_box_body(1)))) << "reference box";
  EXPECT_TRUE(one_closed_surface(testing::mesh_of(figure::standard_body(1)))) << "standard body";
  // The translucent standard body (never culled) keeps its fin standing open on the +z face.
  EXPECT_FALSE(one_closed_surface(testing::mesh_of(figure::standard_body(16))));
}

TEST(ClosedSurface, OpaqueBodyKeepsItsOutline) {
  // Box and fin made one surface: the fin's foot is still a feature edge (now a 90° crease).
  // Box 4 × (2.0 + 1.2 + 0.6); fin: foot 2 × (0.75 + 0.12), the two slopes and trailing edges
  // 2 × (|(0.75, 0.48)| + 0.48), its top 0.12. (The translucent body's finer fin adds the
  // edges where its faces of different subdivision meet, T-junctions: drawn twice, in place.)
  double length = 0.0;
  for (const auto& [a, b] : figure::standard_body(1).edges) length += glm::length(b - a);
  const double expected = 4 * 3.8 + 2 * 0.87 + 2 * (std::hypot(0.75, 0.48) + 0.48) + 0.12;
  EXPECT_NEAR(length, expected, 1e-4);
}

/// Figures with everything that goes into the opaque mesh, in several poses and views.
std::vector<std::pair<const char*, figure::FigureOptions>> figure_cases() {
  std::vector<std::pair<const char*, figure::FigureOptions>> out;
  out.emplace_back("reference", testing::reference_options());
  figure::FigureOptions all;
  all.show.frame = all.show.fixed_point = all.show.point = all.show.path = true;
  all.show.right_angle = all.show.projections = all.show.eigenbasis = all.show.rhombus = true;
  all.body.edges = true;
  out.emplace_back("every element", all);
  figure::FigureOptions opaque = all;
  opaque.body.opacity = 1.0f;
  opaque.body.ghost_opacity = 1.0f;
  out.emplace_back("opaque standard body and ghost", opaque);
  figure::FigureOptions thick = opaque;
  thick.style.line_width_px = 12.0f;
  thick.camera.elevation_deg = -60.0;
  thick.camera.azimuth_deg = 200.0;
  out.emplace_back("thick lines from below", thick);
  return out;
}

TEST(ClosedSurface, FigureCullsOnlyClosedSurfaces) {
  const core::RotationAnalysis a = testing::reference_analysis();
  const Eigen::Matrix3d half = core::rotation_from_axis_angle(*a.axis, 0.5 * *a.angle_rad);
  for (const auto& [name, o] : figure_cases())
    for (const Eigen::Matrix3d& pose : {Eigen::Matrix3d(testing::reference_matrix()), half}) {
      figure::FigureInput in = figure::figure_input(a, pose);
      const gl::RasterMeshes fig = gl::tessellate(figure::build_figure(in, o, figure::make_body(o.body)));
      // Pieces may touch (arrows from C, a dome on a sphere): edges are matched, not unique.
      const testing::SurfaceReport r = check_surface(fig.opaque);
      EXPECT_TRUE(r.closed_and_outward()) << name << ": " << r.str();
      EXPECT_EQ(fig.opaque_two_sided.triangle_count(), 0u) << name;
    }
}

TEST(ClosedSurface, OpaqueUserMeshIsDrawnTwoSided) {
  figure::FigureOptions o = testing::reference_options();
  o.body.kind = figure::BodyKind::mesh;
  o.body.mesh.positions = {1.2f, 0, -0.4f, -0.6f, 1.0f, -0.4f, -0.6f, -1.0f, -0.4f, 0, 0, 1.2f};
  o.body.mesh.indices = {0, 2, 1, 0, 1, 3};  // two faces of a tetrahedron: open
  const gl::RasterMeshes fig = gl::tessellate(
      figure::build_figure(figure::figure_input(testing::reference_analysis(), testing::reference_matrix()), o, figure::make_body(o.body)));
  EXPECT_EQ(fig.opaque_two_sided.triangle_count(), 2u);
  EXPECT_TRUE(check_surface(fig.opaque).closed_and_outward());
  o.body.opacity = 0.5f;  // translucent: the sorted pass, as before
  const gl::RasterMeshes glass = gl::tessellate(
      figure::build_figure(figure::figure_input(testing::reference_analysis(), testing::reference_matrix()), o, figure::make_body(o.body)));
  EXPECT_EQ(glass.opaque_two_sided.triangle_count(), 0u);
  EXPECT_EQ(glass.translucent.triangle_count(), 2u);
}

TEST(DiscTriangulation, OneRingIsTheRimPolygonWithoutSlivers) {
  const glm::vec3 centre(0.1f, -0.2f, 0.05f), n = glm::normalize(glm::vec3(0.3f, 0.5f, 0.81f));
  const float radius = 1.7f;
  const int segments = 128;
  gl::TriangleMesh m;
  gl::add_disc(m, centre, n, radius, kInk, 0.0f, 1, segments);
  // Exactly the rim the centre fan had: the same `segments` points, in order, and no others.
  ASSERT_EQ(m.vertices.size(), static_cast<std::size_t>(segments));
  const glm::vec3 u = figure::any_perpendicular(n), v = glm::cross(n, u);
  for (int s = 0; s < segments; ++s) {
    const float t = 6.28318530717958647692f * static_cast<float>(s) / static_cast<float>(segments);
    EXPECT_EQ(m.vertices[static_cast<std::size_t>(s)].position, centre + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  ASSERT_EQ(m.triangle_count(), static_cast<std::size_t>(segments - 2));
  // Counter-clockwise about n, covering the polygon once (areas add up), each edge inside the
  // polygon shared by two triangles, the rim's edges by one.
  double area = 0.0, inner_length = 0.0;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const std::uint32_t* i = &m.indices[3 * t];
    const glm::vec3 a = m.vertices[i[0]].position, b = m.vertices[i[1]].position, c = m.vertices[i[2]].position;
    const float twice = glm::dot(glm::cross(b - a, c - a), n);
    EXPECT_GT(twice, 0.0f) << "triangle " << t << " is not counter-clockwise about the normal";
    area += 0.5 * twice;
    for (int e = 0; e < 3; ++e) ++edges[std::minmax(i[e], i[(e + 1) % 3])];
  }
  const double polygon = 0.5 * segments * radius * radius * std::sin(2.0 * M_PI / segments);
  EXPECT_NEAR(area, polygon, 1e-4 * polygon);
  const auto last = static_cast<std::uint32_t>(segments - 1);
  for (const auto& [e, count] : edges) {
    const bool rim = e.second - e.first == 1 || (e.first == 0 && e.second == last);
    EXPECT_EQ(count, rim ? 1 : 2) << "edge " << e.first << "–" << e.second;
    if (!rim) inner_length += glm::length(m.vertices[e.second].position - m.vertices[e.first].position);
  }
  // No long slivers: a centre fan's inner edges are `segments` radii (128 r); halving's are a
  // diameter, then chords halving in length as they double in number, ≈ 2πr a level: 33 r.
  EXPECT_LT(inner_length, 0.3 * segments * radius);
}

TEST(DiscTriangulation, SeveralRingsKeepTheirSmallTriangles) {
  // Discs sorted triangle by triangle against a body keep the rings × segments grid.
  gl::TriangleMesh m;
  gl::add_disc(m, glm::vec3(0.0f), {0, 0, 1}, 1.0f, kInk, 1.0f, 10, 72);
  EXPECT_EQ(m.vertices.size(), 1u + 10u * 72u);
  EXPECT_EQ(m.triangle_count(), 72u + 9u * 72u * 2u);
}

}  // namespace
}  // namespace rotviz::render
