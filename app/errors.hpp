#pragma once
/// The two ways a rotviz command fails, and the exit codes users' scripts can rely on.
///   0  success (for `diff`: within tolerance)
///   1  a failure of the environment (unwritable output, missing ffmpeg…); for `diff`: images differ
///   2  bad input (a flag, a number, a scene file, a PNG that is not one)

#include <stdexcept>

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

}  // namespace rotviz::app
