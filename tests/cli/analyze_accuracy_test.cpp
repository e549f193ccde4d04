// SPDX-License-Identifier: MIT
// `rotviz analyze`, issue 24: every repro of the issue as a table row, run as a user types it and
// checked against an independent computation in long double (x87, 64-bit significand) or exact
// dyadic arithmetic — full turns, degrees reduced before radians, b near π from the input's
// half-angle, products through a half turn and near 1 − b₁·b₂ = 0, --nearest-rotation's text,
// one-line messages and wording — and the sweeps k·90° ± δ, k·360° ± δ up to k = 10⁶ and b near π
// over random axes, each within the accuracy the output claims.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "tests/cli/run_binary.hpp"

namespace {

using nlohmann::json;
using rotviz::test::run_rotviz;
using ld = long double;

constexpr double kEps = 2.220446049250313e-16;
const ld kPiL = 3.141592653589793238462643383279502884L;

json analyze_json(std::vector<std::string> args) {
  args.insert(args.begin(), {"analyze", "--json"});
  const auto r = run_rotviz(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json::object();
}

std::string analyze_text(std::vector<std::string> args) {
  args.insert(args.begin(), "analyze");
  const auto r = run_rotviz(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

std::string g17(ld x) {
  char b[48];
  std::snprintf(b, sizeof b, "%.17g", static_cast<double>(x));
  return b;
}

/// Relative difference of a JSON 3-vector from a long-double one.
ld relative_error(const json& v, const ld (&ref)[3]) {
  ld diff = 0, norm = 0;
  for (int i = 0; i < 3; ++i) {
    diff += (v.at(i).get<double>() - ref[i]) * (v.at(i).get<double>() - ref[i]);
    norm += ref[i] * ref[i];
  }
  return std::sqrt(diff / norm);
}

bool is_identity(const json& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (m.at(r).at(c).get<double>() != (r == c ? 1.0 : 0.0)) return false;
  return true;
}

// ---- Defect 1: degrees reduced in degrees, exactly, before radians ---------------------------

struct AngleRow {
  const char* angle;
  ld expected_deg;  ///< the reduced angle, exact in long double
};

TEST(AnalyzeAccuracy, DegreesAreReducedBeforeRadians) {
  const AngleRow rows[] = {
      {"360", 0.0L},  {"-720", 0.0L},         {"359.99999999999", -1e-11L}, {"360.00000000001", 1e-11L},
      {"1e6", -80.0L}, {"1000000.5", -79.5L}, {"720.25deg", 0.25L},         {"-359.99999999999°", 1e-11L},
  };
  for (const AngleRow& row : rows) {
    SCOPED_TRACE(row.angle);
    const json a = analyze_json({"--axis", "1,0,0", "--angle", row.angle});
    const ld phi = std::fabs(row.expected_deg) * kPiL / 180.0L;
    if (phi == 0) {
      EXPECT_EQ(a["angle_rad"].get<double>(), 0.0);
      EXPECT_TRUE(a["axis"].is_null());
      EXPECT_TRUE(is_identity(a["matrix"]));
      EXPECT_EQ(a["angle_uncertainty_rad"].get<double>(), 0.0);
      continue;
    }
    const ld got = a["angle_rad"].get<double>();
    EXPECT_LE(std::fabs(got - phi) / phi, 4 * kEps) << "φ = " << g17(got) << ", want " << g17(phi);
    EXPECT_LE(std::fabs(got - phi), a["angle_uncertainty_rad"].get<double>());  // within its claim
  }
  // The notes' own turns are exact: I, and the half turn 2ωωᵀ − I.
  EXPECT_TRUE(is_identity(analyze_json({"--euler", "ZYX:360,0,0"})["matrix"]));
  EXPECT_TRUE(is_identity(analyze_json({"--euler", "ZYX:180,180,180"})["matrix"]));
  const json half = analyze_json({"--axis", "0,0,1", "--angle", "180"});
  EXPECT_EQ(half["matrix"], json::parse("[[-1.0,0.0,0.0],[0.0,-1.0,0.0],[0.0,0.0,1.0]]"));
  EXPECT_TRUE(half["axis_sign_ambiguous"].get<bool>());
}

TEST(AnalyzeAccuracy, SweepOfQuarterAndFullTurnsPlusDelta) {
  const long long ks[] = {1, 2, 3, 5, 7, 1000, 12345, 999999, 1000000};
  const int deltas[] = {0, 3, 9, 11, 14};  // δ = 10^-m (0: none)
  for (const long long base : {90LL, 360LL}) {
    for (const long long k : ks) {
      for (const int m : deltas) {
        for (const int sign : {+1, -1}) {
          if (m == 0 && sign < 0) continue;
          // k·base ± 10^-m as a decimal, built digit by digit.
          const long long whole = k * base - (sign < 0 ? 1 : 0);
          std::string text = std::to_string(whole);
          if (m > 0) text += "." + (sign > 0 ? std::string(m - 1, '0') + "1" : std::string(m, '9'));
          SCOPED_TRACE(text);
          ld reduced = static_cast<ld>((k * base) % 360) + (m ? sign * std::pow(10.0L, -m) : 0.0L);
          if (reduced > 180) reduced -= 360;
          const ld phi = std::fabs(reduced) * kPiL / 180.0L;
          const json a = analyze_json({"--axis", "0,0,1", "--angle", text, "--json"});
          const ld got = a["angle_rad"].get<double>();
          EXPECT_LE(std::fabs(got - phi), std::max<ld>(4 * kEps * phi, a["angle_uncertainty_rad"].get<double>()))
              << g17(got) << " vs " << g17(phi);
          if (m == 0) {  // an exact multiple of 90°: exact entries
            for (const auto& row : a["matrix"])
              for (const auto& x : row) EXPECT_TRUE(x == 0.0 || x == 1.0 || x == -1.0) << x;
          }
        }
      }
    }
  }
}

// ---- Defect 2: b and q near π from the input's half-angle --------------------------------------

TEST(AnalyzeAccuracy, GibbsNearPiOverRandomAxesWithinTheClaim) {
  std::mt19937_64 rng(2424);
  std::normal_distribution<double> normal;
  for (int n = 0; n < 12; ++n) {
    const double axis[3] = {normal(rng), normal(rng), normal(rng)};
    const double delta = std::pow(10.0, -6.0 - n % 8);  // π − φ from 1e-6 to 1e-13
    const double phi = static_cast<double>(kPiL - delta);
    const ld norm = std::sqrt(static_cast<ld>(axis[0]) * axis[0] + static_cast<ld>(axis[1]) * axis[1] +
                              static_cast<ld>(axis[2]) * axis[2]);
    const ld t = std::tan(static_cast<ld>(phi) / 2);  // the given double φ, in long double
    const ld b[3] = {t * axis[0] / norm, t * axis[1] / norm, t * axis[2] / norm};
    const std::string axis_text = g17(axis[0]) + "," + g17(axis[1]) + "," + g17(axis[2]);
    SCOPED_TRACE(axis_text + " φ = π − " + g17(delta));
    const json a = analyze_json({"--axis", axis_text, "--angle", g17(phi) + "rad"});
    EXPECT_EQ(a["half_angle_source"], "input");
    const double claimed = a["gibbs_relative_accuracy"].get<double>();
    EXPECT_LE(claimed, 1e-15);
    EXPECT_LE(relative_error(a["gibbs"], b), claimed);
    // The same rotation as a matrix: A's entries know b only to ~ε/(π − φ), and it says so.
    std::string m;
    for (const auto& row : a["matrix"])
      for (const auto& x : row) m += (m.empty() ? "" : ",") + g17(x.get<double>());
    const json from_matrix = analyze_json({"--matrix", m});
    EXPECT_EQ(from_matrix["half_angle_source"], "matrix");
    if (from_matrix["gibbs"].is_null()) continue;  // within A's rounding of a half turn
    const double matrix_claim = from_matrix["gibbs_relative_accuracy"].get<double>();
    EXPECT_GE(matrix_claim, 0.5 * kEps / delta);
    EXPECT_LE(relative_error(from_matrix["gibbs"], b), matrix_claim);
  }
}

TEST(AnalyzeAccuracy, GibbsInputNearPiIsItself) {
  const char* given = "2.6726124191242438e13,5.345224838248488e13,8.017837257372731e13";
  const ld b[3] = {2.6726124191242438e13L, 5.345224838248488e13L, 8.017837257372731e13L};
  const json a = analyze_json({"--gibbs", given});
  EXPECT_LE(relative_error(a["gibbs"], b), a["gibbs_relative_accuracy"].get<double>());
  EXPECT_LE(a["gibbs_relative_accuracy"].get<double>(), 1e-15);
}

// ---- Defects 3, 4: products through and near a half turn ---------------------------------------

TEST(AnalyzeAccuracy, ThreeQuarterTurnsPassAHalfTurn) {
  const json a = analyze_json({"--axis", "1,0,0", "--angle", "90", "--then", "--axis", "1,0,0", "--angle", "90",
                               "--then", "--axis", "1,0,0", "--angle", "90"});
  const json& c = a["composition"];
  EXPECT_EQ(c["half_turn_steps"], json::array({2}));  // A₂A₁ is the half turn, not the product
  EXPECT_TRUE(c["gibbs_rule_undefined_reason"].is_null());
  EXPECT_EQ(c["gibbs_by_rule"], json::parse("[-1.0, 0.0, 0.0]"));  // 270° about x = −90°: b = −x
  EXPECT_EQ(a["gibbs"], json::parse("[-1.0, 0.0, 0.0]"));
  const std::string text = analyze_text({"--axis", "1,0,0", "--angle", "90", "--then", "--axis", "1,0,0", "--angle",
                                         "90", "--then", "--axis", "1,0,0", "--angle", "90"});
  EXPECT_NE(text.find("A₂ ⋯ A₁ is a half turn"), std::string::npos) << text;
}

struct RuleRow {
  const char* b1;
  const char* b2;
  ld b1x, b2x;  ///< both along x: b = (b₁ + b₂)/(1 − b₁b₂), exact in long double for these doubles
};

TEST(AnalyzeAccuracy, RuleNearOneMinusB1DotB2IsExactAndTrusted) {
  const RuleRow rows[] = {
      {"1,0,0", "0.99999999999999,0,0", 1.0L, static_cast<ld>(0.99999999999999)},
      {"10,0,0", "0.0999999999999997,0,0", 10.0L, static_cast<ld>(0.0999999999999997)},
  };
  for (const RuleRow& row : rows) {
    SCOPED_TRACE(row.b2);
    const json a = analyze_json({"--gibbs", row.b1, "--then", "--gibbs", row.b2});
    const json& c = a["composition"];
    const ld exact[3] = {(row.b1x + row.b2x) / (1.0L - row.b1x * row.b2x), 0.0L, 0.0L};
    ASSERT_FALSE(c["gibbs_by_rule"].is_null());
    EXPECT_LE(relative_error(c["gibbs_by_rule"], exact), c["relative_accuracy"].get<double>());
    EXPECT_LE(c["relative_accuracy"].get<double>(), 1e-15);  // the factors are exact: nothing to amplify
    EXPECT_GT(c["condition_number"].get<double>(), 1e13);
    EXPECT_EQ(c["trusted"], "rule");
    ASSERT_FALSE(a["gibbs"].is_null());  // A's own b is the trusted one, not "φ = π"
    EXPECT_LE(relative_error(a["gibbs"], exact), 1e-15);
  }
}

// ---- Defect 5: --nearest-rotation in the text ---------------------------------------------------

TEST(AnalyzeAccuracy, NearestRotationShowsItsWork) {
  const std::string t = analyze_text({"--matrix", "1.01,0,0; 0,0.99,0; 0,0,1", "--nearest-rotation"});
  EXPECT_NE(t.find("given ="), std::string::npos) << t;
  EXPECT_NE(t.find("‖given − A‖_F = 0.014142"), std::string::npos) << t;
  EXPECT_NE(t.find("σ = (1.010000, 1.000000, 0.990000)"), std::string::npos) << t;
  EXPECT_EQ(t.find("warning"), std::string::npos) << t;
  // Near diag(1, 1, −1), where σ₂ = σ₃ and det < 0: the rotation is known only to ε/(σ₂ − σ₃).
  const std::string near = analyze_text({"--matrix", "1,0,0; 0,1,0; 0,0,-0.99999999999", "--nearest-rotation"});
  EXPECT_NE(near.find("warning: near non-unique"), std::string::npos) << near;
  const json j = analyze_json({"--matrix", "1,0,0; 0,1,0; 0,0,-0.99999999999", "--nearest-rotation"});
  EXPECT_NEAR(j["nearest_rotation"]["accuracy"].get<double>(), kEps / 1e-11, 1e-6);
  EXPECT_TRUE(j["nearest_rotation"]["sign_flipped"].get<bool>());
}

// ---- Defect 6: one-line messages that name the factor -------------------------------------------

TEST(AnalyzeAccuracy, MessagesNameTheFactor) {
  struct Row {
    std::vector<std::string> args;
    const char* message;
  } rows[] = {
      {{"--axis", "1,0,0", "--angle", "3", "--then", "--axis", "1,0,0", "--angle", "3", "--tolerance", "1e-3"},
       "rotviz: error: --then (factor 2): --tolerance belongs to the whole product; give it before the first --then\n"},
      {{"--axis", "1,0,0", "--angle", "3", "--then", "--gibbs", "1,0,0", "--nearest-rotation"},
       "rotviz: error: --then (factor 2): --nearest-rotation belongs to the whole product; give it before the first --then\n"},
      {{"--axis", "1,0,0", "--angle", "3", "--then", "--axis", "1,0,0", "--angle", "3", "--angle", "4"},
       "rotviz: error: --then (factor 2): --angle given more than once; give it once\n"},
      {{"--axis", "1,0,0", "--axis", "0,1,0", "--angle", "3"}, "rotviz: error: --axis: given 2 times; give it once\n"},
      {{"--axis", "1,0,0", "--axis", "0,1,0", "--angle", "3", "--then", "--gibbs", "1,0,0"},
       "rotviz: error: --axis: given 2 times; give it once (in factor 1, before the first --then)\n"},
  };
  for (const Row& row : rows) {
    std::vector<std::string> args = row.args;
    args.insert(args.begin(), "analyze");
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, row.message);
    EXPECT_TRUE(r.out.empty());
  }
}

// ---- Defect 7: wording ------------------------------------------------------------------------

TEST(AnalyzeAccuracy, Wording) {
  // A rotoreflection has an invariant plane D; its projections are shown.
  const std::string roto = analyze_text({"--matrix", "0,-1,0;1,0,0;0,0,-1", "--point", "1,2,3"});
  EXPECT_EQ(roto.find("no invariant plane"), std::string::npos) << roto;
  EXPECT_NE(roto.find("v₀* = (1.000000, 2.000000, 0.000000)"), std::string::npos) << roto;
  const json rj = analyze_json({"--matrix", "0,-1,0;1,0,0;0,0,-1", "--point", "1,2,3"});
  EXPECT_FALSE(rj["point"]["v0_proj"].is_null());
  // Eigenvalues of det −1 matrices: −1 first for every kind.
  for (const char* m : {"0,-1,0;1,0,0;0,0,-1", "1,0,0;0,1,0;0,0,-1", "-1,0,0;0,-1,0;0,0,-1"}) {
    const json e = analyze_json({"--matrix", m})["eigenvalues"];
    EXPECT_EQ(e[0]["re"].get<double>(), -1.0) << m;
    EXPECT_EQ(e[0]["im"].get<double>(), 0.0) << m;
    EXPECT_GE(e[1]["im"].get<double>(), 0.0) << m;
  }
  // φ = 0 has no ω.
  const std::string zero = analyze_text({"--axis", "0,0,1", "--angle", "0"});
  EXPECT_EQ(zero.find("(c₂ × c₃ = ω)"), std::string::npos) << zero;
  EXPECT_NE(analyze_text({"--axis", "0,0,1", "--angle", "30"}).find("(c₂ × c₃ = ω)"), std::string::npos);
  // No −0 in the JSON.
  const auto raw = run_rotviz({"analyze", "--json", "--axis", "0,0,-1", "--angle", "90", "--point", "-0,0,0"});
  EXPECT_EQ(raw.out.find("-0.0"), std::string::npos) << raw.out;
  // An overflow says null in both.
  const std::vector<std::string> huge = {"--matrix", "1e200,0,0;0,1e200,0;0,0,1e200"};
  EXPECT_TRUE(analyze_json(huge)["determinant"].is_null());
  EXPECT_NE(analyze_text(huge).find("det A = null"), std::string::npos);
  // The composition lines in the output's 6 decimals.
  const std::string product = analyze_text({"--axis", "0,0,1", "--angle", "30", "--then", "--axis", "1,0,0", "--angle", "45"});
  EXPECT_NE(product.find("φ = 30.000000° about ω = (0.000000, 0.000000, 1.000000)"), std::string::npos) << product;
}

}  // namespace
