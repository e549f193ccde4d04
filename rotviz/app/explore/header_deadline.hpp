// SPDX-License-Identifier: MIT
#pragma once
/// A deadline for a request's header block on the explorer's connections (slowloris).
///
/// WORKAROUND(cpp-httplib 0.11): httplib times out each read of a connection, not a whole request: a
/// client that sends a header byte every few seconds holds a connection thread for as long as it
/// likes, and enough of them hold every thread. httplib shows a handler neither the socket of a
/// connection nor the moment a request begins, so this watches from the side:
/// - on the connection's thread, before its first request, adopt() takes its socket
///   (pipelined_server.hpp hands it over and closes it only after finished());
/// - request_started() (httplib's pre-routing handler: the header has been read) stops the clock
///   while a handler runs, response_done() (httplib's logger) starts it again for the next
///   request of a keep-alive connection;
/// - a watchdog thread shuts down (shutdown(2)) every connection whose clock has run past the
///   limit, which ends httplib's read at once and frees the thread.
/// The same watchdog caps a header block in total: httplib limits each line (8 KiB), not their
/// number, so it reads the kernel's count of bytes received (TCP_INFO) and shuts down a
/// connection that has sent more than kMaxHeaderBytes since its previous response ended.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <thread>

namespace rotviz::app {

class HeaderDeadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// `limit`: from the connection's start, or the end of its previous response, to the end of
  /// its next request's header block (this includes the keep-alive wait for that request).
  explicit HeaderDeadline(std::chrono::milliseconds limit);
  static constexpr std::uint64_t kMaxHeaderBytes = 64 * 1024;
  static constexpr std::chrono::milliseconds kPoll{20};  ///< how often the byte counts are read
  ~HeaderDeadline();  ///< stops the watchdog
  HeaderDeadline(const HeaderDeadline&) = delete;
  HeaderDeadline& operator=(const HeaderDeadline&) = delete;

  struct Connection;
  /// On the connection's thread, before its first request: puts socket `fd` under the deadline
  /// until finished() (the caller closes `fd` only after that).
  std::shared_ptr<Connection> adopt(int fd);
  /// On the connection's thread: `c` is the one it serves now (null: none), for the two below.
  static void serve(const std::shared_ptr<Connection>& c);
  void request_started();
  void response_done();
  /// The connection has ended (its thread returned from httplib).
  void finished(const std::shared_ptr<Connection>& c);

  /// Shuts down every idle connection (waiting for a next request that has not begun): the
  /// server stops, and a browser's keep-alive connection would hold that up for seconds.
  void close_idle();

  std::uint64_t cut() const;  ///< connections shut down for running past the limit or the byte cap

 private:
  void watch();

  const std::chrono::milliseconds limit_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::list<std::shared_ptr<Connection>> live_;
  std::uint64_t cut_ = 0;
  bool stopping_ = false;
  std::thread watchdog_;  // last: started once everything it uses exists
};

}  // namespace rotviz::app
