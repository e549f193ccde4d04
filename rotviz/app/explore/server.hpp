// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz explore`'s web server: cpp-httplib (Debian's libcpp-httplib-dev), one GL render
/// thread, and between them the newest-state-wins render queue (render_queue.hpp) and the cache
/// of recent frames (frame_cache.hpp). The endpoints are named handlers (routes.hpp); every
/// request passes the request guard first (request_guard.hpp), every connection the
/// connection guard (connection_guard.hpp) and the header deadline (header_deadline.hpp), and
/// each connection is served from one stream, so pipelined requests are answered in order
/// (pipelined_server.hpp).
///
/// Endpoints (docs/guide/explore.md): GET / (the page), /render.png, /analysis.json,
/// /scene.toml (the view's state as query parameters, rotviz/app/explore/state.hpp), /scenes.json
/// (the scenes it may show), /stats.json (what the render thread drew and dropped), /render.pdf
/// and /render.svg (the view as a PDF or SVG: the vector backend, on the connection's thread,
/// no GL). A bad
/// parameter is 400 with the CLI's one-line message as the body. /render.png answers with
/// `Server-Timing: draw;dur=MS` (the render thread's time for that figure: the page sizes its
/// previews by it) and `X-Alt-Text` (the figure's alt text, percent-encoded UTF-8).
///
/// Only the newest state of each client is drawn: a render request carries client=ID&seq=N; the
/// queue holds at most one waiting request per client, and a newer one replaces it (the older gets
/// 409 "superseded", at once). A request older than the newest seen is 409 without waiting. The
/// queue holds at most RenderQueue::kMaxWaiting requests in all (then 503): a fast slider never
/// builds a backlog. On stop, the requests still waiting are answered 503.
///
/// Limits: the connections at work are capped (ExploreServerOptions::max_connections threads,
/// as many waiting; past that the server stops accepting until one ends, the kernel's backlog
/// holding the rest); a header block must arrive within 10 s (rotviz/app/explore/header_deadline.hpp:
/// slowloris) and hold at most 64 KiB in all (the same watchdog); a request line or a header
/// line over 8 KiB is refused by cpp-httplib (its compiled-in CPPHTTPLIB_REQUEST_URI_MAX_LENGTH
/// and CPPHTTPLIB_HEADER_MAX_LENGTH), a body over 4 KiB too (no endpoint takes one); Host,
/// Origin, Sec-Fetch-Site and Range are checked before any route (request_guard.hpp); reads and writes time out after 5 s; image size by
/// ROTVIZ_MAX_PIXELS and the memory check of rotviz/app/limits.hpp.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "rotviz/app/explore/state.hpp"

namespace rotviz::app {

struct ExploreServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;          ///< 0: any free port
  int max_connections = 64; ///< handler threads (and as many connections waiting for one)
};

struct ExploreStats {
  std::uint64_t drawn = 0;       ///< frames the render thread drew
  std::uint64_t superseded = 0;  ///< requests dropped because a newer one of the same client came
  std::uint64_t busy = 0;        ///< requests refused with 503 (queue full)
  std::uint64_t cached = 0;      ///< requests answered from the cache of recent frames
  std::uint64_t bad = 0;         ///< requests answered 400
};

class ExploreServer {
 public:
  ExploreServer(SceneLibrary library, ExploreServerOptions options);
  ~ExploreServer();
  ExploreServer(const ExploreServer&) = delete;
  ExploreServer& operator=(const ExploreServer&) = delete;

  /// Binds the socket and starts the render thread (its GL context is made before this returns,
  /// so a failure shows here); returns the port. Throws EnvironmentError.
  int bind();
  /// Serves until stop(). Returns false when listening failed.
  bool run();
  /// Thread-safe; run() returns soon after.
  void stop();
  ExploreStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotviz::app
