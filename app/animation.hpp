#pragma once
/// The frames of an animation (issue 4): frame k of N shows the body at A(t_k) on a path of
/// core/path.hpp from I to A.
///   u_k = k / (N − 1)            the time fraction (N = 1: u = 1, the still's pose A)
///   t_k = ease(u_k)              the path parameter; linear: t = u; ease-in-out: t = (1 − cos πu)/2
///   A(t_k), φ(t_k)               geodesic: Rodrigues(ω, tφ), φ(t) = tφ;
///                                Cayley-linear: Cayley(t b), φ(t) = 2·atan(t tan(φ/2))
/// Frame k depends only on (k, N, the settings, the scene), never on which other frames a run
/// draws: that is what makes ranges, shards and --resume give the same pixels as a full run.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/scene.hpp"
#include "core/path.hpp"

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
};

class AnimationPlan {
 public:
  /// Requires `rotation` to be a rotation. Throws UsageError for the Cayley-linear path at a
  /// half turn (b = tan(φ/2) ω does not exist there).
  AnimationPlan(const Eigen::Matrix3d& rotation, const AnimationSettings& settings);

  int frame_count() const { return settings_.frames; }
  const AnimationSettings& settings() const { return settings_; }
  /// Requires 0 ≤ k < frame_count().
  FramePose at(int k) const;

 private:
  AnimationSettings settings_;
  std::variant<core::GeodesicPath, core::CayleyLinearPath> path_;
};

/// "frame_0042.png": the index zero-padded to max(4, digits of N − 1).
std::string frame_file_name(int index, int frame_count);

/// Which frames a run draws: the range [first, end) (--frames A:B, a half-open slice as in
/// Python), and of those the ones with k mod shard_count = shard_index (--shard K/N).
struct FrameSelection {
  int first = 0;
  int end = 0;
  int shard_index = 0;
  int shard_count = 1;
  bool whole(int frame_count) const { return first == 0 && end == frame_count && shard_count == 1; }
  std::vector<int> frames() const;
};

/// Parses --frames A:B ("A:" = to the end, ":B" = from 0) and --shard K/N (0 ≤ K < N) against
/// N frames; throws UsageError naming the flag.
FrameSelection parse_selection(const std::optional<std::string>& range, const std::optional<std::string>& shard,
                               int frame_count);

const char* path_name(AnimationPath path);
const char* easing_name(Easing easing);

}  // namespace rotviz::app
