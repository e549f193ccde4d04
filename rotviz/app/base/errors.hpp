// SPDX-License-Identifier: MIT
#pragma once
/// The two ways a rotviz command fails, and the exit codes users' scripts can rely on
/// (docs/reference/exit-codes.md; tests/cli/bad_input_catalogue_test.cpp checks every class).
///   0  success (for `diff`: within tolerance)
///   1  a failure of the environment: an output that cannot be written (a read-only or missing
///      permission folder, a full disk, a file-size limit), too little memory, ffmpeg missing or
///      failing; for `diff`: the images differ
///   2  bad input: a flag, a number, a scene file, a mesh, a PNG that is not one, a limit exceeded
///      (rotviz/app/base/limits.hpp), an environment variable ROTVIZ_MAX_* that is not a number
///   130, 143  `animate` stopped by SIGINT, SIGTERM
/// Every failure prints exactly one line on stderr, "rotviz: error: <what>", naming the flag, or
/// the file, line and key.

#include <stdexcept>
#include <string>
#include <string_view>

#include "rotviz/text/utf8.hpp"

namespace rotviz::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// The user's input is wrong; what() is one line naming the flag, file, line or key.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The input was fine but the environment failed us (I/O, a missing tool).
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `text` as one line: each run of line breaks becomes "; ", trailing space and breaks are dropped,
/// other control characters become '?' (a library's or a child's message may hold any of them).
inline std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n' || c == '\r') {
      while (i + 1 < text.size() && (text[i + 1] == '\n' || text[i + 1] == '\r')) ++i;
      while (!out.empty() && out.back() == ' ') out.pop_back();
      if (i + 1 < text.size() && !out.empty()) out += "; ";
    } else if (c < 0x20 || c == 0x7f) {
      out += c == '\t' ? ' ' : '?';
    } else {
      out += static_cast<char>(c);
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  // Quoted input (a path, an argument) can be any length: a 131 KB argument was once repeated
  // whole. Every run of more than 200 bytes without a space is cut to its first 160.
  constexpr std::size_t kLongWord = 200, kKept = 160;
  if (out.size() <= kLongWord) return out;
  std::string cut;
  for (std::size_t i = 0; i < out.size();) {
    std::size_t end = out.find(' ', i);
    if (end == std::string::npos) end = out.size();
    cut += rotviz::text::shortened(std::string_view(out).substr(i, end - i), kLongWord, kKept);
    if (end < out.size()) cut += ' ';
    i = end + 1;
  }
  return cut;
}

}  // namespace rotviz::app
