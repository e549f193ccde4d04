// SPDX-License-Identifier: MIT
// The explorer's recent frames (frame_cache.hpp).
#include "rotviz/app/explore/frame_cache.hpp"

namespace rotviz::app {

FramePtr FrameCache::find(const std::string& key) {
  std::unique_lock lock(mutex_);
  for (const auto& [k, frame] : frames_) {
    if (k == key) {
      ++hits_;
      return frame;
    }
  }
  return nullptr;
}

void FrameCache::put(std::string key, FramePtr frame) {
  if (capacity_ == 0) return;
  std::unique_lock lock(mutex_);
  frames_.emplace_front(std::move(key), std::move(frame));
  if (frames_.size() > capacity_) frames_.pop_back();
}

std::uint64_t FrameCache::hits() const {
  std::unique_lock lock(mutex_);
  return hits_;
}

}  // namespace rotviz::app
