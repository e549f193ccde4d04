// SPDX-License-Identifier: MIT
#pragma once
/// The explorer's recent frames, by the state that drew them (ExploreState::canonical): a page
/// that returns to a view it showed a moment ago (a slider moved back, a reload) is answered
/// without the render thread. Least recently drawn first out; thread-safe.

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <string>
#include <utility>

#include "rotviz/app/explore/render_queue.hpp"

namespace rotviz::app {

class FrameCache {
 public:
  static constexpr std::size_t kFrames = 8;

  explicit FrameCache(std::size_t capacity = kFrames) : capacity_(capacity) {}

  /// The frame drawn for `key`, or null (counted in hits() when found).
  FramePtr find(const std::string& key);
  /// Keeps `frame` as the newest; the oldest goes past the capacity.
  void put(std::string key, FramePtr frame);
  std::uint64_t hits() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<std::pair<std::string, FramePtr>> frames_;  // newest first
  std::uint64_t hits_ = 0;
};

}  // namespace rotviz::app
