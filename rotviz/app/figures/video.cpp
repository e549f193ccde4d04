// SPDX-License-Identifier: MIT
// The ffmpeg child of `rotviz animate --video` (video.hpp).
#include "rotviz/app/figures/video.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "rotviz/app/base/child_process.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/output_target.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;

std::optional<fs::path> find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const auto colon = rest.find(':');
    const fs::path dir(std::string(rest.substr(0, colon)));
    if (!dir.empty()) {
      const fs::path candidate = dir / name;
      if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    }
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

int ffmpeg_stall_seconds() {
  const char* text = std::getenv("ROTVIZ_FFMPEG_STALL_SECONDS");
  if (text == nullptr) return 60;
  const std::string_view s(text);
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 1 || v > 86400) {
    throw UsageError("ROTVIZ_FFMPEG_STALL_SECONDS=" + cut_for_message(s) +
                     ": must be a whole number of seconds in 1..86400 (unset it for the default 60)");
  }
  return v;
}

int make_ffmpeg_video(const FfmpegVideo& v, const std::atomic<int>& stop_signal, bool quiet) {
  const fs::path& out = v.out;
  const std::string video_ext = out.extension().string();
  const fs::path tmp = out.parent_path() / render::image::temp_file_name(out.stem().native(), ".tmp." + std::to_string(getpid()) + video_ext);
  char fps_text[32];
  std::snprintf(fps_text, sizeof fps_text, "%g", v.fps);
  std::vector<std::string> args{v.ffmpeg.string(), "-nostdin", "-y", "-loglevel", "error", "-framerate", fps_text,
                                "-start_number", "0", "-i", (v.frames / ("frame_%0" + std::to_string(v.digits) + "d.png")).string(),
                                "-frames:v", std::to_string(v.frame_count), "-progress", "pipe:1", "-nostats"};
  if (video_ext == ".mp4") {
    // yuv420p needs even sides: pad an odd width or height by one pixel.
    args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                             "-movflags", "+faststart"});
  } else {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
  }
  args.push_back(tmp.string());
  std::error_code ec;
  // ffmpeg's stdout carries its -progress reports: a sign of life for the stall time.
  const ChildResult ran = run_program(args, {.read_stdout = true, .own_group = true, .stop_signal = &stop_signal,
                                             .stall_seconds = ffmpeg_stall_seconds()});
  std::string ffmpeg_errors = ran.errors;
  const int status = ran.status;
  if (ran.stopped_by != 0) {
    fs::remove(tmp, ec);
    std::fprintf(stderr, "rotviz: stopped by %s while ffmpeg made %s: the frames are complete, no video was written\n",
                 ran.stopped_by == SIGINT ? "SIGINT" : "SIGTERM", out.c_str());
    return 128 + ran.stopped_by;
  }
  if (ran.stalled) {
    fs::remove(tmp, ec);
    throw EnvironmentError("--video: ffmpeg reported no progress for " + std::to_string(ffmpeg_stall_seconds()) +
                           " s making " + out.string() + " and was stopped (ROTVIZ_FFMPEG_STALL_SECONDS sets the time)");
  }
  if (status != 0) {
    fs::remove(tmp, ec);
    while (!ffmpeg_errors.empty() && std::isspace(static_cast<unsigned char>(ffmpeg_errors.back()))) ffmpeg_errors.pop_back();
    const std::string last = text::shortened(std::string_view(ffmpeg_errors).substr(ffmpeg_errors.find_last_of('\n') + 1), 300, 280);
    throw EnvironmentError("--video: ffmpeg failed (exit status " + std::to_string(status) + ") making " + out.string() +
                           (last.empty() ? "" : ": " + last));
  }
  if (struct stat st {}; ::lstat(out.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
    fs::remove(tmp, ec);
    throw UsageError("--video: " + out.string() + " appeared while ffmpeg ran and is not a regular file; not replaced");
  }
  fs::rename(tmp, out, ec);
  if (ec) throw EnvironmentError("--video: cannot move the video to " + out.string() + ": " + ec.message());
  if (!quiet) std::fprintf(stderr, "rotviz: wrote %s\n", out.c_str());
  return 0;
}

}  // namespace rotviz::app
