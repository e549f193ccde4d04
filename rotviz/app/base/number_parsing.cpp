// SPDX-License-Identifier: MIT
#include "rotviz/app/base/number_parsing.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {
namespace {

[[noreturn]] void fail(std::string_view where, const std::string& reason) {
  throw UsageError(std::string(where) + ": " + reason);
}

std::string quoted(std::string_view text) {
  std::string q(1, '"');  // built by appending: GCC 12 warns falsely on "lit" + string&& (PR 105329)
  q.append(text.size() > 120 ? text.substr(0, 100) : text).append(text.size() > 120 ? "… (" + std::to_string(text.size()) + " bytes)" : std::string()).push_back('"');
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

/// An angle of more than a million degrees is a mistake: a double no longer holds it modulo 360°
/// to any useful precision (at 1e300° one ulp is ~1e284 turns).
double checked_angle(double rad, std::string_view text, std::string_view where) {
  if (!(std::abs(rad) <= 1e6 * (std::numbers::pi / 180.0))) {
    fail(where, quoted(text) + " must be in [-1e+06, 1e+06] degrees");
  }
  return rad;
}

}  // namespace

double parse_angle_rad(std::string_view text, std::string_view where) {
  struct Unit {
    std::string_view suffix;
    double to_rad;
  };
  static constexpr Unit kUnits[] = {{"deg", std::numbers::pi / 180.0}, {"°", std::numbers::pi / 180.0}, {"rad", 1.0}};
  for (const auto& unit : kUnits) {
    // The suffix must be the whole unit: "30grad" ends in "rad" but its unit is "grad".
    if (text.size() > unit.suffix.size() && text.ends_with(unit.suffix) &&
        !std::isalpha(static_cast<unsigned char>(text[text.size() - unit.suffix.size() - 1]))) {
      std::string_view number = text.substr(0, text.size() - unit.suffix.size());
      while (!number.empty() && number.back() == ' ') number.remove_suffix(1);  // "30 deg"
      return checked_angle(parse_number(number, where) * unit.to_rad, text, where);
    }
  }
  // No known suffix: either a plain number (degrees) or an unknown unit, which we name.
  std::size_t unit_start = text.size();
  while (unit_start > 0 && std::isalpha(static_cast<unsigned char>(text[unit_start - 1]))) --unit_start;
  const std::string_view unit = text.substr(unit_start);
  if (!unit.empty() && unit_start > 0 && unit != "e" && unit != "E" && unit != "inf" && unit != "nan") {
    fail(where, "unknown angle unit " + quoted(unit) + " in " + quoted(text) + " (use deg or rad; a plain number is degrees)");
  }
  return checked_angle(parse_number(text, where) * (std::numbers::pi / 180.0), text, where);
}

std::vector<double> parse_angles_rad(std::string_view text, std::size_t count, std::string_view where) {
  std::vector<double> values;
  for (const auto field : split_exactly(text, count, where)) values.push_back(parse_angle_rad(field, where));
  return values;
}

}  // namespace rotviz::app
