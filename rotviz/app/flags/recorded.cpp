// SPDX-License-Identifier: MIT
#include "rotviz/app/flags/recorded.hpp"

#include <utility>

namespace rotviz::app {
namespace {

std::string printable(std::string_view arg) {
  std::string out;
  for (const char c : arg) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

/// `--name=value` with the value single-quoted when a shell would split or unescape it.
std::string quoted(const std::string& arg) {
  const auto eq = arg.find('=');
  const std::string_view value = eq == std::string::npos ? std::string_view() : std::string_view(arg).substr(eq + 1);
  if (value.find_first_of(" '\"\\") == std::string_view::npos) return arg;
  std::string out = arg.substr(0, eq + 1) + "'";
  for (const char c : value) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string record_flags(const std::vector<std::string>& args) {
  std::string line;
  for (const auto& a : args) {
    if (!line.empty()) line += ' ';
    line += quoted(printable(a));
  }
  return line;
}

std::vector<std::string> split_recorded_flags(std::string_view line) {
  std::vector<std::string> args;
  std::string current;
  bool in_word = false, in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '\'') in_quotes = false;
      else current += c;
    } else if (c == '\'') {
      in_quotes = in_word = true;
    } else if (c == '\\' && i + 1 < line.size()) {
      current += line[++i];
      in_word = true;
    } else if (c == ' ') {
      if (in_word) args.push_back(std::exchange(current, {}));
      in_word = false;
    } else {
      current += c;
      in_word = true;
    }
  }
  if (in_word) args.push_back(current);
  return args;
}

}  // namespace rotviz::app
