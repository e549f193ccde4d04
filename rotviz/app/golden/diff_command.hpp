// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz diff EXPECTED ACTUAL [--max-delta N] [--max-pixels P%] [--out diff.png] [--json]`
///
/// Compares the decoded pixels of two PNGs (rotviz/render/image/compare.hpp) for users' own CI:
///   exit 0  within tolerance: at most P % of the pixels differ by more than N levels in a channel
///   exit 1  different
///   exit 2  error: a missing or unreadable file, not a PNG, a truncated PNG, different sizes, a
///           bad flag value, or a diff image that cannot be written. Every error is one line on
///           stderr, `rotviz: error: diff: <what> (<path or value>)`, and never exit 1, so that a
///           script can trust 1 to mean "the images differ".
/// The defaults (N = 0, P = 0) ask for identical pixels. --out writes the diff image (a faded copy
/// of EXPECTED with the differing pixels in magenta) atomically, whatever the result.
/// --json prints one object: identical, within_tolerance, max_delta (the largest seen), pixels_over,
/// share (pixels_over / pixel count, a fraction, not a percentage), rms, width, height.
/// --max-rms R also requires the RMS difference (rotviz/render/image/image_rms.hpp) to be ≤ R.
/// With folders or --hashes it compares folders instead: rotviz/app/golden/folder_diff_command.hpp.

#include <optional>
#include <string>

namespace rotviz::app {

struct DiffOptions {
  std::string expected;
  std::string actual;
  std::string max_delta = "0";   ///< as typed: an integer 0–255
  std::string max_pixels = "0";  ///< as typed: a percentage 0–100, with or without "%"
  std::optional<std::string> out;
  bool json = false;
  // Folder and hash modes, and --max-rms for both (rotviz/app/golden/folder_diff_command.hpp).
  std::optional<std::string> max_rms;  ///< as typed: a number 0–255
  std::optional<std::string> hashes, report, junit;
  bool all = false, allow_extra = false;
};

/// Runs the comparison, prints the result (stdout) or the error (stderr), returns the exit code.
int run_diff(const DiffOptions& options);

}  // namespace rotviz::app
