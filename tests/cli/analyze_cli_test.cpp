// SPDX-License-Identifier: MIT
// `rotviz analyze` as a user runs it: JSON keys and values against Eigen as an independent
// reference, every input form, and every class of bad input (exit code 2, a one-line message).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "tests/cli/run_binary.hpp"

namespace {

using nlohmann::json;
using rotviz::test::run_rotviz;

json analyze_json(const std::vector<std::string>& args) {
  std::vector<std::string> full{"analyze", "--json"};
  full.insert(full.end(), args.begin(), args.end());
  const auto r = run_rotviz(full);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return json::parse(r.out);
}

std::string matrix_flag(const Eigen::Matrix3d& m) {
  std::string text;
  char buffer[40];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      std::snprintf(buffer, sizeof buffer, "%.17g", m(r, c));
      if (!text.empty()) text += ',';
      text += buffer;
    }
  return text;
}

Eigen::Matrix3d matrix_of(const json& j) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j.at(r).at(c).get<double>();
  return m;
}

Eigen::Vector3d vector_of(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

TEST(AnalyzeCli, DefaultHasEveryDocumentedKey) {
  const json j = analyze_json({});
  for (const char* key : {"matrix", "determinant", "orthogonality_residual", "classification", "angle_rad", "angle_deg",
                          "axis", "axis_sign_ambiguous", "gibbs", "gibbs_undefined_reason", "cayley_matrix",
                          "eigenvalues", "c2", "c3", "quaternion", "point", "checks"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"v0", "v1", "d_plus", "d_minus", "v0_proj", "v1_proj"}) EXPECT_TRUE(j["point"].contains(key)) << key;
  // The reference rotation of REFERENCE.md: 100° about (0.3, 0.5, 0.81)/|…|, v₀ = (1, 0.6, 0.3).
  EXPECT_EQ(j["classification"], "rotation");
  EXPECT_NEAR(j["angle_deg"].get<double>(), 100.0, 1e-12);
  EXPECT_TRUE(vector_of(j["axis"]).isApprox(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 1e-12));
  EXPECT_TRUE(vector_of(j["point"]["v1"]).isApprox(Eigen::Vector3d(-0.207, 1.103, 0.437), 2e-3));
  EXPECT_EQ(j["eigenvalues"].size(), 3u);
  EXPECT_NEAR(j["eigenvalues"][0]["re"].get<double>(), 1.0, 1e-15);
  EXPECT_GT(j["eigenvalues"][1]["im"].get<double>(), 0.0);  // order 1, e^{+jφ}, e^{−jφ}
  ASSERT_FALSE(j["checks"].empty());
  for (const auto& [name, residual] : j["checks"].items()) EXPECT_LT(residual.get<double>(), 1e-12) << name;
}

// Random rotations made with Eigen's own quaternion → matrix route; rotviz's answers are
// compared with Eigen's AngleAxis and the quaternion they came from.
TEST(AnalyzeCli, RandomRotationsAgreeWithEigen) {
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    if (q.w() < 0) q.coeffs() *= -1.0;
    const Eigen::Matrix3d a = q.toRotationMatrix();
    const json j = analyze_json({"--matrix", matrix_flag(a)});
    const Eigen::AngleAxisd reference(a);
    ASSERT_EQ(j["classification"], "rotation");
    EXPECT_NEAR(j["angle_rad"].get<double>(), reference.angle(), 1e-9);
    EXPECT_TRUE(vector_of(j["axis"]).isApprox(reference.axis(), 1e-9));
    EXPECT_TRUE(vector_of(j["gibbs"]).isApprox(std::tan(reference.angle() / 2) * reference.axis(), 1e-9));
    EXPECT_NEAR(j["quaternion"]["w"].get<double>(), q.w(), 1e-12);
    EXPECT_NEAR(j["quaternion"]["x"].get<double>(), q.x(), 1e-12);
    EXPECT_NEAR(j["quaternion"]["y"].get<double>(), q.y(), 1e-12);
    EXPECT_NEAR(j["quaternion"]["z"].get<double>(), q.z(), 1e-12);
    // B from the JSON must satisfy Cayley's eq. (4) with the given A.
    const Eigen::Matrix3d b = matrix_of(j["cayley_matrix"]);
    const Eigen::Matrix3d i = Eigen::Matrix3d::Identity();
    EXPECT_TRUE(((i - b).inverse() * (i + b)).isApprox(a, 1e-9));
  }
}

TEST(AnalyzeCli, EveryInputFormGivesTheSameRotation) {
  // 90° about z in each of the forms a lecturer meets.
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double h = std::sqrt(0.5);
  const std::vector<std::vector<std::string>> forms{
      {"--matrix", "0,-1,0; 1,0,0; 0,0,1"},
      {"--axis", "0,0,2", "--angle", "90"},
      {"--axis", "0,0,1", "--angle", "90deg"},
      {"--axis", "0,0,1", "--angle", "1.5707963267948966rad"},
      {"--gibbs", "0,0,1"},
      {"--quaternion", std::to_string(h) + ",0,0," + std::to_string(h)},
      {"--rotvec", "0,0,90"},
      {"--rotvec", "0,0,1.5707963267948966rad"},
      {"--euler", "ZYX:90,0,0"},
      {"--euler", "xyz:0,0,90"},
  };
  for (const auto& form : forms) {
    const json j = analyze_json(form);
    EXPECT_TRUE(matrix_of(j["matrix"]).isApprox(expected, 1e-6)) << form[0] << " " << form[1];
  }
}

TEST(AnalyzeCli, IntrinsicEulerIsTheProductInOrder) {
  using Eigen::AngleAxisd;
  const double d = std::numbers::pi / 180;
  const Eigen::Matrix3d expected = (AngleAxisd(30 * d, Eigen::Vector3d::UnitZ()) * AngleAxisd(20 * d, Eigen::Vector3d::UnitY()) *
                                    AngleAxisd(10 * d, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(matrix_of(analyze_json({"--euler", "ZYX:30,20,10"})["matrix"]).isApprox(expected, 1e-12));
  // Extrinsic xyz (lower case) with the angles reversed is the same rotation.
  EXPECT_TRUE(matrix_of(analyze_json({"--euler", "xyz:10,20,30"})["matrix"]).isApprox(expected, 1e-12));
}

TEST(AnalyzeCli, IdentityHasNoAxis) {
  const json j = analyze_json({"--matrix", "1,0,0,0,1,0,0,0,1"});
  ASSERT_EQ(j["classification"], "rotation");
  EXPECT_EQ(j["angle_rad"].get<double>(), 0.0);
  EXPECT_TRUE(j["axis"].is_null());
  EXPECT_TRUE(vector_of(j["gibbs"]).isZero());
}

TEST(AnalyzeCli, HalfTurnHasNoGibbsVectorAndAnAmbiguousAxis) {
  const json j = analyze_json({"--axis", "1,1,0", "--angle", "180", "--point", "1,0,0"});
  ASSERT_EQ(j["classification"], "rotation");
  EXPECT_TRUE(j["axis_sign_ambiguous"].get<bool>());
  EXPECT_TRUE(j["gibbs"].is_null());
  EXPECT_TRUE(j["cayley_matrix"].is_null());
  EXPECT_TRUE(j["gibbs_undefined_reason"].is_string());
  EXPECT_NEAR(j["angle_deg"].get<double>(), 180.0, 1e-9);
  EXPECT_TRUE(vector_of(j["axis"]).isApprox(Eigen::Vector3d(1, 1, 0).normalized(), 1e-12));  // canonical sign
}

TEST(AnalyzeCli, ReflectionIsReportedNotRejected) {
  const json j = analyze_json({"--matrix", "1,0,0,0,1,0,0,0,-1"});
  EXPECT_EQ(j["classification"], "reflection");
  EXPECT_NEAR(j["determinant"].get<double>(), -1.0, 1e-15);
  for (const char* key : {"angle_rad", "axis", "gibbs", "cayley_matrix", "c2", "c3", "quaternion"})
    EXPECT_TRUE(j[key].is_null()) << key;
  EXPECT_EQ(j["eigenvalues"].size(), 3u);  // every matrix has them (issue 12)
  EXPECT_EQ(j["improper"]["kind"], "plane_reflection");
  EXPECT_TRUE(j["not_rotation_reason"].is_string());
}

TEST(AnalyzeCli, NonOrthogonalIsReportedAndNearestRotationOnlyWhenAsked) {
  const std::string noisy = "1.001,0,0,0,1,0,0,0,1";
  EXPECT_EQ(analyze_json({"--matrix", noisy})["classification"], "not_orthogonal");
  const json fixed = analyze_json({"--matrix", noisy, "--nearest-rotation"});
  EXPECT_EQ(fixed["classification"], "rotation");
  EXPECT_TRUE(matrix_of(fixed["matrix"]).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(fixed["nearest_rotation_of"][0][0].get<double>(), 1.001, 1e-15);
  EXPECT_EQ(analyze_json({"--matrix", noisy, "--tolerance", "0.01"})["classification"], "rotation");
}

TEST(AnalyzeCli, TextOutputIsReadable) {
  const auto r = run_rotviz({"analyze"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"φ = 100.000000°", "ω = (0.300", "B = (A − I)(A + I)⁻¹", "d⁺ = v₁ + v₀", "λ₂ = e^{+jφ}", "⎡"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(AnalyzeCli, HelpAndVersion) {
  const auto help = run_rotviz({"analyze", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--quaternion"), std::string::npos);
  const auto version = run_rotviz({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("rotviz ", 0), 0u) << version.out;
}

struct BadInput {
  std::vector<std::string> args;
  std::string message;  ///< must appear in the one-line error
};

TEST(AnalyzeCli, BadInputIsAOneLineErrorWithExitCode2) {
  const std::vector<BadInput> cases{
      {{"--matrix", "1,2,3"}, "--matrix: expected 9 numbers, got 3"},
      {{"--matrix", "1,0,0,0,1,0,0,0,x"}, "--matrix: \"x\" is not a number"},
      {{"--matrix", "1,0,0,0,1,0,0,0,nan"}, "--matrix: \"nan\" is not finite"},
      {{"--matrix", "1,0,0,0,1,0,0,0,inf"}, "--matrix: \"inf\" is not finite"},
      {{"--matrix", "1,0,0,0,1,0,0,0,1e999"}, "--matrix: \"1e999\" is out of range"},
      {{"--matrix", "1,,0,0,1,0,0,0,1"}, "--matrix: empty value"},
      {{"--axis", "0,0,0", "--angle", "30"}, "--axis: axis is the zero vector"},
      {{"--axis", "0,0,1"}, "--axis: needs --angle"},
      {{"--angle", "30"}, "--angle: needs --axis"},
      {{"--axis", "0,0,1", "--angle", "30grad"}, "--angle: unknown angle unit \"grad\""},
      {{"--quaternion", "0,0,0,0"}, "--quaternion: quaternion is zero"},
      {{"--quaternion", "1,0,0"}, "--quaternion: expected 4 numbers, got 3"},
      {{"--euler", "XXY:1,2,3"}, "--euler: unknown Euler order \"XXY\""},
      {{"--euler", "ABC:1,2,3"}, "--euler: unknown Euler order \"ABC\""},
      {{"--euler", "30,20,10"}, "--euler: expected ORDER:a,b,c"},
      {{"--rotvec", "1,2,3furlong"}, "--rotvec: unknown angle unit \"furlong\""},
      {{"--gibbs", "1,2"}, "--gibbs: expected 3 numbers, got 2"},
      {{"--gibbs", "0,0,1", "--rotvec", "0,0,1"}, "give only one"},
      {{"--point", "1,2"}, "--point: expected 3 numbers, got 2"},
      {{"--tolerance", "-1"}, "--tolerance: must be in (0, 1)"},
      {{"--bogus"}, "--bogus"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"analyze"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
    EXPECT_EQ(r.err.rfind("rotviz: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
}

TEST(AnalyzeCli, NoSubcommandIsAUsageError) {
  const auto r = run_rotviz({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("rotviz: error: ", 0), 0u) << r.err;
}

}  // namespace
