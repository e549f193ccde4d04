// SPDX-License-Identifier: MIT
#include "rotviz/app/scene/animation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"

namespace rotviz::app {
namespace {

std::variant<core::GeodesicPath, core::CayleyLinearPath> make_path(const Eigen::Matrix3d& a, AnimationPath path) {
  if (path == AnimationPath::geodesic) return core::GeodesicPath(a);
  auto cayley = core::CayleyLinearPath::from_rotation(a);
  if (!cayley) {
    throw UsageError("the Cayley-linear path (animation.path = \"cayley\", or animation.compare) does not exist "
                     "at φ = π (b = tan(φ/2) ω is infinite); use the geodesic path alone");
  }
  return *cayley;
}

/// A whole decimal number in [lo, hi], or nullopt.
std::optional<int> parse_int(std::string_view text, int lo, int hi) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || value < lo || value > hi) return std::nullopt;
  return value;
}

}  // namespace

double ease(Easing easing, double u) {
  switch (easing) {
    case Easing::linear: return u;
    case Easing::ease_in_out:
      if (u <= 0) return 0;
      if (u >= 1) return 1;
      return 0.5 * (1 - std::cos(std::numbers::pi * u));
  }
  return u;
}

AnimationPlan::AnimationPlan(const Eigen::Matrix3d& rotation, const AnimationSettings& settings, double azimuth_deg)
    : settings_(settings), azimuth_deg_(azimuth_deg), path_(make_path(rotation, settings.path)) {
  if (settings.compare) {
    compare_ = make_path(rotation, settings.path == AnimationPath::geodesic ? AnimationPath::cayley : AnimationPath::geodesic);
  }
}

std::vector<double> AnimationPlan::stage_starts() const {
  std::vector<double> starts;
  double total = 0;
  for (const AnimationStage& s : settings_.stages) total += s.seconds;
  double at = 0;
  for (const AnimationStage& s : settings_.stages) {
    starts.push_back(at / total);
    at += s.seconds;
  }
  return starts;
}

FramePose AnimationPlan::at(int k) const {
  FramePose f;
  f.index = k;
  const int n = settings_.frames;
  f.u = n == 1 ? 1.0 : static_cast<double>(k) / (n - 1);
  double motion = f.u;  // the fraction of the motion done
  int step = -1;               // euler_steps: the motion stage under way (0, 1, 2: turns; 3: about ω)
  double step_fraction = 0.0;  // … and how far through it
  if (!settings_.stages.empty()) {
    double total = 0, moving = 0;
    for (const AnimationStage& s : settings_.stages) {
      total += s.seconds;
      if (s.motion) moving += s.seconds;
    }
    const double now = f.u * total;  // seconds into the timeline
    double begin = 0, moved = 0;
    int motion_index = 0;
    for (std::size_t i = 0; i < settings_.stages.size(); ++i) {
      const AnimationStage& s = settings_.stages[i];
      if (now >= begin) f.stage = static_cast<int>(i);
      const double in_stage = std::clamp(now - begin, 0.0, s.seconds);
      if (s.motion) moved += in_stage;
      // Euler steps: the motion stage under way; at a boundary the earlier one has finished, so
      // the frame there shows its end (R₁, R₂R₁, A) rather than the next one's start.
      if (s.motion) {
        if (now > begin || motion_index == 0) {
          step = motion_index;
          step_fraction = in_stage / s.seconds;
        }
        ++motion_index;
      }
      // Its elements: absent before the stage, fading in at its start (smoothstep), then there.
      const double x = settings_.fade_s > 0 ? std::clamp((now - begin) / settings_.fade_s, 0.0, 1.0) : (now >= begin ? 1.0 : 0.0);
      const double opacity = x * x * (3 - 2 * x);
      if (opacity < 1.0)
        for (const auto member : s.show) f.fades.push_back({member, static_cast<float>(opacity)});
      begin += s.seconds;
    }
    motion = moving > 0 ? moved / moving : 1.0;
  }
  if (!settings_.euler_steps.empty()) {
    // Each motion stage eases on its own. Turn j acts on the pose the turns before it left:
    // R_j(t θ_j) R_{j−1} ⋯ R₁; the fourth is the scene's path from I to A.
    f.t = step < 0 ? 0.0 : ease(settings_.easing, step_fraction);
    if (step < 3) {
      Eigen::Matrix3d pose = Eigen::Matrix3d::Identity();
      for (int j = 0; j <= step && j < 3; ++j) {
        const core::ElementaryTurn& turn = settings_.euler_steps[static_cast<std::size_t>(j)];
        pose = core::elementary_rotation(turn.axis, (j == step ? f.t : 1.0) * turn.angle_rad) * pose;
      }
      f.pose = pose;
      f.angle_rad = std::acos(std::clamp((pose.trace() - 1) / 2, -1.0, 1.0));
      f.azimuth_deg = azimuth_deg_ + settings_.orbit_deg * f.u;
      return f;
    }
  } else {
    f.t = ease(settings_.easing, motion);
  }
  std::visit([&](const auto& p) {
    f.pose = p.at(f.t);
    f.angle_rad = p.angle_at(f.t);
  }, path_);
  if (compare_) {
    std::visit([&](const auto& p) {
      f.compare_pose = p.at(f.t);
      f.compare_angle_rad = p.angle_at(f.t);
    }, *compare_);
  }
  f.azimuth_deg = azimuth_deg_ + settings_.orbit_deg * f.u;
  return f;
}

std::string frame_file_name(int index, int frame_count) {
  const int digits = std::max(4, static_cast<int>(std::to_string(std::max(frame_count - 1, 0)).size()));
  std::string number = std::to_string(index);
  if (static_cast<int>(number.size()) < digits) number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  return "frame_" + number + ".png";
}

std::vector<int> FrameSelection::frames() const {
  std::vector<int> out;
  if (contiguous) {
    const long long length = end - first;
    const int from = first + static_cast<int>(length * shard_index / shard_count);
    const int to = first + static_cast<int>(length * (shard_index + 1) / shard_count);
    for (int k = from; k < to; ++k) out.push_back(k);
    return out;
  }
  for (int k = first; k < end; ++k) {
    if (k % shard_count == shard_index) out.push_back(k);
  }
  return out;
}

FrameSelection parse_selection(const std::optional<std::string>& range, const std::optional<std::string>& shard,
                               int frame_count, bool contiguous) {
  FrameSelection s;
  s.contiguous = contiguous;
  s.end = frame_count;
  const std::string n = std::to_string(frame_count);
  if (range) {
    const auto colon = range->find(':');
    const auto bad = [&](const std::string& why) {
      throw UsageError("--frames " + *range + ": " + why + " (A:B = frames A … B−1 of 0 … " +
                       std::to_string(frame_count - 1) + "; A: or :B leave an end open)");
    };
    if (colon == std::string::npos) bad("expected A:B");
    const std::string_view a = std::string_view(*range).substr(0, colon), b = std::string_view(*range).substr(colon + 1);
    if (!a.empty()) {
      const auto v = parse_int(a, 0, frame_count - 1);
      if (!v) bad("A must be a whole number in [0, " + std::to_string(frame_count - 1) + "]");
      s.first = *v;
    }
    if (!b.empty()) {
      const auto v = parse_int(b, 1, frame_count);
      if (!v) bad("B must be a whole number in [1, " + n + "]");
      s.end = *v;
    }
    if (s.first >= s.end) bad("the range is empty");
  }
  if (shard) {
    const auto slash = shard->find('/');
    const auto bad = [&](const std::string& why) {
      throw UsageError("--shard " + *shard + ": " + why + " (K/N = share K of N, 0 ≤ K < N)");
    };
    if (slash == std::string::npos) bad("expected K/N");
    // No more shares than frames can be: the frame limit bounds N (ROTVIZ_MAX_FRAMES).
    const int max_count = static_cast<int>(limits::kFrames.value());
    const auto count = parse_int(std::string_view(*shard).substr(slash + 1), 1, max_count);
    if (!count) bad("N must be a whole number in [1, " + std::to_string(max_count) + "]");
    const auto index = parse_int(std::string_view(*shard).substr(0, slash), 0, *count - 1);
    if (!index) bad("K must be a whole number in [0, N − 1]");
    s.shard_count = *count;
    s.shard_index = *index;
  }
  return s;
}

const char* path_name(AnimationPath path) { return text::name_of(kPathNames, path).data(); }
const char* path_title(AnimationPath path) { return path == AnimationPath::geodesic ? "geodesic" : "Cayley"; }
const char* easing_name(Easing easing) { return text::name_of(kEasingNames, easing).data(); }

}  // namespace rotviz::app
