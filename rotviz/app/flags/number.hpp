// SPDX-License-Identifier: MIT
#pragma once
/// One number grammar for every numeric flag. CLI11 converts a flag's text to an int
/// or a double by its own rules: it took `--fps 0x10` (hex, which `analyze` rejects) and an empty
/// `--width ''` (leaving the default). These validators run before that conversion and accept
/// exactly what rotviz/app/base/number_parsing.hpp accepts: a whole decimal number for integer flags,
/// a finite decimal number for the others; anything else is a usage error (exit 2) naming the flag.

#include <CLI/CLI.hpp>

#include <string>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/app/base/output_target.hpp"

namespace rotviz::app {

/// [+-]digits, nothing else.
inline CLI::Validator decimal_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
        const bool digits = i < text.size() && text.find_first_not_of("0123456789", i) == std::string::npos;
        return digits ? std::string() : "must be a whole decimal number, got \"" + cut_for_message(text, 60) + "\"";
      },
      "INT");
}

/// A finite decimal number as parse_number reads it.
inline CLI::Validator decimal_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parse_number(text, "value");
          return {};
        } catch (const UsageError&) {
          return "must be a finite decimal number, got \"" + cut_for_message(text, 60) + "\"";
        }
      },
      "NUMBER");
}

}  // namespace rotviz::app
