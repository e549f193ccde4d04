// SPDX-License-Identifier: MIT
// The explorer's newest-state-wins render queue (render_queue.hpp).
#include "rotviz/app/explore/render_queue.hpp"

#include <utility>

namespace rotviz::app {

std::optional<RenderQueue::Ticket> RenderQueue::submit(ExploreState state) {
  std::unique_lock lock(mutex_);
  if (stopping_) throw Stopping{};  // stop() has answered the queue for the last time
  auto job = std::make_shared<Job>();
  if (state.client.empty()) {
    job->key = "#" + std::to_string(++anonymous_);
  } else {
    auto it = newest_seq_.find(state.client);
    if (it != newest_seq_.end() && state.seq < it->second) {
      ++superseded_;
      return std::nullopt;
    }
    if (it == newest_seq_.end()) {
      // Forget old clients: no stale request is drawn then, only not dropped.
      if (newest_seq_.size() >= kMaxClients) newest_seq_.clear();
      newest_seq_.emplace(state.client, state.seq);
    } else {
      it->second = state.seq;
    }
    job->key = state.client;
    for (auto w = waiting_.begin(); w != waiting_.end(); ++w) {
      if ((*w)->key == job->key) {  // a newer state of the same client: the old one goes
        (*w)->done.set_value(nullptr);
        ++superseded_;
        waiting_.erase(w);
        break;
      }
    }
  }
  if (waiting_.size() >= kMaxWaiting) {
    ++busy_;
    throw Full{};
  }
  job->state = std::move(state);
  Ticket ticket = job->done.get_future();
  waiting_.push_back(std::move(job));
  changed_.notify_one();
  return ticket;
}

std::shared_ptr<RenderQueue::Job> RenderQueue::take() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
  if (stopping_) return nullptr;
  auto job = std::move(waiting_.front());
  waiting_.pop_front();
  return job;
}

void RenderQueue::stop() {
  std::unique_lock lock(mutex_);
  stopping_ = true;
  for (auto& j : waiting_) j->done.set_exception(std::make_exception_ptr(Stopping{}));
  waiting_.clear();
  changed_.notify_all();
}

bool RenderQueue::stopping() const {
  std::unique_lock lock(mutex_);
  return stopping_;
}

std::uint64_t RenderQueue::superseded() const {
  std::unique_lock lock(mutex_);
  return superseded_;
}

std::uint64_t RenderQueue::busy() const {
  std::unique_lock lock(mutex_);
  return busy_;
}

std::size_t RenderQueue::waiting() const {
  std::unique_lock lock(mutex_);
  return waiting_.size();
}

}  // namespace rotviz::app
