// SPDX-License-Identifier: MIT
#pragma once
/// Writing a file so that it is either absent/old or complete, never truncated.
///
/// write_file_atomically(path, bytes): a temporary file in the same directory as `path`
/// (".<name>.tmp.<pid>.<counter>", the name cut short when the whole would pass 255 bytes; created with O_EXCL, so concurrent writers never share one),
/// write all bytes, fsync, close, rename over `path`, then fsync the directory. rename(2) within
/// one file system is atomic: a reader, a crash, SIGKILL or a full disk leaves either the old
/// file or the new complete one. On any failure the temporary is removed and FileWriteError is
/// thrown; the previous file at `path`, if any, is untouched.
///
/// After SIGKILL or power loss between create and rename a hidden ".<name>.tmp.*" file may remain;
/// it never carries the final name, so `--resume` and readers of `path` never see it.
///
/// Permissions of a new file are 0666 & ~umask, like any ordinary file (not mkstemp's 0600);
/// replacing a file does not keep its old mode.

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace rotviz::render::image {

/// what(): "cannot write <path>: <strerror> (<step>)", e.g.
/// "cannot write out/fig.png: Permission denied (creating out/.fig.png.tmp.4242.0)".
class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(const std::string& what, std::filesystem::path path, int error_number)
      : std::runtime_error(what), path_(std::move(path)), errno_(error_number) {}
  const std::filesystem::path& path() const { return path_; }
  /// errno of the failing call (EACCES, ENOSPC, EFBIG, ENOENT, …), so callers can classify it.
  int error_number() const { return errno_; }

 private:
  std::filesystem::path path_;
  int errno_;
};

enum class Durability {
  /// fsync the file before rename and the directory after it: complete after power loss too.
  flush_to_disk,
  /// Skip both fsyncs: still atomic against crashes and kills of this process, SIGKILL included
  /// (the page cache survives them), not against power loss or a kernel crash. For animation
  /// frames: measured here (ext4 on a virtual disk) the two fsyncs cost ~13 ms per file against
  /// ~1 ms without, half of a 25 ms frame budget at 40 frames/s.
  process_crash_only,
};

void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes,
                           Durability durability = Durability::flush_to_disk);

/// "." + name + suffix, with `name` cut so that the whole fits in a file name (255 bytes): the
/// temporary of a long target name ("A…A.png" of 249 bytes) stays creatable.
std::string temp_file_name(std::string_view name, std::string_view suffix);

/// Convenience overload for text (manifests, JSON).
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           Durability durability = Durability::flush_to_disk);

}  // namespace rotviz::render::image
