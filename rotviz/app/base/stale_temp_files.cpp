// SPDX-License-Identifier: MIT
#include "rotviz/app/base/stale_temp_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <string>

namespace rotviz::app {

namespace stale_detail {

static bool all_digits(std::string_view s) {
  if (s.empty() || s.size() > 10) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

/// "frame_0042.png", "manifest.json", "manifest.frames-2-6.json", "manifest.shard-1-of-3.json".
bool is_animation_output_name(std::string_view name) {
  if (name.starts_with("frame_") && name.ends_with(".png")) {
    return all_digits(name.substr(6, name.size() - 6 - 4));
  }
  if (name == "manifest.json") return true;
  if (name.starts_with("manifest.") && name.ends_with(".json") && name.size() > 14) {
    for (const char c : name.substr(9, name.size() - 9 - 5)) {
      const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || c == '-' || c == '.';
      if (!ok) return false;
    }
    return true;
  }
  return false;
}

/// The pid of a temporary ".<name>.tmp.<pid>.<counter>" of a file rotviz writes, or -1.
pid_t temp_file_pid(std::string_view file) {
  if (!file.starts_with('.')) return -1;
  const auto tmp = file.rfind(".tmp.");
  if (tmp == std::string_view::npos || tmp < 2) return -1;
  if (!is_animation_output_name(file.substr(1, tmp - 1))) return -1;
  const std::string_view rest = file.substr(tmp + 5);  // "<pid>.<counter>"
  const auto dot = rest.find('.');
  if (dot == std::string_view::npos || !all_digits(rest.substr(0, dot)) || !all_digits(rest.substr(dot + 1))) return -1;
  return static_cast<pid_t>(std::stol(std::string(rest.substr(0, dot))));
}

/// The pid of the video temporary ".<stem>.tmp.<pid><ext>" of `video` (animate_command.cpp), or -1.
pid_t video_temp_pid(std::string_view file, const std::filesystem::path& video) {
  const std::string prefix = "." + video.stem().string() + ".tmp.";
  const std::string ext = video.extension().string();
  if (ext.empty() || !file.starts_with(prefix) || !file.ends_with(ext)) return -1;
  const std::string_view pid = file.substr(prefix.size(), file.size() - prefix.size() - ext.size());
  return all_digits(pid) ? static_cast<pid_t>(std::stol(std::string(pid))) : -1;
}

static bool process_is_gone(pid_t pid) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return true;  // not ours: we have not written anything yet
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

}  // namespace stale_detail

/// Removes the stale temporaries (see above) of frames and manifests in `dir`, and those of
/// `video` (when given) in the video's folder. Returns how many went. Never throws; a file that
/// cannot be removed is left.
int remove_stale_temp_files(const std::filesystem::path& dir, const std::filesystem::path* video) {
  namespace fs = std::filesystem;
  int removed = 0;
  const auto now = fs::file_time_type::clock::now();
  const auto sweep = [&](const fs::path& folder, auto&& pid_of) {
    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec);
    for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const pid_t pid = pid_of(name);
      if (pid < 0) continue;
      std::error_code entry_ec;
      if (it->is_symlink(entry_ec) || !it->is_regular_file(entry_ec) || entry_ec) continue;  // never a folder or a link
      const auto modified = fs::last_write_time(it->path(), entry_ec);
      if (entry_ec || now - modified < kStaleAfter) continue;
      if (!stale_detail::process_is_gone(pid)) continue;
      if (fs::remove(it->path(), entry_ec) && !entry_ec) ++removed;
    }
  };
  sweep(dir, [](const std::string& name) { return stale_detail::temp_file_pid(name); });
  if (video != nullptr) {
    sweep(video->parent_path(), [&](const std::string& name) { return stale_detail::video_temp_pid(name, *video); });
  }
  return removed;
}

}  // namespace rotviz::app
