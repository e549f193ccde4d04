// SPDX-License-Identifier: MIT
/// Camera conventions (matplotlib's view_init: azimuth from +x towards +y, elevation above the
/// xy-plane, z up) and auto-fit. No GL needed.

#include <gtest/gtest.h>

#include <vector>

#include "rotviz/render/figure/camera.hpp"

namespace rotviz::render {
namespace {

const std::vector<glm::vec3> kCube = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};

TEST(Camera, AzimuthZeroElevationZeroLooksAlongMinusXWithYRightAndZUp) {
  figure::CameraOptions o;
  o.azimuth_deg = 0;
  o.elevation_deg = 0;
  const figure::Camera c = figure::make_camera(o, kCube, 200, 100);
  EXPECT_NEAR(glm::length(c.to_eye - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  const glm::vec3 centre = c.to_pixel({0, 0, 0}), y = c.to_pixel({0, 0.5f, 0}), z = c.to_pixel({0, 0, 0.5f});
  EXPECT_NEAR(centre.x, 100.0f, 1e-3f);
  EXPECT_NEAR(centre.y, 50.0f, 1e-3f);
  EXPECT_GT(y.x, centre.x + 5);  // +y to the right
  EXPECT_NEAR(y.y, centre.y, 1e-3f);
  EXPECT_LT(z.y, centre.y - 5);  // +z up (pixel rows grow downwards)
}

TEST(Camera, AzimuthNinetyPutsMinusXOnTheRight) {
  figure::CameraOptions o;
  o.azimuth_deg = 90;
  o.elevation_deg = 0;
  const figure::Camera c = figure::make_camera(o, kCube, 200, 100);
  EXPECT_GT(c.to_pixel({-0.5f, 0, 0}).x, c.to_pixel({0, 0, 0}).x + 5);
}

TEST(Camera, ReferenceViewDirectionMatchesReferenceMd) {
  // REFERENCE.md: e = (cos15 cos20, cos15 sin20, sin15) = (0.908, 0.330, 0.259).
  const glm::vec3 e = figure::view_direction(20.0, 15.0);
  EXPECT_NEAR(e.x, 0.908f, 1e-3f);
  EXPECT_NEAR(e.y, 0.330f, 1e-3f);
  EXPECT_NEAR(e.z, 0.259f, 1e-3f);
}

TEST(Camera, StraightDownIsDefined) {
  figure::CameraOptions o;
  o.azimuth_deg = -90;
  o.elevation_deg = 90;
  const figure::Camera c = figure::make_camera(o, kCube, 100, 100);
  const glm::vec3 centre = c.to_pixel({0, 0, 0});
  EXPECT_GT(c.to_pixel({0.5f, 0, 0}).x, centre.x + 5);  // x right
  EXPECT_LT(c.to_pixel({0, 0.5f, 0}).y, centre.y - 5);  // y up
}

TEST(Camera, AutoFitKeepsEveryPointInsideWithTheMargin) {
  for (figure::Projection p : {figure::Projection::orthographic, figure::Projection::perspective}) {
    figure::CameraOptions o;
    o.projection = p;
    o.margin = 0.1;
    const figure::Camera c = figure::make_camera(o, kCube, 320, 180);
    float min_x = 1e9f, max_x = -1e9f, min_y = 1e9f, max_y = -1e9f, max_ndc = 0.0f;
    for (const glm::vec3& q : kCube) {
      const glm::vec3 px = c.to_pixel(q);
      max_ndc = std::max({max_ndc, std::abs(px.x - 160.0f) / 160.0f, std::abs(px.y - 90.0f) / 90.0f});
      min_x = std::min(min_x, px.x), max_x = std::max(max_x, px.x);
      min_y = std::min(min_y, px.y), max_y = std::max(max_y, px.y);
    }
    const float m = 0.1f * 180.0f;
    EXPECT_GE(min_x, m - 0.5f);
    EXPECT_GE(min_y, m - 0.5f);
    EXPECT_LE(max_x, 320 - m + 0.5f);
    EXPECT_LE(max_y, 180 - m + 0.5f);
    // Framed on the projected box, centred: it reaches the margin on two opposite sides.
    EXPECT_NEAR(std::max((max_y - min_y) / (180.0f - 2 * m), (max_x - min_x) / (320.0f - 2 * m)), 1.0f, 0.01f)
        << "auto-fit leaves more room than the margin";
    EXPECT_NEAR(0.5f * (min_x + max_x), 160.0f, 0.5f);
    EXPECT_NEAR(0.5f * (min_y + max_y), 90.0f, 0.5f);
    (void)max_ndc;
  }
}

TEST(Camera, AutoFitBesideAReservedRectangleKeepsItClear) {
  for (figure::Projection p : {figure::Projection::orthographic, figure::Projection::perspective}) {
    figure::CameraOptions o;
    o.projection = p;
    o.margin = 0.05;
    const figure::PixelRect panel{{0, 0}, {120, 90}};  // top-left, like the overlay panel
    const figure::Camera c = figure::make_camera(o, kCube, 320, 180, panel);
    EXPECT_EQ(c.frame.min, glm::vec2(120, 0));  // the band right of it shows the cube largest
    EXPECT_EQ(c.frame.max, glm::vec2(320, 180));
    for (const glm::vec3& q : kCube) {
      const glm::vec3 px = c.to_pixel(q);
      EXPECT_GE(px.x, 120.0f + 9.0f - 0.5f);  // the margin (0.05 × 180 px) from the panel
      EXPECT_LE(px.x, 320.0f - 9.0f + 0.5f);
    }
  }
}

}  // namespace
}  // namespace rotviz::render
