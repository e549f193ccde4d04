// SPDX-License-Identifier: MIT
#pragma once
/// The newest-state-wins queue between the explorer's connections and its one render thread.
///
/// A render request carries client=ID&seq=N (rotviz/app/explore/state.hpp). The queue
/// holds at most one waiting request per client: a newer one replaces it, and the older is
/// answered at once with a null frame ("superseded", 409). A request older than the newest seen
/// of its client is stale: submit() returns no ticket. An anonymous request (no client) is never
/// superseded. At most kMaxWaiting requests wait in all (then Full: 503), so a fast slider never
/// builds a backlog. Once stop() is called, every waiting request and every later submit() get
/// Stopping (503). No sockets, no GL: tests/app/render_queue_test.cpp drives it directly.

#include <condition_variable>
#include <cstdint>
#include <future>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "rotviz/app/explore/state.hpp"

namespace rotviz::app {

/// A drawn figure: the PNG, how long the render thread took (the page sizes its previews by it)
/// and the alt text of what it drew (X-Alt-Text).
struct DrawnFrame {
  std::string png;
  double draw_ms = 0;
  std::string alt_text;
};
using FramePtr = std::shared_ptr<const DrawnFrame>;

class RenderQueue {
 public:
  static constexpr std::size_t kMaxWaiting = 64;
  static constexpr std::size_t kMaxClients = 1024;  ///< clients whose newest seq is remembered

  /// Thrown by submit() once stopping, and set on the tickets still waiting then.
  struct Stopping {};
  /// Thrown by submit() when kMaxWaiting requests wait already.
  struct Full {};

  /// What a connection waits on: the frame, null when a newer request of its client replaced it,
  /// or the exception the drawing threw (a UsageError, a font error, Stopping).
  using Ticket = std::future<FramePtr>;

  /// A request taken by the render thread: draw `state`, then answer `done`.
  struct Job {
    ExploreState state;
    std::promise<FramePtr> done;
    std::string key;  ///< the client, or a unique key for an anonymous request
  };

  /// Queues `state`; nullopt when it is stale (older than its client's newest). Throws Full, Stopping.
  std::optional<Ticket> submit(ExploreState state);
  /// On the render thread: the oldest waiting job, blocking until there is one; null once stopping.
  std::shared_ptr<Job> take();
  /// Answers every waiting job Stopping and wakes take(). Thread-safe, idempotent.
  void stop();
  bool stopping() const;

  std::uint64_t superseded() const;  ///< stale requests plus those a newer one replaced
  std::uint64_t busy() const;        ///< requests refused because the queue was full
  std::size_t waiting() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::list<std::shared_ptr<Job>> waiting_;          // arrival order
  std::map<std::string, std::uint64_t> newest_seq_;  // per client, at most kMaxClients
  std::uint64_t anonymous_ = 0;
  std::uint64_t superseded_ = 0;
  std::uint64_t busy_ = 0;
  bool stopping_ = false;
};

}  // namespace rotviz::app
