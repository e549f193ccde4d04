// SPDX-License-Identifier: MIT
// Improper orthogonal matrices named (plane reflection, point inversion, rotoreflection), and the
// nearest rotation's uniqueness (so3.hpp nearest_rotation_checked), table-driven.
#include "rotviz/core/improper.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/so3.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

TEST(Improper, PlaneReflectionHasItsNormal) {
  const RotationAnalysis r = analyze(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix(), Eigen::Vector3d(1, 2, 3));
  ASSERT_EQ(r.classification, Classification::reflection);
  ASSERT_TRUE(r.improper);
  EXPECT_EQ(r.improper->kind, ImproperKind::plane_reflection);
  EXPECT_TRUE(IsNear(*r.improper->axis, Eigen::Vector3d::UnitZ(), 0.0));
  // What exists for every matrix is reported: v₁ = A v₀ and the eigenvalues, in the order of
  // every det −1 matrix (issue 24): −1 (the axis, here n), then e^{±jφ'} = 1, 1.
  EXPECT_TRUE(IsNear(r.rhombus->v1, Eigen::Vector3d(1, 2, -3), 0.0));
  EXPECT_TRUE(IsNear(r.rhombus->d_plus, Eigen::Vector3d(2, 4, 0), 0.0));
  EXPECT_TRUE(IsNear(r.rhombus->d_minus, Eigen::Vector3d(0, 0, -6), 0.0));
  const auto& l = *r.eigenvalues;
  EXPECT_NEAR(std::abs(l[0] + 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(l[1] - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(l[2] - 1.0), 0.0, 1e-15);
  EXPECT_NE(std::string(r.gibbs_undefined_reason).find("A + I is singular"), std::string::npos);
}

TEST(Improper, RandomPlaneReflections) {
  auto rng = seeded_rng(1210);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d nrm = random_unit_vector(rng);
    const ImproperOrthogonal im = improper_orthogonal(Eigen::Matrix3d::Identity() - 2.0 * nrm * nrm.transpose());
    ASSERT_EQ(im.kind, ImproperKind::plane_reflection);
    EXPECT_TRUE(IsNear(*im.axis, canonical(nrm), 1e-15));
  }
}

TEST(Improper, PointInversion) {
  const ImproperOrthogonal im = improper_orthogonal(-Eigen::Matrix3d::Identity());
  EXPECT_EQ(im.kind, ImproperKind::point_inversion);
  EXPECT_FALSE(im.axis);
  EXPECT_EQ(im.angle_rad, std::numbers::pi);
}

TEST(Improper, RotoreflectionRecoversAxisAndAngle) {
  auto rng = seeded_rng(1211);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 1e-3, kPi - 1e-3);
    const Eigen::Matrix3d a = rotoreflection(w, phi);
    // The definition, independently: R(ω, φ)(I − 2ωωᵀ) turns by φ about ω and mirrors ω.
    EXPECT_TRUE(IsNear(a * w, -w, 1e-15));
    const ImproperOrthogonal im = improper_orthogonal(a);
    ASSERT_EQ(im.kind, ImproperKind::rotoreflection);
    EXPECT_NEAR(im.angle_rad, phi, 1e-13);
    EXPECT_TRUE(IsNear(*im.axis, w, 1e-12));
    EXPECT_TRUE(IsNear(rotoreflection(*im.axis, im.angle_rad), a, 1e-14));
  }
}

struct NearestCase {
  const char* name;
  Eigen::Matrix3d a;
  bool unique;
  const char* reason_starts;  // when not unique
};

TEST(NearestRotation, UniqueOrSaysWhyNot) {
  Eigen::Matrix3d rank_one = Eigen::Vector3d(1, 2, 3) * Eigen::Vector3d(0.5, -1, 2).transpose();
  const Eigen::Matrix3d r = reference_rotation(Eigen::Vector3d(0, 0.6, 0.8), 0.7);
  const NearestCase cases[] = {
      {"diag(1,1,-1)", Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix(), false, "det A < 0"},
      {"zero", Eigen::Matrix3d::Zero(), false, "A is the zero matrix"},
      {"rank one", rank_one, false, "A has rank one"},
      {"2I", 2.0 * Eigen::Matrix3d::Identity(), true, nullptr},        // tr(RᵀA) = 2 tr R: only I
      {"diag(3,2,0)", Eigen::Vector3d(3, 2, 0).asDiagonal().toDenseMatrix(), true, nullptr},  // rank 2
      {"diag(3,2,-1)", Eigen::Vector3d(3, 2, -1).asDiagonal().toDenseMatrix(), true, nullptr},  // σ₂ > σ₃
      {"noisy rotation", r + 1e-3 * Eigen::Matrix3d::Ones(), true, nullptr},
      {"-I", -Eigen::Matrix3d::Identity(), false, "det A < 0"},
  };
  for (const NearestCase& c : cases) {
    const NearestRotation n = nearest_rotation_checked(c.a);
    EXPECT_EQ(n.not_unique_reason == nullptr, c.unique) << c.name;
    if (!c.unique) {
      EXPECT_EQ(std::string(n.not_unique_reason).rfind(c.reason_starts, 0), 0u) << c.name;
    }
    EXPECT_EQ(classify(n.rotation), Classification::rotation) << c.name;
  }
  EXPECT_TRUE(IsNear(nearest_rotation_checked(2.0 * Eigen::Matrix3d::Identity()).rotation, Eigen::Matrix3d::Identity(), 1e-15));
}

}  // namespace
}  // namespace rotviz::core
