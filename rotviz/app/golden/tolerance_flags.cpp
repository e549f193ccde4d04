// SPDX-License-Identifier: MIT
// Parsing the comparison's tolerance flags (see tolerance_flags.hpp).
#include "rotviz/app/golden/tolerance_flags.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {
namespace {

bool parse_number(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end && std::isfinite(value);
}

double parse_max_rms(const std::string& text) {
  double value = -1;
  if (!parse_number(text, value) || value < 0 || value > 255)
    throw UsageError("--max-rms must be a number from 0 to 255, the RMS difference on the 0-255 scale (got \"" + text + "\")");
  return value;
}

}  // namespace

DiffTolerance parse_tolerance(const std::string& max_delta, const std::string& max_pixels,
                              const std::optional<std::string>& max_rms) {
  DiffTolerance t;
  {
    const char* end = max_delta.data() + max_delta.size();
    const auto [ptr, ec] = std::from_chars(max_delta.data(), end, t.max_delta);
    if (max_delta.empty() || ec != std::errc() || ptr != end || t.max_delta < 0 || t.max_delta > 255)
      throw UsageError("--max-delta must be an integer from 0 to 255 (got \"" + max_delta + "\")");
  }
  std::string_view digits = max_pixels;
  if (!digits.empty() && digits.back() == '%') digits.remove_suffix(1);
  double percent = -1;
  if (!parse_number(digits, percent) || percent < 0 || percent > 100)
    throw UsageError("--max-pixels must be a percentage from 0 to 100, such as 0.5% (got \"" + max_pixels + "\")");
  t.max_share = percent / 100.0;
  if (max_rms) t.max_rms = parse_max_rms(*max_rms);
  return t;
}

}  // namespace rotviz::app
