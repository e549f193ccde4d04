// SPDX-License-Identifier: MIT
// The header deadline of the explorer's connections (header_deadline.hpp).
#include "rotviz/app/explore/header_deadline.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <fcntl.h>
#include <linux/tcp.h>  // TCP_INFO's tcpi_bytes_received (netinet/tcp.h's struct lacks it)
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <vector>

namespace rotviz::app {

struct HeaderDeadline::Connection {
  int fd = -1;        ///< our dup() of the connection's socket
  ino_t inode = 0;    ///< the socket's inode: what tells it from a later socket of the same number
  Clock::time_point since;
  std::uint64_t bytes_since = 0;  ///< bytes received when the clock last started
  bool in_handler = false;
  bool cut = false;
};

namespace {

thread_local std::shared_ptr<HeaderDeadline::Connection> current;

/// Bytes the kernel has received on `fd` so far (0 when it cannot tell).
std::uint64_t bytes_received(int fd) {
  tcp_info info{};
  socklen_t n = sizeof info;
  if (getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &n) != 0) return 0;
  return n >= offsetof(tcp_info, tcpi_bytes_received) + sizeof info.tcpi_bytes_received ? info.tcpi_bytes_received : 0;
}

int local_port(int fd) {
  sockaddr_storage a{};
  socklen_t n = sizeof a;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) != 0) return -1;
  if (a.ss_family == AF_INET) return ntohs(reinterpret_cast<const sockaddr_in*>(&a)->sin_port);
  if (a.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6*>(&a)->sin6_port);
  return -1;
}

bool connected(int fd) {
  sockaddr_storage a{};
  socklen_t n = sizeof a;
  return getpeername(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
}

struct Found {
  int fd;
  ino_t inode;
};

/// The connected sockets of `port` in this process: the server's connections (the listening
/// socket has no peer).
std::vector<Found> connection_sockets(int port) {
  std::vector<Found> found;
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return found;
  const int self = dirfd(dir);
  while (const dirent* e = readdir(dir)) {
    char* end = nullptr;
    const long fd = std::strtol(e->d_name, &end, 10);
    if (end == e->d_name || *end != '\0' || fd == self) continue;
    struct stat st {};
    if (fstat(static_cast<int>(fd), &st) != 0 || !S_ISSOCK(st.st_mode)) continue;
    if (local_port(static_cast<int>(fd)) != port || !connected(static_cast<int>(fd))) continue;
    found.push_back({static_cast<int>(fd), st.st_ino});
  }
  closedir(dir);
  return found;
}

}  // namespace

HeaderDeadline::HeaderDeadline(std::chrono::milliseconds limit) : limit_(limit), watchdog_([this] { watch(); }) {}

HeaderDeadline::~HeaderDeadline() {
  {
    std::unique_lock lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  watchdog_.join();
  for (const auto& c : live_) close(c->fd);
}

void HeaderDeadline::set_port(int port) {
  std::unique_lock lock(mutex_);
  port_ = port;
}

std::shared_ptr<HeaderDeadline::Connection> HeaderDeadline::adopt() {
  std::unique_lock lock(mutex_);
  if (port_ < 0) return nullptr;
  // Only this thread accepts connections, so the one new connection socket is the one just
  // accepted. Sockets already adopted are known by inode (their dup keeps the inode alive).
  std::set<ino_t> known = untracked_;
  for (const auto& c : live_) known.insert(c->inode);
  std::vector<Found> fresh;
  std::set<ino_t> present;
  for (const Found& f : connection_sockets(port_)) {
    present.insert(f.inode);
    if (known.count(f.inode) == 0) fresh.push_back(f);
  }
  std::set<ino_t> still;
  for (ino_t i : untracked_)
    if (present.count(i) != 0) still.insert(i);
  untracked_ = std::move(still);
  if (fresh.size() != 1) {
    for (const Found& f : fresh) untracked_.insert(f.inode);
    return nullptr;
  }
  auto c = std::make_shared<Connection>();
  c->fd = fcntl(fresh[0].fd, F_DUPFD_CLOEXEC, 0);
  if (c->fd < 0) return nullptr;
  c->inode = fresh[0].inode;
  c->since = Clock::now();
  c->bytes_since = bytes_received(c->fd);
  live_.push_back(c);
  changed_.notify_all();
  return c;
}

void HeaderDeadline::serve(const std::shared_ptr<Connection>& c) { current = c; }

void HeaderDeadline::request_started() {
  std::unique_lock lock(mutex_);
  if (current) current->in_handler = true;
}

void HeaderDeadline::response_done() {
  std::unique_lock lock(mutex_);
  if (!current) return;
  current->in_handler = false;
  current->since = Clock::now();
  current->bytes_since = bytes_received(current->fd);
}

void HeaderDeadline::finished(const std::shared_ptr<Connection>& c) {
  if (!c) return;
  std::unique_lock lock(mutex_);
  live_.remove(c);
  close(c->fd);
}

void HeaderDeadline::close_idle() {
  std::unique_lock lock(mutex_);
  for (const auto& c : live_) {
    // Idle: no byte of a next request yet. One half sent is left to finish (it is answered 503).
    if (c->in_handler || c->cut || bytes_received(c->fd) != c->bytes_since) continue;
    shutdown(c->fd, SHUT_RDWR);
    c->cut = true;
  }
}

std::uint64_t HeaderDeadline::cut() const {
  std::unique_lock lock(mutex_);
  return cut_;
}

void HeaderDeadline::watch() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    const auto now = Clock::now();
    auto next = now + limit_;
    for (const auto& c : live_) {
      if (c->in_handler || c->cut) continue;
      const auto due = c->since + limit_;
      if (due <= now || bytes_received(c->fd) - c->bytes_since > kMaxHeaderBytes) {
        shutdown(c->fd, SHUT_RDWR);  // httplib's read returns at once; it closes the connection
        c->cut = true;
        ++cut_;
      } else if (due < next) {
        next = due;
      }
    }
    if (!live_.empty()) next = std::min(next, now + kPoll);  // the byte counts are polled
    changed_.wait_until(lock, next);
  }
}

}  // namespace rotviz::app
