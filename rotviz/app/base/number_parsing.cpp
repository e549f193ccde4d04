// SPDX-License-Identifier: MIT
#include "rotviz/app/base/number_parsing.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/core/exact_trig.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

[[noreturn]] void fail(std::string_view where, const std::string& reason) {
  throw UsageError(std::string(where) + ": " + reason);
}

std::string quoted(std::string_view text) {
  std::string q(1, '"');  // built by appending: GCC 12 warns falsely on "lit" + string&& (PR 105329)
  q.append(rotviz::text::shortened(text, 120, 100)).push_back('"');
  return q;
}

bool is_separator(char c) { return c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Splits on runs of separators; empty fields between two commas are reported, not skipped.
std::vector<std::string_view> split_fields(std::string_view text, std::string_view where) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  const auto skip_space = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
  };
  skip_space();
  while (i < text.size()) {
    const std::size_t start = i;
    while (i < text.size() && !is_separator(text[i])) ++i;
    if (i == start) fail(where, "empty value in " + quoted(text));
    fields.push_back(text.substr(start, i - start));
    skip_space();
    if (i < text.size() && (text[i] == ',' || text[i] == ';')) {
      ++i;
      skip_space();
      if (i == text.size()) fail(where, "trailing separator in " + quoted(text));
    }
  }
  return fields;
}

std::vector<std::string_view> split_exactly(std::string_view text, std::size_t count, std::string_view where) {
  auto fields = split_fields(text, where);
  if (fields.size() != count) {
    fail(where, "expected " + std::to_string(count) + " numbers, got " + std::to_string(fields.size()) + " in " +
                    quoted(text));
  }
  return fields;
}

}  // namespace

double parse_number(std::string_view text, std::string_view where) {
  if (text.empty()) fail(where, "empty value where a number was expected");
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);  // from_chars rejects a leading '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) fail(where, quoted(text) + " is out of range for a double");
  if (ec != std::errc() || end != digits.data() + digits.size()) fail(where, quoted(text) + " is not a number");
  if (!std::isfinite(value)) fail(where, quoted(text) + " is not finite");
  return value;
}

std::vector<double> parse_numbers(std::string_view text, std::size_t count, std::string_view where) {
  std::vector<double> values;
  for (const auto field : split_exactly(text, count, where)) values.push_back(parse_number(field, where));
  return values;
}

namespace {

constexpr double kMaxDegrees = 1e6;

/// An angle of more than a million degrees is a mistake: a double no longer holds it modulo 360°
/// to any useful precision (at 1e300° one ulp is ~1e284 turns).
void check_angle_size(double degrees, std::string_view text, std::string_view where) {
  if (!(std::abs(degrees) <= kMaxDegrees)) fail(where, quoted(text) + " must be in [-1e+06, 1e+06] degrees");
}

/// The decimal `number` (already checked by parse_number) reduced modulo 360° into [−180°, 180°]
/// on its digits as written, then rounded once: 359.99999999999 is exactly −1e-11 before it
/// becomes a double, and 1000000 is exactly −80. (Reducing the double, or the radians, would
/// keep the rounding of 359.99999999999 — 2.8e-14, i.e. 1.6e-3 of the result.)
double reduced_degrees(std::string_view number) {
  bool negative = false;
  if (!number.empty() && (number.front() == '+' || number.front() == '-')) {
    negative = number.front() == '-';
    number.remove_prefix(1);
  }
  std::string digits;
  long long point = 0;  // digits before the decimal point
  std::size_t i = 0;
  for (; i < number.size() && number[i] != 'e' && number[i] != 'E'; ++i) {
    if (number[i] == '.') {
      point = static_cast<long long>(digits.size());
      continue;
    }
    digits += number[i];
  }
  if (number.find('.') == std::string_view::npos || number.find('.') > i) point = static_cast<long long>(digits.size());
  const std::size_t lead = std::min(digits.find_first_not_of('0'), digits.size());
  digits.erase(0, lead);
  point -= static_cast<long long>(lead);
  digits.erase(digits.find_last_not_of('0') + 1);
  if (digits.empty()) return 0.0;
  if (i < number.size()) {  // the exponent; parse_number has bounded it (1e-324 < |x| < 2e308)
    long long exponent = 0;
    std::string_view e = number.substr(i + 1);
    if (!e.empty() && e.front() == '+') e.remove_prefix(1);
    std::from_chars(e.data(), e.data() + e.size(), exponent);
    point += exponent;
  }
  std::string fraction;
  int turn = 0;  // the integer part modulo 360, digit by digit: any size
  if (point <= 0) {
    fraction = std::string(static_cast<std::size_t>(-point), '0') + digits;
  } else {
    const auto n = static_cast<std::size_t>(point);
    for (std::size_t k = 0; k < n; ++k) turn = (10 * turn + (k < digits.size() ? digits[k] - '0' : 0)) % 360;
    if (n < digits.size()) fraction = digits.substr(n);
  }
  // x = 360·q + turn + 0.fraction, reduced: turn + 0.fraction
  if (turn > 180 || (turn == 180 && !fraction.empty())) {
    // x − 360 = −((359 − turn) + (1 − 0.fraction)); 1 − 0.d₁…dₙ is (9 − d₁)…(9 − dₙ₋₁)(10 − dₙ).
    negative = !negative;
    if (fraction.empty()) {
      turn = 360 - turn;
    } else {
      turn = 359 - turn;
      for (char& c : fraction) c = static_cast<char>('9' - (c - '0'));
      fraction.back() = static_cast<char>(fraction.back() + 1);
    }
  }
  std::string text;
  if (negative) text.push_back('-');  // appended: GCC 12 warns falsely on "lit" + string&& (PR 105329)
  text.append(std::to_string(turn));
  if (!fraction.empty()) text.append(1, '.').append(fraction);
  double reduced = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), reduced);
  return reduced;
}

/// Degrees in radians, the multiples of 90° as core's exact quarter turns (core/exact_trig.hpp).
double degrees_to_rad(double degrees) {
  const double quarters = degrees / 90.0;
  if (quarters == std::nearbyint(quarters)) return core::quarter_turns_rad(quarters);
  return degrees * (std::numbers::pi / 180.0);
}

/// `text` without its unit, and whether that unit is degrees (a plain number is).
std::pair<std::string_view, bool> split_unit(std::string_view text, std::string_view where) {
  for (const std::string_view suffix : {std::string_view("deg"), std::string_view("°"), std::string_view("rad")}) {
    // The suffix must be the whole unit: "30grad" ends in "rad" but its unit is "grad".
    if (text.size() > suffix.size() && text.ends_with(suffix) &&
        !std::isalpha(static_cast<unsigned char>(text[text.size() - suffix.size() - 1]))) {
      std::string_view number = text.substr(0, text.size() - suffix.size());
      while (!number.empty() && number.back() == ' ') number.remove_suffix(1);  // "30 deg"
      return {number, suffix != "rad"};
    }
  }
  // No known suffix: either a plain number (degrees) or an unknown unit, which we name.
  std::size_t unit_start = text.size();
  while (unit_start > 0 && std::isalpha(static_cast<unsigned char>(text[unit_start - 1]))) --unit_start;
  const std::string_view unit = text.substr(unit_start);
  if (!unit.empty() && unit_start > 0 && unit != "e" && unit != "E" && unit != "inf" && unit != "nan") {
    fail(where, "unknown angle unit " + quoted(unit) + " in " + quoted(text) + " (use deg or rad; a plain number is degrees)");
  }
  return {text, true};
}

double angle_rad(std::string_view text, std::string_view where, bool reduce) {
  const auto [number, degrees] = split_unit(text, where);
  const double value = parse_number(number, where);
  // Degrees reduced on their digits are exact at any size; otherwise past 1e6° the double no
  // longer holds the angle modulo 360° (radians typed as decimals are rounded before sin sees them).
  if (degrees && reduce) return degrees_to_rad(reduced_degrees(number));
  check_angle_size(degrees ? value : value * (180.0 / std::numbers::pi), text, where);
  if (!degrees) return value;  // std::sin and std::cos reduce radians modulo 2π exactly
  return degrees_to_rad(value);
}

}  // namespace

double parse_angle_rad(std::string_view text, std::string_view where) { return angle_rad(text, where, false); }

double parse_reduced_angle_rad(std::string_view text, std::string_view where) { return angle_rad(text, where, true); }

std::vector<double> parse_angles_rad(std::string_view text, std::size_t count, std::string_view where) {
  std::vector<double> values;
  for (const auto field : split_exactly(text, count, where)) values.push_back(parse_angle_rad(field, where));
  return values;
}

std::vector<double> parse_reduced_angles_rad(std::string_view text, std::size_t count, std::string_view where) {
  std::vector<double> values;
  for (const auto field : split_exactly(text, count, where)) values.push_back(parse_reduced_angle_rad(field, where));
  return values;
}

}  // namespace rotviz::app
