// SPDX-License-Identifier: MIT
#pragma once
/// The checks every output path passes before any work: `render -o`, the frames,
/// manifest and `--video` of `animate`, `diff --out`.
///
/// - An empty path, a path longer than PATH_MAX or a component longer than NAME_MAX is bad input
///   (exit 2), not a raw "File name too long" after the work.
/// - A target that exists must be a regular file: rotviz writes through a temporary renamed over
///   the target (rotviz/render/image/atomic_file.hpp), which as root would replace /dev/null, a
///   FIFO or a socket with a PNG. A folder is refused the same way.
/// - A symbolic link as the target is replaced by the new file, as `mv` and every atomic writer do:
///   the link goes, the file it pointed to is never touched (so an output can never write through a
///   link into a place the path does not name).
/// - A target that is the same file (device and inode, so also a hard link) as an input of the
///   same run — the scene, its mesh, a PNG `diff` compares — is refused: it would be destroyed.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rotviz::app {

/// A file this run reads, identified as the kernel does.
struct InputFile {
  std::filesystem::path path;
  dev_t device = 0;
  ino_t inode = 0;
};

/// The identity of an open file `fd` read as `path`.
InputFile input_file_of(int fd, const std::filesystem::path& path);

/// `path`'s identity (following links), appended to `inputs` when it exists.
void add_input_file(std::vector<InputFile>& inputs, const std::filesystem::path& path);

/// Throws UsageError "<flag>: …" when `path` is empty or too long for the system.
void check_path_length(const std::filesystem::path& path, std::string_view flag);

/// Throws UsageError "<flag>: <path> …" when `target` may not be written (see above).
void check_output_target(const std::filesystem::path& target, std::string_view flag,
                         const std::vector<InputFile>& inputs);

/// `text` cut to at most `max_bytes` (at a UTF-8 boundary) with "…" and its full length, for
/// quoting user input in a one-line message.
std::string cut_for_message(std::string_view text, std::size_t max_bytes = 120);

}  // namespace rotviz::app
