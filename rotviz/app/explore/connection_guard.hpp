// SPDX-License-Identifier: MIT
#pragma once
/// How many of the explorer's connections are served at once. cpp-httplib's ThreadPool queues
/// connections without bound; this task queue runs `threads` at once with as many waiting, and
/// past that runs the connection on the accepting thread, which stops accepting until it ends
/// (the kernel's listen backlog holds the rest). Each connection is under the header deadline
/// once a thread serves it (pipelined_server.hpp).

#include <httplib.h>

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rotviz::app {

class ConnectionGuard : public httplib::TaskQueue {
 public:
  explicit ConnectionGuard(std::size_t threads);
  void enqueue(std::function<void()> connection) override;
  void shutdown() override;  ///< serves what waits, then joins the threads

 private:
  void work();

  const std::size_t cap_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> waiting_;
  bool stop_ = false;
  std::vector<std::thread> threads_;  // last: started once everything they use exists
};

}  // namespace rotviz::app
