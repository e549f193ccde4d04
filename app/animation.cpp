#include "app/animation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "app/errors.hpp"

namespace rotviz::app {
namespace {

std::variant<core::GeodesicPath, core::CayleyLinearPath> make_path(const Eigen::Matrix3d& a, AnimationPath path) {
  if (path == AnimationPath::geodesic) return core::GeodesicPath(a);
  auto cayley = core::CayleyLinearPath::from_rotation(a);
  if (!cayley) {
    throw UsageError("animation.path = \"cayley\": the Cayley-linear path does not exist at φ = π "
                     "(b = tan(φ/2) ω is infinite); use the geodesic path");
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

AnimationPlan::AnimationPlan(const Eigen::Matrix3d& rotation, const AnimationSettings& settings)
    : settings_(settings), path_(make_path(rotation, settings.path)) {}

FramePose AnimationPlan::at(int k) const {
  FramePose f;
  f.index = k;
  const int n = settings_.frames;
  f.u = n == 1 ? 1.0 : static_cast<double>(k) / (n - 1);
  f.t = ease(settings_.easing, f.u);
  std::visit([&](const auto& p) {
    f.pose = p.at(f.t);
    f.angle_rad = p.angle_at(f.t);
  }, path_);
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
  for (int k = first; k < end; ++k) {
    if (k % shard_count == shard_index) out.push_back(k);
  }
  return out;
}

FrameSelection parse_selection(const std::optional<std::string>& range, const std::optional<std::string>& shard,
                               int frame_count) {
  FrameSelection s;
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
      throw UsageError("--shard " + *shard + ": " + why + " (K/N = every N-th frame from frame K, 0 ≤ K < N)");
    };
    if (slash == std::string::npos) bad("expected K/N");
    const auto count = parse_int(std::string_view(*shard).substr(slash + 1), 1, AnimationSettings::kMaxFrames);
    if (!count) bad("N must be a whole number in [1, " + std::to_string(AnimationSettings::kMaxFrames) + "]");
    const auto index = parse_int(std::string_view(*shard).substr(0, slash), 0, *count - 1);
    if (!index) bad("K must be a whole number in [0, N − 1]");
    s.shard_count = *count;
    s.shard_index = *index;
  }
  return s;
}

const char* path_name(AnimationPath path) { return path == AnimationPath::geodesic ? "geodesic" : "cayley"; }
const char* easing_name(Easing easing) { return easing == Easing::linear ? "linear" : "ease-in-out"; }

}  // namespace rotviz::app
