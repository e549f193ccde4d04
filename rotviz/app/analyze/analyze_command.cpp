// SPDX-License-Identifier: MIT
// `rotviz analyze`: every quantity of the notes for one rotation, or for a product of rotations
// given one after the other with --then, as text or JSON.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string_view>
#include <vector>

#include "rotviz/app/analyze/analysis_json.hpp"
#include "rotviz/app/analyze/analysis_text.hpp"
#include "rotviz/app/analyze/analyze_command.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/scene/default_scene.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/app/flags/rotation_flags.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/composition.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/invalid_input.hpp"
#include "rotviz/core/scaled_norm.hpp"
#include "rotviz/core/so3.hpp"

namespace rotviz::app {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kSequenceHelp =
    "A product of rotations: FORM [--then FORM]…, e.g. --axis 0,0,1 --angle 90 --then --axis 1,0,0 --angle 90, "
    "means first A₁, then A₂: A = A₂A₁ (A_n ⋯ A₂A₁ for n factors; forms may be mixed). "
    "--euler ORDER:a,b,c --as-sequence gives its three elementary rotations as factors.";

/// The flags one factor may carry (the first factor is the command's own flags).
struct FactorFlags {
  RotationFlags rotation;
  bool as_sequence = false;
};


/// The words after each `--then` of `rotviz analyze …`, set by split_analyze_sequence.
std::vector<std::vector<std::string>>& then_segments() {
  static std::vector<std::vector<std::string>> segments;
  return segments;
}

/// One factor of the product: what the user gave and its matrix.
struct Factor {
  std::string given;
  Eigen::Matrix3d matrix;
};

/// n as Unicode subscript digits: 12 → ₁₂.
std::string subscript(std::size_t n) {
  static const char* const kDigits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  const std::string decimal = std::to_string(n);
  std::string out;
  for (const char c : decimal) out += kDigits[c - '0'];
  return out;
}

std::string given_text(const RotationFlags& f) {
  std::string s;
  const auto add = [&s](const char* flag, const std::optional<std::string>& v) {
    if (v) s += (s.empty() ? "" : " ") + std::string(flag) + " " + *v;
  };
  add("--matrix", f.matrix);
  add("--axis", f.axis);
  add("--angle", f.angle);
  add("--gibbs", f.gibbs);
  add("--quaternion", f.quaternion);
  add("--rotvec", f.rotvec);
  add("--euler", f.euler);
  return s;
}

/// The factors one FORM stands for: itself, or an Euler triple's three turns (--as-sequence).
void append_factors(const FactorFlags& f, const std::string& where, std::vector<Factor>& out) {
  const auto spec = rotation_spec_from_flags(f.rotation);
  if (!spec) throw UsageError(where + ": no rotation given (one of --matrix, --axis/--angle, --gibbs, …)");
  if (f.as_sequence) {
    const auto* euler = std::get_if<core::EulerSpec>(&*spec);
    if (!euler) throw UsageError(where + ": --as-sequence needs --euler (its three elementary rotations)");
    const core::EulerOrderParse parsed = core::parse_euler_order(euler->order);
    if (!parsed.order) throw UsageError("--euler: " + parsed.reason);
    rotation_matrix_from_flags(f.rotation);  // the same validation as a single factor
    static const char* const kAxis[] = {"x", "y", "z"};
    for (const core::ElementaryTurn& t : core::euler_turns_in_order(*parsed.order, euler->angles_rad)) {
      char text[96];
      std::snprintf(text, sizeof text, "R_%s(%.9g°) of --euler %s", kAxis[t.axis], t.angle_rad * 180.0 / std::numbers::pi,
                    f.rotation.euler->c_str());
      out.push_back({text, core::elementary_rotation(t.axis, t.angle_rad)});
    }
    return;
  }
  out.push_back({given_text(f.rotation), *rotation_matrix_from_flags(f.rotation)});
}

/// Parses the words after one --then: a rotation form, and the command-wide --point / --json.
FactorFlags parse_then_segment(const std::vector<std::string>& words, std::size_t index, AnalyzeOptions& o) {
  CLI::App app{"a factor after --then"};
  app.name("analyze … --then");
  FactorFlags f;
  add_rotation_flags(app, f.rotation);
  app.add_flag("--as-sequence", f.as_sequence);
  std::optional<std::string> point;
  bool json = false;
  app.add_option("--point", point);
  app.add_flag("--json", json);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 takes them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError("--then (factor " + std::to_string(index) + "): " + e.what());
  }
  if (point) {
    if (o.point) throw UsageError("--point: given twice (it belongs to the whole product)");
    o.point = point;
  }
  o.json = o.json || json;
  return f;
}

json factor_json(const Factor& f, const core::RotationAnalysis& r, std::size_t index) {
  json j;
  j["index"] = index;
  j["given"] = f.given;
  j["matrix"] = matrix_to_json(f.matrix);
  j["classification"] = core::to_string(r.classification);
  const json full = analysis_to_json(r);
  for (const char* key : {"angle_rad", "angle_deg", "axis", "axis_sign_ambiguous", "gibbs", "gibbs_undefined_reason"}) {
    j[key] = full[key];
  }
  return j;
}

std::string factor_text(const Factor& f, const core::RotationAnalysis& r, std::size_t index) {
  char line[512];
  if (!r.angle_rad) {
    std::snprintf(line, sizeof line, "  A%s (acts %s): %s — %s\n", subscript(index).c_str(), index == 1 ? "first" : "next",
                  f.given.c_str(), core::to_string(r.classification));
    return line;
  }
  const Eigen::Vector3d w = r.axis.value_or(Eigen::Vector3d::Zero());
  std::snprintf(line, sizeof line, "  A%s (acts %s): %s — φ = %.9g° about ω = (%.6f, %.6f, %.6f)\n",
                subscript(index).c_str(), index == 1 ? "first" : "next", f.given.c_str(), *r.angle_rad * 180.0 / std::numbers::pi, w.x() + 0.0,
                w.y() + 0.0, w.z() + 0.0);
  return line;
}

/// Everything `rotviz analyze` reports: the analysis of A (the product of the factors), each
/// factor's own, and the Gibbs vector by the composition rule.
struct AnalyzeResult {
  core::RotationAnalysis analysis;
  Eigen::Matrix3d given;  ///< A before --nearest-rotation
  std::vector<Factor> factors;
  std::vector<core::RotationAnalysis> factor_analyses;
  core::GibbsComposition rule;
  std::optional<double> rule_residual;
  bool sequence = false;
};

AnalyzeResult analyze_options(AnalyzeOptions& o) {
  std::vector<Factor> factors;
  const bool first_given = rotation_spec_from_flags(o.rotation).has_value() || o.as_sequence;
  if (first_given) append_factors(FactorFlags{o.rotation, o.as_sequence}, "analyze", factors);
  if (!then_segments().empty() && !first_given) {
    throw UsageError("--then: needs a rotation before it (FORM --then FORM …)");
  }
  for (std::size_t k = 0; k < then_segments().size(); ++k) {
    const FactorFlags f = parse_then_segment(then_segments()[k], k + 2, o);
    append_factors(f, "--then (factor " + std::to_string(factors.size() + 1) + ")", factors);
  }
  const bool sequence = factors.size() > 1 || o.as_sequence;

  std::vector<Eigen::Matrix3d> matrices;
  for (const Factor& f : factors) matrices.push_back(f.matrix);
  const Eigen::Matrix3d given = factors.empty() ? default_rotation() : core::compose_matrices(matrices);
  Eigen::Matrix3d a = given;
  std::optional<Eigen::Vector3d> point;
  if (o.point) {
    const auto p = parse_numbers(*o.point, 3, "--point");
    limits::check_point_coordinates(p, "--point");  // |v₀|² must stay far from overflow
    point = Eigen::Vector3d(p[0], p[1], p[2]);
  } else if (factors.empty()) {
    point = default_point();  // the built-in default is the whole reference figure
  }
  core::OrthogonalityTolerance tolerance;
  if (o.tolerance) {
    const double t = parse_number(*o.tolerance, "--tolerance");
    if (!(t > 0.0 && t < 1.0)) throw UsageError("--tolerance: must be in (0, 1), got " + *o.tolerance);
    tolerance.frobenius = tolerance.determinant = t;
  }
  if (o.nearest_rotation) a = nearest_rotation_for_flag(a);

  const auto analysis = core::analyze(a, point, tolerance);
  // Each factor in brief, and the Gibbs vector by the composition rule checked against A's own.
  std::vector<core::RotationAnalysis> factor_analyses;
  std::vector<std::optional<Eigen::Vector3d>> factor_gibbs;
  for (const Factor& f : factors) {
    factor_analyses.push_back(core::analyze(f.matrix, std::nullopt, tolerance));
    factor_gibbs.push_back(factor_analyses.back().gibbs);
  }
  const core::GibbsComposition rule = core::compose_gibbs(factor_gibbs);
  std::optional<double> rule_residual;
  if (sequence && rule.gibbs && analysis.gibbs && !o.nearest_rotation) {
    // Relative: near a half turn both are huge and carry 1/(π − φ) times the rounding.
    rule_residual = (*rule.gibbs - *analysis.gibbs).norm() / std::max(1.0, core::scaled_norm(*analysis.gibbs));
  }

  return {analysis, given, factors, factor_analyses, rule, rule_residual, sequence};
}

json result_json(const AnalyzeResult& r, bool nearest_rotation) {
  auto out = analysis_to_json(r.analysis);
  if (nearest_rotation) out["nearest_rotation_of"] = matrix_to_json(r.given);
  if (r.sequence) {
    json list = json::array();
    for (std::size_t k = 0; k < r.factors.size(); ++k) list.push_back(factor_json(r.factors[k], r.factor_analyses[k], k + 1));
    out["factors"] = list;
    out["composition"] = {
        {"order", "A = A_n ⋯ A_2 A_1: factor 1 acts first"},
        {"gibbs_by_rule", r.rule.gibbs ? json::array({r.rule.gibbs->x(), r.rule.gibbs->y(), r.rule.gibbs->z()}) : json(nullptr)},
        {"gibbs_rule", "b = (b1 + b2 + b2 × b1) / (1 − b1·b2) for A = A2 A1"},
        {"gibbs_rule_undefined_reason", r.rule.undefined_reason ? json(r.rule.undefined_reason) : json(nullptr)}};
    if (r.rule_residual) out["checks"]["gibbs_composition_rule"] = *r.rule_residual;
  }
  return out;
}

std::string result_text(const AnalyzeResult& r) {
  std::string text;
  if (r.sequence) {
    text += "Composition: A = A" + subscript(r.factors.size()) + (r.factors.size() > 2 ? " ⋯ A₂A₁" : "A₁") +
            " (first A₁, then A₂, …)\n";
    for (std::size_t k = 0; k < r.factors.size(); ++k) text += factor_text(r.factors[k], r.factor_analyses[k], k + 1);
    if (r.rule.gibbs) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "  b by the composition rule (b₁ + b₂ + b₂ × b₁)/(1 − b₁·b₂) = (%.9g, %.9g, %.9g)\n",
                    r.rule.gibbs->x() + 0.0, r.rule.gibbs->y() + 0.0, r.rule.gibbs->z() + 0.0);
      text += line;
      if (r.rule_residual) {
        std::snprintf(line, sizeof line, "  … against b of the product: %.2e relative\n", *r.rule_residual);
        text += line;
      }
    } else {
      text += "  b by the composition rule: undefined: " + std::string(r.rule.undefined_reason) + "\n";
    }
    text += "\n";
  }
  return text + analysis_to_text(r.analysis);
}

int run_analyze(AnalyzeOptions o) {
  const AnalyzeResult r = analyze_options(o);  // may set o.json from a --then segment
  if (o.json) {
    std::printf("%s\n", result_json(r, o.nearest_rotation).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::printf("%s", result_text(r).c_str());
  }
  return kExitOk;
}

}  // namespace

nlohmann::ordered_json analysis_json_for(const AnalyzeOptions& options) {
  AnalyzeOptions o = options;
  return result_json(analyze_options(o), o.nearest_rotation);
}

int split_analyze_sequence(int argc, char** argv) {
  then_segments().clear();  // one command line per process, but a fuzzer calls this again and again
  if (argc < 2 || std::string_view(argv[1]) != "analyze") return argc;
  int first_then = argc;
  for (int i = 2; i < argc; ++i) {
    if (std::string_view(argv[i]) != "--then") continue;
    if (first_then == argc) first_then = i;
    then_segments().emplace_back();
  }
  int segment = -1;
  for (int i = first_then; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--then") {
      ++segment;
      continue;
    }
    then_segments()[static_cast<std::size_t>(segment)].emplace_back(argv[i]);
  }
  for (std::size_t k = 0; k < then_segments().size(); ++k) {
    if (then_segments()[k].empty()) throw UsageError("--then: needs a rotation after it (factor " + std::to_string(k + 2) + ")");
  }
  return first_then;
}

void register_analyze(CLI::App& root, Action& action) {
  auto options = std::make_shared<AnalyzeOptions>();
  auto* cmd = root.add_subcommand("analyze", "Every quantity of the notes for one rotation (default: the reference)");
  add_rotation_flags(*cmd, options->rotation);
  // Never reached by CLI11 (split_analyze_sequence takes the words from the first --then on):
  // declared so that --help, the man page and the completion show it.
  cmd->add_flag("--then")->description("then the next factor: FORM --then FORM … (A = A₂A₁: the first acts first)");
  cmd->add_flag("--as-sequence", options->as_sequence,
                "with --euler: analyse its three elementary rotations as factors (A = R₃R₂R₁)");
  cmd->add_option("--point", options->point, "the point v₀ = x,y,z for the rhombus d⁺, d⁻ and the projections");
  cmd->add_option("--tolerance", options->tolerance, "orthogonality tolerance on ‖AᵀA − I‖_F and |det A ∓ 1| (1e-6)");
  cmd->add_flag("--nearest-rotation", options->nearest_rotation,
                "replace A by its nearest rotation (SVD) first; exit 2 when it is not unique");
  cmd->add_flag("--json", options->json, "print one JSON object instead of text");
  cmd->footer(std::string("--then FORM: ") + kSequenceHelp +
              "\n\nExamples:\n"
              "  rotviz analyze                                   the default rotation and point\n"
              "  rotviz analyze --axis 1,1,0 --angle 180 --json   a half turn: no Gibbs vector, ambiguous axis sign\n"
              "  rotviz analyze --matrix \"0,-1,0; 1,0,0; 0,0,1\" --point 1,0,0\n"
              "  rotviz analyze --euler ZYX:30,20,10              upper case intrinsic, lower case extrinsic\n"
              "  rotviz analyze --axis 0,0,1 --angle 90 --then --axis 1,0,0 --angle 90   A = A₂A₁");
  cmd->callback([&action, options] { action = [options] { return run_analyze(*options); }; });
}

}  // namespace rotviz::app
