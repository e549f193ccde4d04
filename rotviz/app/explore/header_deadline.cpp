// SPDX-License-Identifier: MIT
// The header deadline of the explorer's connections (header_deadline.hpp).
#include "rotviz/app/explore/header_deadline.hpp"

#include <linux/tcp.h>  // TCP_INFO's tcpi_bytes_received (netinet/tcp.h's struct lacks it)
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstddef>

namespace rotviz::app {

struct HeaderDeadline::Connection {
  int fd = -1;  ///< the connection's socket: closed only after finished()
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

}  // namespace

HeaderDeadline::HeaderDeadline(std::chrono::milliseconds limit) : limit_(limit), watchdog_([this] { watch(); }) {}

HeaderDeadline::~HeaderDeadline() {
  {
    std::unique_lock lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  watchdog_.join();
}

std::shared_ptr<HeaderDeadline::Connection> HeaderDeadline::adopt(int fd) {
  auto c = std::make_shared<Connection>();
  c->fd = fd;
  c->since = Clock::now();
  c->bytes_since = bytes_received(c->fd);
  std::unique_lock lock(mutex_);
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
