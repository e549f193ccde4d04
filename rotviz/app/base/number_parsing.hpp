// SPDX-License-Identifier: MIT
#pragma once
/// Strict parsing of the numbers users type: flag values and scene strings.
/// Every error is a UsageError whose message starts with `where` (a flag such as "--axis", or
/// "scene.toml:12: rotation.axis"), so the user learns what is wrong and where.

#include <string_view>
#include <vector>

namespace rotviz::app {

/// One finite decimal number, the whole text ("1", "-0.5", "+2e-3"). NaN, Inf, overflow,
/// trailing characters and empty text are errors.
double parse_number(std::string_view text, std::string_view where);

/// Exactly `count` numbers separated by commas, semicolons or white space
/// ("1,0,0", "0 -1 0; 1 0 0; 0 0 1").
std::vector<double> parse_numbers(std::string_view text, std::size_t count, std::string_view where);

/// An angle in radians from "30", "30deg", "30°" or "0.5rad". A plain number is degrees. At most
/// 1e6 degrees in size (past that a double no longer holds the angle modulo 360°). Multiples of
/// 90° become core's exact quarter turns (core/exact_trig.hpp); nothing is reduced (a rotation
/// vector's components, an animation's angles are not taken modulo 360°).
double parse_angle_rad(std::string_view text, std::string_view where);

/// The angle of one rotation (--angle, --euler): as parse_angle_rad, but degrees are first
/// reduced modulo 360° into [−180°, 180°] exactly, on the decimal digits as written: 360 is
/// exactly 0, 359.99999999999 exactly −1e-11°, 1000000 exactly −80°, with one rounding at the
/// end — so degrees have no size limit here. Radians are not reduced (std::sin and std::cos
/// reduce the double exactly) and keep the 1e6° limit.
double parse_reduced_angle_rad(std::string_view text, std::string_view where);

/// Exactly `count` angles in radians, each with its own optional unit ("30,20deg,0.1rad").
std::vector<double> parse_angles_rad(std::string_view text, std::size_t count, std::string_view where);

/// Exactly `count` angles, each by parse_reduced_angle_rad.
std::vector<double> parse_reduced_angles_rad(std::string_view text, std::size_t count, std::string_view where);

}  // namespace rotviz::app
