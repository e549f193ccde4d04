// SPDX-License-Identifier: MIT
#include "rotviz/core/euler.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

Eigen::Matrix3d about(char axis, double angle) {
  const int i = std::tolower(static_cast<unsigned char>(axis)) - 'x';
  return reference_rotation(Eigen::Vector3d::Unit(i), angle);
}

TEST(Euler, ExactlyTwelveOrdersPerCaseAreValid) {
  const std::string letters = "XYZ";
  for (const bool upper : {true, false}) {
    int valid = 0;
    for (char a : letters) {
      for (char b : letters) {
        for (char c : letters) {
          std::string order{a, b, c};
          if (!upper) {
            for (char& ch : order) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
          }
          const EulerOrderParse p = parse_euler_order(order);
          EXPECT_EQ(p.order.has_value(), a != b && b != c) << order;
          EXPECT_EQ(p.reason.empty(), p.order.has_value()) << order;
          if (p.order) {
            ++valid;
            EXPECT_EQ(p.order->intrinsic, upper);
          }
        }
      }
    }
    EXPECT_EQ(valid, 12);
  }
}

TEST(Euler, InvalidOrdersSayWhy) {
  EXPECT_EQ(parse_euler_order("XXY").reason, "unknown Euler order \"XXY\": two consecutive axes are equal");
  EXPECT_EQ(parse_euler_order("zyy").reason, "unknown Euler order \"zyy\": two consecutive axes are equal");
  EXPECT_EQ(parse_euler_order("XY").reason, "unknown Euler order \"XY\": it must have exactly 3 letters");
  EXPECT_EQ(parse_euler_order("XYZX").reason, "unknown Euler order \"XYZX\": it must have exactly 3 letters");
  EXPECT_EQ(parse_euler_order("").reason, "unknown Euler order \"\": it must have exactly 3 letters");
  EXPECT_EQ(parse_euler_order("XQZ").reason, "unknown Euler order \"XQZ\": letters must be X, Y or Z");
  EXPECT_EQ(parse_euler_order("XyZ").reason,
            "unknown Euler order \"XyZ\": mixes intrinsic (upper-case) and extrinsic (lower-case) axes");
}

TEST(Euler, IntrinsicAndExtrinsicAreExplicitProductsOfElementaryRotations) {
  auto rng = seeded_rng(50);
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                          "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  for (int n = 0; n < 200; ++n) {
    const std::array<double, 3> g{random_angle(rng, -kPi, kPi), random_angle(rng, -kPi, kPi),
                                  random_angle(rng, -kPi, kPi)};
    for (const char* o : orders) {
      const std::string upper = o;
      std::string lower = upper;
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      const Eigen::Matrix3d intrinsic = about(o[0], g[0]) * about(o[1], g[1]) * about(o[2], g[2]);
      const Eigen::Matrix3d extrinsic = about(o[2], g[2]) * about(o[1], g[1]) * about(o[0], g[0]);
      EXPECT_TRUE(IsNear(rotation_from_euler(*parse_euler_order(upper).order, g), intrinsic, 1e-14)) << upper;
      EXPECT_TRUE(IsNear(rotation_from_euler(*parse_euler_order(lower).order, g), extrinsic, 1e-14)) << lower;
      // Intrinsic "XYZ"(α, β, γ) is extrinsic "zyx"(γ, β, α).
      const std::string reversed_lower{lower[2], lower[1], lower[0]};
      EXPECT_TRUE(IsNear(rotation_from_euler(*parse_euler_order(reversed_lower).order, {g[2], g[1], g[0]}),
                         intrinsic, 1e-14));
    }
  }
}

TEST(Euler, ElementaryRotationsAreRightHanded) {
  // R_z(90°) takes x to y, R_x(90°) takes y to z, R_y(90°) takes z to x.
  EXPECT_TRUE(IsNear(elementary_rotation(2, kPi / 2) * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1e-16));
  EXPECT_TRUE(IsNear(elementary_rotation(0, kPi / 2) * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1e-16));
  EXPECT_TRUE(IsNear(elementary_rotation(1, kPi / 2) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), 1e-16));
}

TEST(Euler, KnownScipyValue) {
  // scipy: Rotation.from_euler('xyz', [90, 90, 0], degrees=True).as_matrix()
  //   = R_y(90) R_x(90) (extrinsic) = [[0, 1, 0], [0, 0, -1], [-1, 0, 0]].
  Eigen::Matrix3d expected;
  expected << 0, 1, 0,
              0, 0, -1,
              -1, 0, 0;
  EXPECT_TRUE(IsNear(rotation_from_euler(*parse_euler_order("xyz").order, {kPi / 2, kPi / 2, 0}), expected, 1e-15));
}

}  // namespace
}  // namespace rotviz::core
