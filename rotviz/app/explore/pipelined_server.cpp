// SPDX-License-Identifier: MIT
// One buffered stream per connection (pipelined_server.hpp).
#include "rotviz/app/explore/pipelined_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace rotviz::app {
namespace {

/// poll(2) for `events` up to `timeout`; true when the socket is ready (or failed: the read or
/// write that follows reports it).
bool ready(int fd, short events, std::chrono::microseconds timeout) {
  pollfd p{fd, events, 0};
  const auto ms = static_cast<int>(std::max<std::int64_t>(0, (timeout.count() + 999) / 1000));
  for (;;) {
    const int n = ::poll(&p, 1, ms);
    if (n < 0 && errno == EINTR) continue;
    return n > 0;
  }
}

void ip_and_port(const sockaddr_storage& a, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = "";
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  ip = text;
}

/// httplib's SocketStream, kept for the whole connection: its read-ahead buffer holds the
/// requests a client sent beyond the one being served.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(int fd, std::chrono::microseconds read_timeout, std::chrono::microseconds write_timeout)
      : fd_(fd), read_timeout_(read_timeout), write_timeout_(write_timeout) {}

  bool buffered() const { return at_ < end_; }

  bool is_readable() const override { return buffered() || ready(fd_, POLLIN, read_timeout_); }
  bool is_writable() const override { return ready(fd_, POLLOUT, write_timeout_); }

  ssize_t read(char* ptr, std::size_t size) override {
    if (buffered()) {
      const std::size_t n = std::min(size, end_ - at_);
      std::memcpy(ptr, buffer_.data() + at_, n);
      at_ += n;
      return static_cast<ssize_t>(n);
    }
    if (!ready(fd_, POLLIN, read_timeout_)) return -1;
    if (size >= buffer_.size()) return receive(ptr, size);  // a large read needs no read-ahead
    const ssize_t got = receive(buffer_.data(), buffer_.size());
    if (got <= 0) return got;
    at_ = 0;
    end_ = static_cast<std::size_t>(got);
    return read(ptr, size);
  }

  ssize_t write(const char* ptr, std::size_t size) override {
    if (!is_writable()) return -1;
    for (;;) {
      const ssize_t n = ::send(fd_, ptr, size, MSG_NOSIGNAL);  // a client that left: EPIPE, not SIGPIPE
      if (n < 0 && errno == EINTR) continue;
      return n;
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t n = sizeof a;
    if (::getpeername(fd_, reinterpret_cast<sockaddr*>(&a), &n) == 0) ip_and_port(a, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t n = sizeof a;
    if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n) == 0) ip_and_port(a, ip, port);
  }
  socket_t socket() const override { return fd_; }

 private:
  ssize_t receive(char* ptr, std::size_t size) {
    for (;;) {
      const ssize_t n = ::recv(fd_, ptr, size, 0);
      if (n < 0 && errno == EINTR) continue;
      return n;
    }
  }

  const int fd_;
  const std::chrono::microseconds read_timeout_, write_timeout_;
  std::array<char, 4096> buffer_{};
  std::size_t at_ = 0, end_ = 0;
};

std::chrono::microseconds duration(time_t sec, time_t usec) {
  return std::chrono::seconds(sec) + std::chrono::microseconds(usec);
}

}  // namespace

bool PipelinedServer::next_request_comes(socket_t sock) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(keep_alive_timeout_sec_);
  while (svr_sock_ != INVALID_SOCKET) {
    if (ready(sock, POLLIN, std::chrono::milliseconds(50))) return true;
    if (std::chrono::steady_clock::now() >= until) return false;
  }
  return false;  // the server stops
}

bool PipelinedServer::process_and_close_socket(socket_t sock) {
  const auto connection = deadline_.adopt(sock);
  HeaderDeadline::serve(connection);
  ConnectionStream stream(sock, duration(read_timeout_sec_, read_timeout_usec_),
                          duration(write_timeout_sec_, write_timeout_usec_));
  bool ok = false;
  for (std::size_t left = keep_alive_max_count_; left > 0 && svr_sock_ != INVALID_SOCKET; --left) {
    // A request already read ahead is served at once; else wait for the client's next one.
    if (!stream.buffered() && !next_request_comes(sock)) break;
    bool closed = false;
    ok = process_request(stream, left == 1, closed, nullptr);
    if (!ok || closed) break;
  }
  HeaderDeadline::serve(nullptr);
  deadline_.finished(connection);
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace rotviz::app
