// SPDX-License-Identifier: MIT
// `rotviz analyze`: every quantity of the notes for one rotation, or for a product of rotations
// given one after the other with --then, as text or JSON.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string_view>
#include <variant>
#include <vector>

#include "rotviz/app/analyze/json.hpp"
#include "rotviz/app/analyze/text.hpp"
#include "rotviz/app/analyze/command.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/scene/default_scene.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/app/flags/rotation.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/composition.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/invalid_input.hpp"
#include "rotviz/core/scaled_norm.hpp"
#include "rotviz/core/so3.hpp"
#include "rotviz/core/spec.hpp"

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
  std::optional<core::Quaternion> half_angle;  ///< the input's own (core::quaternion_from_spec)
  std::optional<Eigen::Vector3d> given_gibbs;  ///< --gibbs: b as typed, exact (not v/w of its q)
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
      std::snprintf(text, sizeof text, "R_%s(%s°) of --euler %s", kAxis[t.axis],
                    number_text(t.angle_rad * 180.0 / std::numbers::pi, 6).c_str(), f.rotation.euler->c_str());
      const core::AxisAngleSpec turn{Eigen::Vector3d::Unit(t.axis), t.angle_rad};
      out.push_back({text, core::elementary_rotation(t.axis, t.angle_rad), core::quaternion_from_spec(turn)});
    }
    return;
  }
  const auto* gibbs = std::get_if<core::GibbsSpec>(&*spec);
  out.push_back({given_text(f.rotation), *rotation_matrix_from_flags(f.rotation), core::quaternion_from_spec(*spec),
                 gibbs ? std::optional<Eigen::Vector3d>(gibbs->b) : std::nullopt});
}

/// The first word of a --then segment that is not a flag of `app` nor a flag's value.
std::string first_extra(const std::vector<std::string>& words, const CLI::App& app) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string name = words[i].substr(0, words[i].find('='));
    if (!name.starts_with("--")) return words[i];
    const CLI::Option* option = app.get_option_no_throw(name);
    if (!option) return words[i];
    if (option->get_type_size() != 0 && words[i].find('=') == std::string::npos) ++i;  // its value
  }
  return words.empty() ? std::string() : words.back();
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
  const std::string where = "--then (factor " + std::to_string(index) + ")";
  for (const std::string& w : words) {
    for (const char* whole : {"--tolerance", "--nearest-rotation"}) {
      if (w == whole || w.starts_with(std::string(whole) + "=")) {
        throw UsageError(where + ": " + whole + " belongs to the whole product; give it before the first --then");
      }
    }
  }
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 takes them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::ArgumentMismatch& e) {
    const std::string what = e.what();
    throw UsageError(where + ": " + what.substr(0, what.find(':')) + " given more than once; give it once");
  } catch (const CLI::ExtrasError& e) {
    throw UsageError(where + ": unexpected \"" + first_extra(words, app) + "\" (a factor takes one rotation form, "
                     "--as-sequence, and the product's --point and --json)");
  } catch (const CLI::ParseError& e) {
    throw UsageError(where + ": " + e.what());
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
  const std::string about = r.axis ? " about ω = " + vector_text(*r.axis) : " (no axis)";
  return "  A" + subscript(index) + " (acts " + (index == 1 ? "first" : "next") + "): " + f.given + " — φ = " +
         number_text(*r.angle_rad * 180.0 / std::numbers::pi, 6) + "°" + about + "\n";
}

/// Everything `rotviz analyze` reports: the analysis of A (the product of the factors), each
/// factor's own, the Gibbs vector by the composition rule, and what --nearest-rotation did.
struct AnalyzeResult {
  core::RotationAnalysis analysis;
  Eigen::Matrix3d given;  ///< A before --nearest-rotation
  std::vector<Factor> factors;
  std::vector<core::RotationAnalysis> factor_analyses;
  core::GibbsComposition rule;
  std::optional<double> rule_residual;
  /// b of the product from A's entries alone, and its accuracy (compared with the rule's).
  std::optional<Eigen::Vector3d> matrix_gibbs;
  std::optional<double> matrix_gibbs_accuracy;
  const char* trusted = nullptr;  ///< "rule" or "matrix"
  std::optional<core::NearestRotation> nearest;
  bool sequence = false;
};

/// An accuracy or a residual: two significant digits, always scientific (0.011 is not "0.0");
/// null for an overflow, as the JSON.
std::string sci(double x) {
  if (!std::isfinite(x)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.1e", x);
  return b;
}

/// --nearest-rotation is worth a warning when the rotation has lost more than half its digits.
constexpr double kNearestWarnAccuracy = 1e-8;

/// The factors: the rotation flags, then each --then segment.
std::vector<Factor> factors_of(AnalyzeOptions& o) {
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
  return factors;
}

/// --point; without it and without a rotation, the reference figure's point.
std::optional<Eigen::Vector3d> point_of(const AnalyzeOptions& o, bool no_factors) {
  if (o.point) {
    const auto p = parse_numbers(*o.point, 3, "--point");
    limits::check_point_coordinates(p, "--point");  // |v₀|² must stay far from overflow
    return Eigen::Vector3d(p[0], p[1], p[2]);
  }
  if (no_factors) return default_point();  // the built-in default is the whole reference figure
  return std::nullopt;
}

core::OrthogonalityTolerance tolerance_of(const AnalyzeOptions& o) {
  core::OrthogonalityTolerance tolerance;
  if (o.tolerance) {
    const double t = parse_number(*o.tolerance, "--tolerance");
    if (!(t > 0.0 && t < 1.0)) throw UsageError("--tolerance: must be in (0, 1), got " + *o.tolerance);
    tolerance.frobenius = tolerance.determinant = t;
  }
  return tolerance;
}

/// Each factor in brief (from its own half-angle where it has one), and the rule over them.
core::GibbsComposition factor_rule(const std::vector<Factor>& factors, const core::OrthogonalityTolerance& tolerance,
                                   std::vector<core::RotationAnalysis>& factor_analyses) {
  std::vector<core::CompositionFactor> rule_factors;
  for (const Factor& f : factors) {
    const core::RotationAnalysis& r = factor_analyses.emplace_back(core::analyze(f.matrix, std::nullopt, tolerance, f.half_angle));
    const bool half_turn = r.axis_sign_ambiguous.value_or(false);
    if (f.given_gibbs) {
      rule_factors.push_back({f.given_gibbs, std::nullopt, 0.0});  // exact: the data itself
    } else {
      rule_factors.push_back({r.gibbs, half_turn ? r.axis : std::nullopt,
                              half_turn ? r.axis_uncertainty_rad.value_or(0.0) : r.gibbs_relative_accuracy.value_or(0.0)});
    }
  }
  return core::compose_gibbs(rule_factors);
}

AnalyzeResult analyze_options(AnalyzeOptions& o) {
  const std::vector<Factor> factors = factors_of(o);
  const bool sequence = factors.size() > 1 || o.as_sequence;

  std::vector<Eigen::Matrix3d> matrices;
  for (const Factor& f : factors) matrices.push_back(f.matrix);
  const Eigen::Matrix3d given = factors.empty() ? default_rotation() : core::compose_matrices(matrices);
  Eigen::Matrix3d a = given;
  const std::optional<Eigen::Vector3d> point = point_of(o, factors.empty());
  const core::OrthogonalityTolerance tolerance = tolerance_of(o);
  std::optional<core::NearestRotation> nearest;
  if (o.nearest_rotation) {
    a = nearest_rotation_for_flag(a);  // exits 2 with the reason when it is not unique
    nearest = core::nearest_rotation_checked(given);
  }
  std::vector<core::RotationAnalysis> factor_analyses;
  const core::GibbsComposition rule = factor_rule(factors, tolerance, factor_analyses);

  // A's own analysis. One factor: from the input's half-angle. A product: from the rule's
  // quaternion when that is the more accurate (near a half turn A's entries know b only to
  // ε/(π − φ)); the other route is kept as the check.
  AnalyzeResult out{};
  std::optional<core::Quaternion> half_angle;
  if (!o.nearest_rotation && factors.size() == 1 && !o.as_sequence) half_angle = factors.front().half_angle;
  if (!o.nearest_rotation && sequence) {
    const core::RotationAnalysis from_matrix = core::analyze(a, std::nullopt, tolerance);
    out.matrix_gibbs = from_matrix.gibbs;
    out.matrix_gibbs_accuracy = from_matrix.gibbs_relative_accuracy;
    const bool rule_better = rule.quaternion && (!from_matrix.gibbs_relative_accuracy ||
                                                 rule.relative_accuracy <= *from_matrix.gibbs_relative_accuracy);
    out.trusted = rule_better ? "rule" : "matrix";
    if (rule_better && from_matrix.classification == core::Classification::rotation) half_angle = rule.quaternion;
  }
  out.analysis = core::analyze(a, point, tolerance, half_angle);
  if (half_angle && sequence && out.analysis.gibbs_relative_accuracy) {
    out.analysis.gibbs_relative_accuracy = std::max(*out.analysis.gibbs_relative_accuracy, rule.relative_accuracy);
  }
  if (sequence && rule.gibbs && out.matrix_gibbs) {
    // Relative: near a half turn both are huge. Within the sum of the two accuracies they agree.
    out.rule_residual = (*rule.gibbs - *out.matrix_gibbs).norm() / std::max(1.0, core::scaled_norm(*rule.gibbs));
  }
  out.given = given;
  out.factors = factors;
  out.factor_analyses = factor_analyses;
  out.rule = rule;
  out.nearest = nearest;
  out.sequence = sequence;
  return out;
}

const char* trusted_because(const AnalyzeResult& r) {
  if (!r.trusted) return nullptr;
  if (std::string_view(r.trusted) == "rule") {
    if (!r.rule.gibbs) return "the rule, exact for the factors as given (compensated), makes the product a half turn";
    return r.matrix_gibbs ? "the rule is exact to its relative_accuracy for the factors as given (compensated); A's "
                            "entries know b only to their rounding over sin φ, which is no better"
                          : "A's entries put the product within their rounding of a half turn (no b), while the rule, "
                            "exact for the factors as given, still has one";
  }
  return "the rule's condition number times the factors' errors exceeds the accuracy of b from A's entries";
}

json nearest_json(const core::NearestRotation& n, const Eigen::Matrix3d& given, const Eigen::Matrix3d& rotation) {
  return {{"of", matrix_to_json(given)},
          {"distance_frobenius", number_to_json((given - rotation).norm())},
          {"singular_values", json::array({number_to_json(n.singular_values(0)), number_to_json(n.singular_values(1)),
                                           number_to_json(n.singular_values(2))})},
          {"sign_flipped", n.sign_flipped},
          {"accuracy", number_to_json(n.accuracy)},
          {"warning", n.accuracy > kNearestWarnAccuracy ? json("near non-unique: the nearest rotation is known only to its accuracy")
                                                         : json(nullptr)}};
}

json result_json(const AnalyzeResult& r) {
  auto out = analysis_to_json(r.analysis);
  if (r.nearest) {
    out["nearest_rotation_of"] = matrix_to_json(r.given);
    out["nearest_rotation"] = nearest_json(*r.nearest, r.given, r.analysis.matrix);
  }
  if (r.sequence) {
    json list = json::array();
    for (std::size_t k = 0; k < r.factors.size(); ++k) list.push_back(factor_json(r.factors[k], r.factor_analyses[k], k + 1));
    out["factors"] = list;
    const auto vec_json = [](const std::optional<Eigen::Vector3d>& v) {
      return v ? json::array({number_to_json(v->x()), number_to_json(v->y()), number_to_json(v->z())}) : json(nullptr);
    };
    json steps = json::array();
    for (const std::size_t k : r.rule.half_turn_steps) steps.push_back(k);
    out["composition"] = {
        {"order", "A = A_n ⋯ A_2 A_1: factor 1 acts first"},
        {"gibbs_by_rule", vec_json(r.rule.gibbs)},
        {"gibbs_rule", "b = (b1 + b2 + b2 × b1) / (1 − b1·b2) for A = A2 A1, folded as quaternions (1, b)"},
        {"gibbs_rule_undefined_reason", r.rule.undefined_reason ? json(r.rule.undefined_reason) : json(nullptr)},
        {"half_turn_steps", steps},
        {"condition_number", number_to_json(r.rule.condition_number)},
        {"relative_accuracy", number_to_json(r.rule.relative_accuracy)},
        {"gibbs_from_matrix", vec_json(r.matrix_gibbs)},
        {"gibbs_from_matrix_relative_accuracy", r.matrix_gibbs_accuracy ? number_to_json(*r.matrix_gibbs_accuracy) : json(nullptr)},
        {"trusted", r.trusted ? json(r.trusted) : json(nullptr)},
        {"trusted_because", trusted_because(r) ? json(trusted_because(r)) : json(nullptr)}};
    if (r.rule_residual) out["checks"]["gibbs_composition_rule"] = number_to_json(*r.rule_residual);
  }
  return out;
}

std::string result_text(const AnalyzeResult& r) {
  std::string text;
  if (r.nearest) {
    const core::NearestRotation& n = *r.nearest;
    text += "--nearest-rotation: A below is the rotation nearest to the given matrix (SVD)\n" +
            matrix_text("given =", r.given);
    text += "  ‖given − A‖_F = " + number_text((r.given - r.analysis.matrix).norm(), 6) + "    σ = (" +
            number_text(n.singular_values(0), 6) + ", " + number_text(n.singular_values(1), 6) + ", " +
            number_text(n.singular_values(2), 6) + ")" + (n.sign_flipped ? ", det < 0: the sign flip falls on σ₃" : "") + "\n";
    if (n.accuracy > kNearestWarnAccuracy) {
      text += "  warning: near non-unique (σ₂ " + std::string(n.sign_flipped ? "≈ σ₃" : "+ σ₃ ≈ 0") +
              "): A is known only to ±" + sci(n.accuracy) + " (ε·σ₁/(σ₂ " + (n.sign_flipped ? "−" : "+") +
              " σ₃))\n";
    } else {
      text += "  accuracy of A: ±" + sci(n.accuracy) + " (ε·σ₁/(σ₂ " + (n.sign_flipped ? "−" : "+") + " σ₃))\n";
    }
    text += "\n";
  }
  if (r.sequence) {
    text += "Composition: A = A" + subscript(r.factors.size()) + (r.factors.size() > 2 ? " ⋯ A₂A₁" : "A₁") +
            " (first A₁, then A₂, …)\n";
    for (std::size_t k = 0; k < r.factors.size(); ++k) text += factor_text(r.factors[k], r.factor_analyses[k], k + 1);
    for (const std::size_t k : r.rule.half_turn_steps) {
      text += "  A" + subscript(k) + " ⋯ A₁ is a half turn (1 − b·b" + subscript(k) +
              " = 0 there): the rule goes on past it as quaternions (1, b)\n";
    }
    if (r.rule.gibbs) {
      text += "  b by the composition rule (b₁ + b₂ + b₂ × b₁)/(1 − b₁·b₂) = " + vector_text(*r.rule.gibbs) + "   (to ±" +
              sci(r.rule.relative_accuracy) + " relative; condition number " + sci(r.rule.condition_number) + ")\n";
      if (r.matrix_gibbs) {
        text += "  b from A's entries = " + vector_text(*r.matrix_gibbs) + "   (to ±" +
                sci(r.matrix_gibbs_accuracy.value_or(0.0)) + " relative)\n";
      }
      if (r.rule_residual) text += "  … the two differ by " + sci(*r.rule_residual) + " relative\n";
      if (r.trusted) text += "  trusted: the " + std::string(r.trusted) + " — " + trusted_because(r) + "\n";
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
    std::printf("%s\n", result_json(r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::printf("%s", result_text(r).c_str());
  }
  return kExitOk;
}

}  // namespace

nlohmann::ordered_json analysis_json_for(const AnalyzeOptions& options,
                                         const std::vector<std::vector<std::string>>& then_factors) {
  AnalyzeOptions o = options;
  then_segments() = then_factors;  // as split_analyze_sequence would have split them
  struct Clear {
    ~Clear() { then_segments().clear(); }
  } clear;
  for (std::size_t k = 0; k < then_factors.size(); ++k) {
    if (then_factors[k].empty()) throw UsageError("--then: needs a rotation after it (factor " + std::to_string(k + 2) + ")");
  }
  return result_json(analyze_options(o));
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
