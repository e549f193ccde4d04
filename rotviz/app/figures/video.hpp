// SPDX-License-Identifier: MIT
// `rotviz animate --video out.mp4|out.gif`: the finished frames through ffmpeg, run as a child that
// is stopped on SIGINT/SIGTERM or when it stalls, into a temporary file renamed only when complete.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

namespace rotviz::app {

/// The executable `name` on PATH, or nullopt.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

/// How long ffmpeg may go without reporting progress before it counts as stalled: 60 s, or
/// ROTVIZ_FFMPEG_STALL_SECONDS (a whole number 1..86400; a bad value is a UsageError).
int ffmpeg_stall_seconds();

/// One video from the frames frame_0…N-1 in `frames`.
struct FfmpegVideo {
  std::filesystem::path ffmpeg;  ///< the program (find_on_path)
  std::filesystem::path frames;  ///< the frames' folder
  int digits = 4;                ///< of the frame numbers in frame_NNNN.png
  int frame_count = 0;
  double fps = 30;
  std::filesystem::path out;     ///< .mp4 (H.264) or .gif
};

/// Makes `v.out`; returns 0, or 128 + the signal when `stop_signal` became non-zero while ffmpeg ran
/// (no video is left then). Throws EnvironmentError when ffmpeg fails or stalls.
int make_ffmpeg_video(const FfmpegVideo& v, const std::atomic<int>& stop_signal, bool quiet);

}  // namespace rotviz::app
