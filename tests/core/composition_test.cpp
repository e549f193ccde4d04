// SPDX-License-Identifier: MIT
// The Gibbs composition rule (composition.hpp) against explicit matrix products: its order
// (first b₁, then b₂ is A₂A₁), many factors, and the singular cases 1 − b₁·b₂ = 0.
#include "rotviz/core/composition.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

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

TEST(Composition, UndefinedWhereOneMinusB1DotB2IsExactlyZero) {
  // b₁·b₂ = 1 exactly for these doubles (dyadic components): the product is a half turn.
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> exact[] = {
      {{1, 0, 0}, {1, 0, 0}}, {{0.5, 0.5, 0}, {1, 1, 0}}, {{4, 0, 0}, {0.25, 0, 0}}, {{0, 0.125, 2}, {0, 4, 0.25}}};
  for (const auto& [b1, b2] : exact) {
    const GibbsComposition c = compose_gibbs(b1, b2);
    EXPECT_FALSE(c.gibbs);
    ASSERT_NE(c.undefined_reason, nullptr);
    EXPECT_NE(std::string(c.undefined_reason).find("1 − b₁·b₂ = 0"), std::string::npos);
    ASSERT_TRUE(c.quaternion);
    EXPECT_EQ(c.quaternion->w, 0.0);  // the half turn itself, as a quaternion
    EXPECT_TRUE(IsNear(rotation_from_nonzero_quaternion(*c.quaternion),
                       rotation_from_gibbs(b2) * rotation_from_gibbs(b1), 1e-15));
  }
  EXPECT_FALSE(compose_gibbs({Eigen::Vector3d(1, 0, 0), std::nullopt}).gibbs);  // a factor without b
}

// Issue 24: 1 − b₁·b₂ cancels to 1e-14 and 3e-15; the rule stays exact for the doubles given,
// against long double, where the direct formula is 1 % and 4 % off.
TEST(Composition, RuleIsExactWhereOneMinusB1DotB2Cancels) {
  struct Row {
    double b1, b2;
  } rows[] = {{1.0, 0.99999999999999}, {10.0, 0.0999999999999997}, {3.0, 0.3333333333333333}};
  for (const Row& row : rows) {
    const long double exact = (static_cast<long double>(row.b1) + row.b2) / (1.0L - static_cast<long double>(row.b1) * row.b2);
    const GibbsComposition c = compose_gibbs(Eigen::Vector3d(row.b1, 0, 0), Eigen::Vector3d(row.b2, 0, 0));
    ASSERT_TRUE(c.gibbs) << row.b2;
    EXPECT_LE(std::abs((c.gibbs->x() - exact) / exact), 4e-16L) << row.b2;
    EXPECT_LE(std::abs((c.gibbs->x() - exact) / exact), static_cast<long double>(c.relative_accuracy));
    EXPECT_GT(c.condition_number, 1e13);
  }
}

// Issue 24: 90° about x three times passes a half turn at step 2; the rule goes on past it.
TEST(Composition, FoldGoesOnPastAHalfTurn) {
  const Eigen::Vector3d x(1, 0, 0);
  const GibbsComposition c = compose_gibbs({x, x, x});
  ASSERT_TRUE(c.gibbs);
  EXPECT_EQ(*c.gibbs, Eigen::Vector3d(-1, 0, 0));  // 270° = −90° about x, exactly
  EXPECT_EQ(c.half_turn_steps, std::vector<std::size_t>{2});
  // A half-turn factor enters as (0, ω): a half turn about z, then 90° about z, is −90° about z.
  const GibbsComposition h = compose_gibbs(std::vector<CompositionFactor>{
      {std::nullopt, Eigen::Vector3d(0, 0, 1), 0.0}, {Eigen::Vector3d(0, 0, 1), std::nullopt, 0.0}});
  ASSERT_TRUE(h.gibbs);
  EXPECT_EQ(*h.gibbs, Eigen::Vector3d(0, 0, -1));
}

}  // namespace
}  // namespace rotviz::core
