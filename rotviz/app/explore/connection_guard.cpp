// SPDX-License-Identifier: MIT
// The explorer's bounded connection threads (connection_guard.hpp).
#include "rotviz/app/explore/connection_guard.hpp"

#include <utility>

namespace rotviz::app {

ConnectionGuard::ConnectionGuard(std::size_t threads) : cap_(threads) {
  for (std::size_t i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

void ConnectionGuard::enqueue(std::function<void()> connection) {
  {
    std::unique_lock lock(mutex_);
    if (waiting_.size() < cap_) {
      waiting_.push_back(std::move(connection));
      changed_.notify_one();
      return;
    }
  }
  connection();  // backpressure: the accepting thread serves it, accepting nothing meanwhile
}

void ConnectionGuard::shutdown() {
  {
    std::unique_lock lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (auto& t : threads_) t.join();
}

void ConnectionGuard::work() {
  for (;;) {
    std::function<void()> connection;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return stop_ || !waiting_.empty(); });
      if (waiting_.empty()) return;
      connection = std::move(waiting_.front());
      waiting_.pop_front();
    }
    connection();
  }
}

}  // namespace rotviz::app
