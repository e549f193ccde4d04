// SPDX-License-Identifier: MIT
#include "rotviz/render/image/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace rotviz::render::image {

namespace {

std::atomic<unsigned long> g_temp_counter{0};

[[noreturn]] void fail(const std::filesystem::path& path, int error_number, const std::string& step) {
  throw FileWriteError("cannot write " + path.string() + ": " + std::strerror(error_number) + " (" +
                           step + ")",
                       path, error_number);
}

/// Owns the temporary: closes the descriptor and unlinks the file unless released after rename.
class TempFile {
 public:
  TempFile(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const std::filesystem::path& path() const { return path_; }
  /// close(2) can report a deferred write error (NFS, quota): it must be checked.
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }
  void mark_renamed() { renamed_ = true; }

 private:
  std::filesystem::path path_;
  int fd_;
  bool renamed_ = false;
};

}  // namespace

std::string temp_file_name(std::string_view name, std::string_view suffix) {
  // NAME_MAX is 255 bytes on every Linux file system: a long name is cut so that its temporary
  // still fits (a 249-byte figure name used to fail on its ".tmp.PID.N" alone).
  constexpr std::size_t kNameMax = 255;
  std::string_view kept = name;
  if (1 + name.size() + suffix.size() > kNameMax) kept = name.substr(0, kNameMax - 1 - suffix.size());
  std::string out = ".";
  out += kept;
  out += suffix;
  return out;
}

void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes,
                           Durability durability) {
  const std::filesystem::path name = path.filename();
  if (name.empty() || name == "." || name == "..") fail(path, EISDIR, "the path names a directory");
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";

  // A name of our own. It can exist already only if a killed process with our pid (a pid
  // recycled after a restart) left it: then the next counter value is tried.
  std::filesystem::path temp_path;
  int fd = -1;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string suffix = ".tmp." + std::to_string(::getpid()) + "." +
                               std::to_string(g_temp_counter.fetch_add(1, std::memory_order_relaxed));
    temp_path = dir / temp_file_name(name.native(), suffix);
    fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) break;
  }
  if (fd < 0) fail(path, errno, "creating " + temp_path.string());
  TempFile temp(temp_path, fd);

  const std::uint8_t* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(temp.fd(), p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, errno, "writing " + temp_path.string());
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (durability == Durability::flush_to_disk && ::fsync(temp.fd()) != 0)
    fail(path, errno, "fsync of " + temp_path.string());
  if (temp.close() != 0) fail(path, errno, "closing " + temp_path.string());
  // The callers check their targets before any work (rotviz/app/base/output_target.hpp); this is the
  // last guard: rename(2) would replace a device, FIFO or socket as well (a link is replaced itself).
  if (struct stat st {}; ::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
    fail(path, EEXIST, "it exists and is not a regular file");
  if (::rename(temp_path.c_str(), path.c_str()) != 0)
    fail(path, errno, "renaming " + temp_path.string());
  temp.mark_renamed();

  if (durability == Durability::flush_to_disk) {
    // Makes the rename itself durable. The file is already complete under its name; a failure
    // here is still reported, since the caller asked for durability.
    const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd < 0) fail(path, errno, "opening directory " + dir.string() + " for fsync");
    const int rc = ::fsync(dir_fd);
    const int fsync_errno = errno;
    ::close(dir_fd);
    // Some file systems do not support fsync on directories; that is not a write failure.
    if (rc != 0 && fsync_errno != EINVAL && fsync_errno != EROFS)
      fail(path, fsync_errno, "fsync of directory " + dir.string());
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           Durability durability) {
  write_file_atomically(
      path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
      durability);
}

}  // namespace rotviz::render::image
