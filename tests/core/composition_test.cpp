// SPDX-License-Identifier: MIT
// The Gibbs composition rule (composition.hpp) against explicit matrix products: its order
// (first b₁, then b₂ is A₂A₁), many factors, and the singular cases 1 − b₁·b₂ = 0.
#include "rotviz/core/composition.hpp"

#include <gtest/gtest.h>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/cayley.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

Eigen::Vector3d random_gibbs(std::mt19937_64& rng) {
  return std::tan(0.5 * random_angle(rng, 0.0, 2.5)) * random_unit_vector(rng);  // φ ≤ 2.5: away from π
}

TEST(Composition, RuleIsTheGibbsVectorOfA2A1) {
  auto rng = seeded_rng(1220);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d b1 = random_gibbs(rng), b2 = random_gibbs(rng);
    const Eigen::Matrix3d product = rotation_from_gibbs(b2) * rotation_from_gibbs(b1);
    const RotationAnalysis r = analyze(product);
    const GibbsComposition c = compose_gibbs(b1, b2);
    ASSERT_TRUE(c.gibbs);
    if (!r.gibbs) continue;  // the product landed on a half turn
    const double scale = std::max(1.0, r.gibbs->norm());
    EXPECT_LT((*c.gibbs - *r.gibbs).norm() / scale, 1e-12 * (1.0 + r.gibbs->squaredNorm()));
    EXPECT_TRUE(IsNear(rotation_from_gibbs(*c.gibbs), product, 1e-13));
  }
}

TEST(Composition, OrderMatters) {
  const Eigen::Vector3d bz(0, 0, 1), bx(1, 0, 0);  // 90° about z, 90° about x
  const Eigen::Vector3d z_then_x = *compose_gibbs(bz, bx).gibbs;
  const Eigen::Vector3d x_then_z = *compose_gibbs(bx, bz).gibbs;
  EXPECT_TRUE(IsNear(rotation_from_gibbs(z_then_x), rotation_from_gibbs(bx) * rotation_from_gibbs(bz), 1e-15));
  EXPECT_GT((z_then_x - x_then_z).norm(), 1.0);
  EXPECT_TRUE(IsNear(z_then_x, Eigen::Vector3d(1, -1, 1), 1e-15));  // b₂ × b₁ = x × z = −y
}

TEST(Composition, ManyFactorsAgainstTheProduct) {
  auto rng = seeded_rng(1221);
  for (int n = 0; n < 200; ++n) {
    std::vector<Eigen::Matrix3d> matrices;
    std::vector<std::optional<Eigen::Vector3d>> gibbs;
    for (int k = 0; k < 2 + n % 5; ++k) {
      gibbs.push_back(0.3 * random_gibbs(rng));  // small turns: no half turn on the way
      matrices.push_back(rotation_from_gibbs(*gibbs.back()));
    }
    const Eigen::Matrix3d product = compose_matrices(matrices);
    Eigen::Matrix3d explicit_product = Eigen::Matrix3d::Identity();
    for (const Eigen::Matrix3d& m : matrices) explicit_product = m * explicit_product;
    EXPECT_TRUE(IsNear(product, explicit_product, 0.0));
    const GibbsComposition c = compose_gibbs(gibbs);
    ASSERT_TRUE(c.gibbs);
    EXPECT_TRUE(IsNear(rotation_from_gibbs(*c.gibbs), product, 1e-13));
  }
}

TEST(Composition, UndefinedWhereOneMinusB1DotB2IsZero) {
  auto rng = seeded_rng(1222);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double t = std::tan(0.5 * random_angle(rng, 0.1, 3.0));
    // b₂ = w/t about the same axis: b₁·b₂ = 1, the two turns add up to π.
    const GibbsComposition c = compose_gibbs(t * w, w / t);
    EXPECT_FALSE(c.gibbs);
    ASSERT_NE(c.undefined_reason, nullptr);
    const RotationAnalysis r = analyze(rotation_from_gibbs(w / t) * rotation_from_gibbs(t * w));
    EXPECT_NEAR(*r.angle_rad, kPi, 1e-7);  // a half turn (to the rounding of tan)
  }
  EXPECT_FALSE(compose_gibbs({Eigen::Vector3d(1, 0, 0), std::nullopt}).gibbs);  // a factor without b
}

}  // namespace
}  // namespace rotviz::core
