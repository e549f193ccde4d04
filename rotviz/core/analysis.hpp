// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/analysis.hpp — everything the notes say about one matrix A, computed once, with every
/// identity it relies on checked numerically.
///
/// analyze() is the hot path of the app (one call per frame per figure): closed forms only
/// (no iterative eigen solver, no SVD), no heap allocation, static reason strings.

#include <Eigen/Core>

#include <array>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "rotviz/core/improper.hpp"
#include "rotviz/core/quaternion.hpp"
#include "rotviz/core/rhombus.hpp"
#include "rotviz/core/so3.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

/// One verified identity: its name and the residual (a norm of "left − right", unscaled).
struct Check {
  const char* name;
  double residual;
};

/// A fixed-capacity list of checks (no allocation).
class CheckList {
 public:
  static constexpr std::size_t capacity = 32;
  void add(const char* name, double residual);
  std::size_t size() const { return size_; }
  const Check* begin() const { return items_.data(); }
  const Check* end() const { return items_.data() + size_; }
  const Check& operator[](std::size_t i) const { return items_[i]; }
  /// The check of that name, or nullptr.
  const Check* find(std::string_view name) const;
  /// Largest residual (0 when empty).
  double max_residual() const;

 private:
  std::array<Check, capacity> items_{};
  std::size_t size_ = 0;
};

/// What analyze() found. Rotation-only fields are set exactly when classification == rotation;
/// the eigenvalues and the point's v₁, d⁺, d⁻ exist for every finite A.
struct RotationAnalysis {
  Eigen::Matrix3d matrix;
  double determinant = 0.0;
  double orthogonality_residual = 0.0;  ///< ‖AᵀA − I‖_F
  Classification classification = Classification::not_orthogonal;
  /// Why the rotation-only fields are empty; nullptr for a rotation. Static text, e.g.
  /// "not a rotation: det = -1 (improper: a plane reflection, a rotoreflection or -I)".
  const char* not_rotation_reason = nullptr;

  std::optional<double> angle_rad;             ///< φ ∈ [0, π] (axis_angle.hpp)
  std::optional<Eigen::Vector3d> axis;         ///< ω; nullopt at φ = 0 (within angle_uncertainty_rad)
  std::optional<bool> axis_sign_ambiguous;     ///< true at a half turn
  /// The data's accuracy that decided φ = 0 and φ = π (AxisAngle::skew_uncertainty), φ's
  /// uncertainty there (half of it) and ω's angular uncertainty (rotations and det −1).
  std::optional<double> skew_uncertainty, angle_uncertainty_rad, axis_uncertainty_rad;
  std::optional<Eigen::Vector3d> gibbs;        ///< b = tan(φ/2) ω (§4)
  std::optional<Eigen::Matrix3d> cayley_matrix;  ///< B = b̂, the skew matrix of b (eq. (17))
  /// Eq. (1) evaluated on the given A, (A − I)(A + I)⁻¹ (partial-pivoting LU). Equals b̂ for an
  /// exact rotation; for a noisy A it is not exactly skew (check cayley_eq1_vs_gibbs).
  std::optional<Eigen::Matrix3d> cayley_matrix_eq1;
  const char* gibbs_undefined_reason = nullptr;  ///< why gibbs/cayley_matrix are empty
  /// Relative accuracy of b (and of the quaternion's w): a few ε from the input's half-angle,
  /// ε + (skew_uncertainty/2)/sin φ from A alone (≈ ε/(π − φ) near π).
  std::optional<double> gibbs_relative_accuracy;
  /// Where φ, ω, b and q come from: "input" (the half-angle the user gave, analyze's
  /// given_half_angle) or "matrix" (A's entries); nullptr for a non-rotation.
  const char* half_angle_source = nullptr;
  /// Rotations: 1, e^{+jφ}, e^{−jφ} (eqs. (11)–(12)); det −1: −1, e^{+jφ'}, e^{−jφ'} with φ' of
  /// `improper` (a plane reflection −1, 1, 1; −I −1, −1, −1), whatever the kind; any other A:
  /// eigenvalues_of_any.
  std::optional<std::array<std::complex<double>, 3>> eigenvalues;
  /// det A = −1: plane reflection, point inversion or rotoreflection (improper.hpp).
  std::optional<ImproperOrthogonal> improper;
  std::optional<Eigen::Vector3d> c2, c3;      ///< in_plane_basis (eigen_analysis.hpp)
  std::optional<Quaternion> quaternion;        ///< w ≥ 0 (quaternion.hpp)
  std::optional<Rhombus> rhombus;              ///< only when a point was given

  /// Every identity verified, by name (a check appears only when its quantities exist):
  ///   orthogonality  ‖AᵀA − I‖_F                        det        |det A| − 1, absolute
  ///   axis_fixed     |Aω − ω| (eq. (18), λ₁ = 1)          rodrigues  ‖Rodrigues(ω, φ) − A‖
  ///   cayley_eq1     ‖B(A + I) − (A − I)‖ (eq. (1) without the inverse)
  ///   cayley_eq4     ‖(I − B)⁻¹(I + B) − A‖               cayley_other_order ‖(I + B)(I − B)⁻¹ − A‖
  ///   rodrigues_vs_cayley ‖Rodrigues(ω, φ) − rotation_from_gibbs(b)‖
  ///   char_poly_at_eigenvalues max_k |det(A − λ_k I)| by eq. (7)
  ///   char_poly_factored       max over λ ∈ {0, ±1, 2, j} of |eq. (7) − eq. (10)|
  ///   cofactor       ‖cof(A) − A‖ (§3)                    c_basis ‖[c₂ c₃ ω]ᵀ[c₂ c₃ ω] − I‖
  ///   c2_cross_c3_eq_axis |c₂ × c₃ − ω|                   eq15, eq16 |A c₂ − (…)|, |A c₃ − (…)|
  ///   quaternion     ‖R(q) − A‖
  ///   cayley_eq1_vs_gibbs ‖(A − I)(A + I)⁻¹ − b̂‖ / max(1, ‖b̂‖) (relative: both are huge near π)
  ///   improper_form  ‖R(ω', φ')(I − 2ω'ω'ᵀ) − A‖ (det −1 only)
  ///   with a point:  v1_norm ||v₁| − |v₀||, d_minus_eq_B_d_plus |d⁻ − b × d⁺|,
  ///                  d_plus_perp_d_minus |d⁺·d⁻|, projections_in_D |ω·v₀*| + |ω·v₁*|,
  ///                  tan_half_angle |φ_rhombus − φ|
  CheckList checks;
};

/// Analyses any finite A. classify(A, tolerance) decides; a non-rotation gets matrix,
/// determinant, orthogonality_residual, classification, the reasons, its eigenvalues, the
/// point's v₁ = A v₀, d⁺ and d⁻, and for det −1 its kind (improper). `point` is v₀ for the
/// rhombus (rhombus.hpp); its projections and angle exist for rotations only.
/// given_half_angle: the unit quaternion of the input itself (spec.hpp quaternion_from_spec, or a
/// product's), of which A is the matrix; a rotation's φ, ω, b and q are then read from it.
RotationAnalysis analyze(const Eigen::Matrix3d& a, const std::optional<Eigen::Vector3d>& point = std::nullopt,
                         const OrthogonalityTolerance& tolerance = {},
                         const std::optional<Quaternion>& given_half_angle = std::nullopt);

/// How many times analyze() has run in this process (any thread): a figure is analysed once,
/// and tests check that by counting.
std::uint64_t analyze_count();

}  // namespace rotviz::core
