// SPDX-License-Identifier: MIT
#pragma once
/// Removing the temporary files a killed rotviz left behind.
///
/// Every file rotviz writes goes first to a hidden temporary in the same folder and is then
/// renamed into place (rotviz/render/image/atomic_file.hpp: ".<name>.tmp.<pid>.<counter>"; the video:
/// ".<stem>.tmp.<pid>.<ext>"). SIGKILL, an OOM kill or a power cut between the two leaves the
/// temporary behind. It never carries a final name, so nothing reads it, but it takes space and
/// would pile up over many killed runs, so `rotviz animate` removes such files from its folder
/// before it starts. A file is removed only when all of these hold:
///   - its name is exactly rotviz's pattern for a file rotviz writes there (a frame, a manifest,
///     or the --video target): nothing else in the folder is ever touched;
///   - the process that made it is gone: its pid is not a live process on this machine (or is
///     our own, before we wrote anything — a recycled pid after a restart);
///   - it has not been modified for kStaleAfter: a writer on another machine sharing the folder
///     (a Slurm array on a network file system, where pids mean nothing here) is still writing
///     or has just renamed it, and ffmpeg keeps its output's time fresh while it works.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string_view>

namespace rotviz::app {

inline constexpr std::chrono::seconds kStaleAfter{60};

namespace stale_detail {

/// "frame_0042.png", "manifest.json", "manifest.frames-2-6.json", "manifest.shard-1-of-3.json".
bool is_animation_output_name(std::string_view name);
/// The pid of a temporary ".<name>.tmp.<pid>.<counter>" of a file rotviz writes, or -1.
pid_t temp_file_pid(std::string_view file);
/// The pid of the video temporary ".<stem>.tmp.<pid><ext>" of `video` (animate_command.cpp), or -1.
pid_t video_temp_pid(std::string_view file, const std::filesystem::path& video);

}  // namespace stale_detail

/// Removes the stale temporaries (see above) of frames and manifests in `dir`, and those of
/// `video` (when given) in the video's folder. Returns how many went. Never throws; a file that
/// cannot be removed is left.
int remove_stale_temp_files(const std::filesystem::path& dir, const std::filesystem::path* video = nullptr);

}  // namespace rotviz::app
