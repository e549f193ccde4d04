// SPDX-License-Identifier: MIT
// The ffmpeg child of `rotviz animate --video` (video.hpp).
#include "rotviz/app/figures/video.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/output_target.hpp"
#include "rotviz/render/image/atomic_file.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

/// What run_program saw.
struct ProgramResult {
  int status = 0;        ///< exit status; 128 + signal when killed
  int stopped_by = 0;    ///< SIGINT/SIGTERM that made us stop it, else 0
  bool stalled = false;  ///< stopped for reporting nothing for the stall time
};

/// Runs argv (no shell). Its stderr is collected (the last 16 KB) into `errors` instead of
/// passed through, so that a failure is still one line of rotviz's, which quotes the program's
/// last line; its stdout carries ffmpeg's `-progress` reports. Every 100 ms it looks at
/// `stop_signal`: SIGINT/SIGTERM stop the program at once (SIGTERM, SIGKILL after 1 s), as does
/// `stall_seconds` without a byte from it (without it, a hung ffmpeg hung rotviz for good).
ProgramResult run_program(const std::vector<std::string>& args, std::string& errors, int stall_seconds,
                          const std::atomic<int>& stop_signal) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int err_pipe[2], out_pipe[2];
  if (pipe2(err_pipe, O_CLOEXEC) != 0) throw EnvironmentError("cannot start " + args[0] + " (pipe failed)");
  if (pipe2(out_pipe, O_CLOEXEC) != 0) throw EnvironmentError("cannot start " + args[0] + " (pipe failed)");
  const pid_t pid = fork();
  if (pid < 0) throw EnvironmentError("cannot start " + args[0] + " (fork failed)");
  if (pid == 0) {
    dup2(err_pipe[1], STDERR_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    setpgid(0, 0);  // its own group: stopping it stops whatever it started too
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(err_pipe[1]);
  close(out_pipe[1]);
  ProgramResult result;
  setpgid(pid, pid);  // (also here: no race with the child's own call)
  const auto stop = [&] {
    kill(-pid, SIGTERM);
    for (int k = 0; k < 100; ++k) {  // 1 s to exit, then SIGKILL
      if (waitpid(pid, nullptr, WNOHANG) == pid) {
        kill(-pid, SIGKILL);  // what it left running in its group
        return;
      }
      usleep(10000);
    }
    kill(-pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  };
  pollfd fds[2] = {{err_pipe[0], POLLIN, 0}, {out_pipe[0], POLLIN, 0}};
  int open_pipes = 2;
  auto last_heard = Clock::now();
  char buffer[4096];
  while (open_pipes > 0) {
    if (const int sig = stop_signal.load(); sig != 0) {
      result.stopped_by = sig;
      break;
    }
    if (Clock::now() - last_heard > std::chrono::seconds(stall_seconds)) {
      result.stalled = true;
      break;
    }
    const int ready = poll(fds, 2, 100);
    if (ready < 0 && errno != EINTR) break;
    for (pollfd& p : fds) {
      if (p.fd < 0 || (p.revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      const ssize_t got = read(p.fd, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        close(p.fd);
        p.fd = -1;
        --open_pipes;
        continue;
      }
      last_heard = Clock::now();
      if (p.fd == err_pipe[0]) {
        errors.append(buffer, static_cast<std::size_t>(got));
        if (errors.size() > 16384) errors.erase(0, errors.size() - 16384);
      }
    }
  }
  for (const pollfd& p : fds) {
    if (p.fd >= 0) close(p.fd);
  }
  if (result.stopped_by != 0 || result.stalled) {
    stop();
    result.status = 128 + SIGTERM;
    return result;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw EnvironmentError("waiting for " + args[0] + " failed");
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}


}  // namespace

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
  const fs::path tmp = out.parent_path() / render::temp_file_name(out.stem().native(), ".tmp." + std::to_string(getpid()) + video_ext);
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
  std::string ffmpeg_errors;
  std::error_code ec;
  const ProgramResult ran = run_program(args, ffmpeg_errors, ffmpeg_stall_seconds(), stop_signal);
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
    const std::string last = ffmpeg_errors.substr(ffmpeg_errors.find_last_of('\n') + 1).substr(0, 300);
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
