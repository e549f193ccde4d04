// SPDX-License-Identifier: MIT
#pragma once
/// The frames of an animation: frame k of N shows the body at A(t_k) on a path of
/// rotviz/core/path.hpp from I to A.
///   u_k = k / (N − 1)            the time fraction (N = 1: u = 1, the still's pose A)
///   t_k = ease(m(u_k))           the path parameter; linear: t = m; ease-in-out: t = (1 − cos πm)/2;
///                                m = u, or, staged, the fraction of the motion stages' time so far
///   A(t_k), φ(t_k)               geodesic: Rodrigues(ω, tφ), φ(t) = tφ;
///                                Cayley-linear: Cayley(t b), φ(t) = 2·atan(t tan(φ/2))
/// Staged (AnimationSettings::stages): stage i begins at S_i = Σ_{j<i} seconds_j of the timeline
/// u·T (T = Σ seconds); its elements fade in over `fade` seconds (smoothstep) and stay; elements
/// no stage names are there from the start. Orbit: azimuth = azimuth₀ + orbit·u.
/// Euler steps (AnimationSettings::euler_steps, four motion stages): in motion stage j < 3 the
/// pose is R_j(t θ_j)·R_{j−1}⋯R₁ with t = ease(the fraction of that stage), so it ends at R₁,
/// R₂R₁, then R₃R₂R₁ = A; in the fourth it starts again at I and follows the path to A (the
/// single turn by φ about ω). At a boundary the earlier motion stage counts as finished.
/// Frame k depends only on (k, N, the settings, the scene), never on which other frames a run
/// draws: that is what makes ranges, shards and --resume give the same pixels as a full run.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/path.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"

namespace rotviz::app {

/// ease(linear, u) = u; ease(ease_in_out, u) = (1 − cos πu)/2. Both map 0 → 0, 1 → 1 exactly
/// and are increasing on [0, 1].
double ease(Easing easing, double u);

struct FramePose {
  int index = 0;
  double u = 0;          ///< time fraction k/(N − 1)
  double t = 0;          ///< path parameter after easing
  double angle_rad = 0;  ///< φ(t), the angle of A(t)
  Eigen::Matrix3d pose;  ///< A(t)
  /// Path comparison: the other path's A(t) and φ(t) at the same t.
  std::optional<Eigen::Matrix3d> compare_pose;
  double compare_angle_rad = 0;
  double azimuth_deg = 0;                 ///< the camera's azimuth for this frame
  int stage = -1;                         ///< staged: the stage shown (index), else −1
  std::vector<render::figure::ElementFade> fades;  ///< staged: elements still fading in or not yet there
};

class AnimationPlan {
 public:
  /// Requires `rotation` to be a rotation. Throws UsageError for the Cayley-linear path (or a
  /// comparison with it) at a half turn (b = tan(φ/2) ω does not exist there).
  AnimationPlan(const Eigen::Matrix3d& rotation, const AnimationSettings& settings, double azimuth_deg);

  int frame_count() const { return settings_.frames; }
  const AnimationSettings& settings() const { return settings_; }
  /// Requires 0 ≤ k < frame_count().
  FramePose at(int k) const;
  /// u at which each stage begins (empty when not staged).
  std::vector<double> stage_starts() const;

 private:
  using Path = std::variant<core::GeodesicPath, core::CayleyLinearPath>;
  AnimationSettings settings_;
  double azimuth_deg_;
  Path path_;
  std::optional<Path> compare_;
};

/// "frame_0042.png": the index zero-padded to max(4, digits of N − 1).
std::string frame_file_name(int index, int frame_count);

/// Which frames a run draws: the range [first, end) (--frames A:B, a half-open slice as in
/// Python), and of those share K of N (--shard K/N): interleaved, the frames with
/// k mod N = K; contiguous, the K-th of N consecutive blocks of nearly equal length.
struct FrameSelection {
  int first = 0;
  int end = 0;
  int shard_index = 0;
  int shard_count = 1;
  bool contiguous = false;
  bool whole(int frame_count) const { return first == 0 && end == frame_count && shard_count == 1; }
  std::vector<int> frames() const;
};
/// --shard-layout and the manifest's shard_layout: FrameSelection::contiguous by name.
inline constexpr text::Named<bool> kShardLayoutNames[] = {{"interleaved", false}, {"contiguous", true}};

/// Parses --frames A:B ("A:" = to the end, ":B" = from 0) and --shard K/N (0 ≤ K < N) against
/// N frames; throws UsageError naming the flag.
FrameSelection parse_selection(const std::optional<std::string>& range, const std::optional<std::string>& shard,
                               int frame_count, bool contiguous = false);

const char* path_name(AnimationPath path);
/// "geodesic", "Cayley": the name printed in the panel and on a compared body.
const char* path_title(AnimationPath path);
const char* easing_name(Easing easing);

}  // namespace rotviz::app
