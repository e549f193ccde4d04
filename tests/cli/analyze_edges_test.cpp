// SPDX-License-Identifier: MIT
// `rotviz analyze` at the edges (issue 12), as a user types it: every example the issue quotes,
// products of rotations with --then against explicit matrix products, --euler --as-sequence,
// the nearest rotation that is not unique, and the text layout at any magnitude.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/run_binary.hpp"

namespace {

using nlohmann::json;
using rotviz::test::run_rotviz;

constexpr double kPi = std::numbers::pi;

json analyze_json(std::vector<std::string> args) {
  args.insert(args.begin(), {"analyze", "--json"});
  const auto r = run_rotviz(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json::object();
}

Eigen::Vector3d vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

Eigen::Matrix3d mat(const json& j) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j.at(r).at(c).get<double>();
  return m;
}

std::string numbers(const double* x, int n) {
  std::string s;
  char buffer[40];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", x[i]);
    s += (i ? "," : "") + std::string(buffer);
  }
  return s;
}

// ---- The examples -------------------------------------------------------------------

TEST(AnalyzeEdges, HugeAxisAndGibbs) {
  const json a = analyze_json({"--axis", "1.5e308,1.5e308,1.5e308", "--angle", "50"});
  EXPECT_NEAR(a["angle_deg"].get<double>(), 50.0, 1e-12);
  EXPECT_TRUE(vec(a["axis"]).isApprox(Eigen::Vector3d::Ones().normalized(), 1e-15));
  const json g = analyze_json({"--gibbs", "1.5e308,1.5e308,1.5e308"});
  EXPECT_EQ(g["angle_rad"].get<double>(), kPi);
  EXPECT_TRUE(g["axis_sign_ambiguous"].get<bool>());
  EXPECT_TRUE(vec(g["axis"]).isApprox(Eigen::Vector3d::Ones().normalized(), 1e-15));
}

TEST(AnalyzeEdges, SubnormalAxisTinyAnglesTinyGibbsTinyPoint) {
  const json s = analyze_json({"--axis", "1e-320,1e-320,0", "--angle", "50"});
  EXPECT_EQ(s["classification"], "rotation");
  EXPECT_TRUE(vec(s["axis"]).isApprox(Eigen::Vector3d(1, 1, 0).normalized(), 1e-15));
  const json t = analyze_json({"--axis", "0,0,1", "--angle", "1e-200rad"});
  EXPECT_NEAR(t["angle_rad"].get<double>(), 1e-200, 1e-215);
  EXPECT_NEAR(t["gibbs"][2].get<double>(), 5e-201, 5e-216);
  EXPECT_TRUE(vec(t["axis"]).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  const json t160 = analyze_json({"--axis", "0,0,1", "--angle", "1e-160rad"});
  EXPECT_NEAR(t160["angle_rad"].get<double>(), 1e-160, 1e-175);
  const json g = analyze_json({"--gibbs", "1e-300,2e-300,3e-300"});
  EXPECT_NEAR(g["angle_rad"].get<double>(), 2e-300 * std::sqrt(14.0), 1e-314);
  const json p = analyze_json({"--point", "1e-200,-3e-200,2e-200", "--axis", "0.3,0.5,0.81", "--angle", "100"});
  EXPECT_TRUE(p["point"]["angle_undefined_reason"].is_null());
  EXPECT_NEAR(p["point"]["angle_from_projections_rad"].get<double>(), 100 * kPi / 180, 1e-14);
}

TEST(AnalyzeEdges, NoSnappingNearZeroAndPi) {
  const json z = analyze_json({"--axis", "0,0,-1", "--angle", "1e-12rad"});
  EXPECT_TRUE(vec(z["axis"]).isApprox(Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_LE(z["checks"]["eq15"].get<double>(), 1e-15);
  EXPECT_TRUE(z["angle_uncertainty_rad"].is_number());
  const json p = analyze_json({"--axis", "0,0,-1", "--angle", "3.141592653589693rad"});
  EXPECT_FALSE(p["axis_sign_ambiguous"].get<bool>());
  EXPECT_TRUE(vec(p["axis"]).isApprox(Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_LT(p["quaternion"]["z"].get<double>(), 0.0);
  const json c = analyze_json({"--axis", "-1e-10,1,0", "--angle", "180"});
  EXPECT_TRUE(c["axis_sign_ambiguous"].get<bool>());
  EXPECT_GT(c["axis"][0].get<double>(), 0.0) << "the first non-zero component is positive";
}

TEST(AnalyzeEdges, EveryMatrixHasItsEigenvaluesAndPoint) {
  const json r = analyze_json({"--matrix", "1,0,0;0,1,0;0,0,-1", "--point", "1,2,3"});
  EXPECT_TRUE(vec(r["point"]["v1"]).isApprox(Eigen::Vector3d(1, 2, -3), 0.0));
  EXPECT_TRUE(vec(r["point"]["d_plus"]).isApprox(Eigen::Vector3d(2, 4, 0), 0.0));
  EXPECT_EQ(r["eigenvalues"].size(), 3u);
  EXPECT_EQ(r["improper"]["kind"], "plane_reflection");
  EXPECT_TRUE(vec(r["improper"]["axis"]).isApprox(Eigen::Vector3d::UnitZ(), 0.0));
  EXPECT_NE(r["gibbs_undefined_reason"].get<std::string>().find("A + I is singular"), std::string::npos);
  const json inv = analyze_json({"--matrix", "-1,0,0;0,-1,0;0,0,-1"});
  EXPECT_EQ(inv["improper"]["kind"], "point_inversion");
  // A rotoreflection: 90° about z, then the mirror z → −z.
  const json rr = analyze_json({"--matrix", "0,-1,0;1,0,0;0,0,-1"});
  EXPECT_EQ(rr["improper"]["kind"], "rotoreflection");
  EXPECT_NEAR(rr["improper"]["angle_deg"].get<double>(), 90.0, 1e-12);
  EXPECT_TRUE(vec(rr["improper"]["axis"]).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  // Not orthogonal: complex eigenvalues still given (a scaled rotation by 90° about z).
  const json n = analyze_json({"--matrix", "0,-2,0;2,0,0;0,0,2"});
  EXPECT_EQ(n["classification"], "not_orthogonal");
  EXPECT_NEAR(std::abs(n["eigenvalues"][1]["im"].get<double>()), 2.0, 1e-14);
}

TEST(AnalyzeEdges, NearestRotationThatIsNotUniqueIsExit2) {
  for (const char* m : {"1,0,0;0,1,0;0,0,-1", "0,0,0;0,0,0;0,0,0", "1,2,3;2,4,6;3,6,9"}) {
    const auto r = run_rotviz({"analyze", "--matrix", m, "--nearest-rotation"});
    EXPECT_EQ(r.exit_code, 2) << m;
    EXPECT_NE(r.err.find("--nearest-rotation: the nearest rotation is not unique"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
  // 2I has one nearest rotation, I: tr(Rᵀ 2I) = 2 tr R is largest only at R = I.
  const json two = analyze_json({"--matrix", "2,0,0;0,2,0;0,0,2", "--nearest-rotation"});
  EXPECT_EQ(two["angle_rad"].get<double>(), 0.0);
}

// ---- Text layout ----------------------------------------------------------------------------

/// The column (in code points) at which each entry of a matrix row ends must agree across rows.
TEST(AnalyzeEdges, TextMatricesAlignAtAnyMagnitude) {
  const auto r = run_rotviz({"analyze", "--axis", "1,2,3", "--angle", "179.95"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::vector<std::string> b_rows;
  while (std::getline(lines, line)) {
    if (line.find("⎡") != std::string::npos || line.find("⎢") != std::string::npos || line.find("⎣") != std::string::npos) {
      b_rows.push_back(line);
    }
  }
  ASSERT_GE(b_rows.size(), 6u);
  for (std::size_t m = 0; m + 2 < b_rows.size(); m += 3) {
    const auto ends = [](const std::string& row) {
      std::vector<std::size_t> out;
      std::size_t column = 0;
      bool in_number = false;
      for (std::size_t i = 0; i < row.size(); ++i) {
        if ((row[i] & 0xC0) == 0x80) continue;
        const bool digit = std::isdigit(static_cast<unsigned char>(row[i])) != 0;
        if (in_number && row[i] == ' ') out.push_back(column);
        if (digit) in_number = true;
        if (row[i] == ' ') in_number = false;
        ++column;
      }
      return out;
    };
    EXPECT_EQ(ends(b_rows[m]), ends(b_rows[m + 1])) << b_rows[m] << "\n" << b_rows[m + 1];
    EXPECT_EQ(ends(b_rows[m]), ends(b_rows[m + 2])) << b_rows[m] << "\n" << b_rows[m + 2];
  }
  EXPECT_EQ(r.out.find("-0.000000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("e+03"), std::string::npos) << "B's entries of 1837 switch to scientific notation";
}

TEST(AnalyzeEdges, TextSaysTheTanHalfRelationIsUndefinedAtPi) {
  const auto r = run_rotviz({"analyze", "--axis", "0,0,1", "--angle", "180", "--point", "1,0,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("undefined at φ = π"), std::string::npos) << r.out;
}

TEST(AnalyzeEdges, TextBIsEq1EvaluatedOnTheGivenMatrix) {
  // A noisy matrix near π: eq. (1) on A itself differs from b̂ — the text prints eq. (1).
  const Eigen::Matrix3d a = Eigen::AngleAxisd(kPi - 1e-3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d noisy = a;
  noisy(0, 1) += 3e-7;
  double rm[9];
  for (int i = 0; i < 9; ++i) rm[i] = noisy(i / 3, i % 3);
  const json j = analyze_json({"--matrix", numbers(rm, 9), "--tolerance", "1e-5"});
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d eq1 = (noisy - i3) * (noisy + i3).inverse();
  EXPECT_TRUE(mat(j["cayley_matrix_eq1"]).isApprox(eq1, 1e-8));
  EXPECT_GT((mat(j["cayley_matrix"]) - eq1).norm(), 1e-3) << "the two differ for this A";
}

// ---- Products with --then --------------------------------------------------------------------

TEST(AnalyzeEdges, ThenIsFirstA1ThenA2) {
  const json j = analyze_json({"--axis", "0,0,1", "--angle", "90", "--then", "--axis", "1,0,0", "--angle", "90"});
  const Eigen::Matrix3d a1 = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d a2 = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(mat(j["matrix"]).isApprox(a2 * a1, 1e-15));
  ASSERT_EQ(j["factors"].size(), 2u);
  EXPECT_TRUE(mat(j["factors"][0]["matrix"]).isApprox(a1, 1e-15));
  EXPECT_TRUE(vec(j["composition"]["gibbs_by_rule"]).isApprox(vec(j["gibbs"]), 1e-15));
  EXPECT_LE(j["checks"]["gibbs_composition_rule"].get<double>(), 1e-15);
  EXPECT_TRUE(vec(j["gibbs"]).isApprox(Eigen::Vector3d(1, -1, 1), 1e-15));  // 120° about (1, −1, 1)/√3
}

TEST(AnalyzeEdges, ThenMixesFormsAndManyFactorsAgainstTheExplicitProduct) {
  std::mt19937_64 rng(1212);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<std::string> args;
    Eigen::Matrix3d product = Eigen::Matrix3d::Identity();
    const int n = 2 + trial % 4;
    for (int k = 0; k < n; ++k) {
      Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
      q.normalize();
      const Eigen::Matrix3d r = q.toRotationMatrix();
      if (k > 0) args.push_back("--then");
      switch ((trial + k) % 4) {
        case 0: {
          const double v[4] = {q.w(), q.x(), q.y(), q.z()};
          args.insert(args.end(), {"--quaternion", numbers(v, 4)});
          break;
        }
        case 1: {
          double m[9];
          for (int i = 0; i < 9; ++i) m[i] = r(i / 3, i % 3);
          args.insert(args.end(), {"--matrix", numbers(m, 9)});
          break;
        }
        case 2: {
          const Eigen::AngleAxisd aa(r);
          const double v[3] = {aa.axis().x(), aa.axis().y(), aa.axis().z()};
          const double angle = aa.angle();
          args.insert(args.end(), {"--axis", numbers(v, 3), "--angle", numbers(&angle, 1) + "rad"});
          break;
        }
        default: {
          const Eigen::AngleAxisd aa(r);
          const Eigen::Vector3d b = std::tan(aa.angle() / 2) * aa.axis();
          args.insert(args.end(), {"--gibbs", numbers(b.data(), 3)});
          break;
        }
      }
      product = r * product;
    }
    const json j = analyze_json(args);
    ASSERT_EQ(j["factors"].size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(mat(j["matrix"]).isApprox(product, 1e-13)) << trial;
    if (!j["gibbs"].is_null() && !j["composition"]["gibbs_by_rule"].is_null()) {
      EXPECT_LE(j["checks"]["gibbs_composition_rule"].get<double>(), 1e-12) << trial;
    }
  }
}

TEST(AnalyzeEdges, GibbsRuleIsUndefinedWhereOneMinusB1DotB2IsZero) {
  // 90° about x twice: b₁ = b₂ = (1, 0, 0), 1 − b₁·b₂ = 0, the product a half turn.
  const json j = analyze_json({"--gibbs", "1,0,0", "--then", "--gibbs", "1,0,0"});
  EXPECT_TRUE(j["composition"]["gibbs_by_rule"].is_null());
  EXPECT_NE(j["composition"]["gibbs_rule_undefined_reason"].get<std::string>().find("1 − b₁·b₂ = 0"), std::string::npos);
  EXPECT_TRUE(j["gibbs"].is_null());
  EXPECT_FALSE(j["checks"].contains("gibbs_composition_rule"));
  // tan(θ) e_x then cot(θ) e_x: b₁·b₂ = 1 in exact arithmetic, but not for these doubles
  // (issue 24): the rule is exact for the doubles as given, so it is a half turn only if
  // t·c is exactly 1 (fma: t·c = p + e exactly), and otherwise a huge b along x.
  const double t = std::tan(0.3), c = 1.0 / std::tan(0.3);
  const json k = analyze_json({"--gibbs", numbers(&t, 1) + ",0,0", "--then", "--gibbs", numbers(&c, 1) + ",0,0"});
  const double p = t * c, e = std::fma(t, c, -p);
  const long double w = (1.0L - p) - e;  // 1 − t·c, exact: 1 − p by Sterbenz, e is tiny
  if (w == 0) {
    EXPECT_TRUE(k["composition"]["gibbs_by_rule"].is_null());
  } else {
    const long double b = (static_cast<long double>(t) + c) / w;
    EXPECT_NEAR(k["composition"]["gibbs_by_rule"][0].get<double>() / b, 1.0, 1e-15);
  }
  EXPECT_NEAR(k["angle_rad"].get<double>(), kPi, 1e-15);
}

TEST(AnalyzeEdges, EulerAsSequenceGivesItsThreeElementaryTurns) {
  const json j = analyze_json({"--euler", "ZYX:30,20,10", "--as-sequence"});
  ASSERT_EQ(j["factors"].size(), 3u);
  // Intrinsic ZYX = R_z(30) R_y(20) R_x(10): R_x(10) acts first.
  EXPECT_NE(j["factors"][0]["given"].get<std::string>().find("R_x(10"), std::string::npos);
  EXPECT_NE(j["factors"][2]["given"].get<std::string>().find("R_z(30"), std::string::npos);
  const json whole = analyze_json({"--euler", "ZYX:30,20,10"});
  EXPECT_TRUE(mat(j["matrix"]).isApprox(mat(whole["matrix"]), 1e-15));
  const auto r = run_rotviz({"analyze", "--axis", "0,0,1", "--angle", "9", "--as-sequence"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--as-sequence needs --euler"), std::string::npos) << r.err;
}

TEST(AnalyzeEdges, ThenErrorsAreOneLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"analyze", "--axis", "0,0,1", "--angle", "9", "--then"},
        std::vector<std::string>{"analyze", "--then", "--axis", "0,0,1", "--angle", "9"},
        std::vector<std::string>{"analyze", "--axis", "0,0,1", "--angle", "9", "--then", "--axis", "1,0,0"},
        std::vector<std::string>{"analyze", "--axis", "0,0,1", "--angle", "9", "--then", "--bogus", "1"}}) {
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 2) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
  const auto help = run_rotviz({"analyze", "--help"});
  EXPECT_NE(help.out.find("A = A₂A₁"), std::string::npos) << help.out;
}

}  // namespace
