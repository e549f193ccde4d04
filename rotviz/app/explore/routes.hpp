// SPDX-License-Identifier: MIT
#pragma once
/// The explorer's endpoints, one named handler each (docs/guide/explore.md; the server that
/// routes to them: rotviz/app/explore/server.hpp). A bad parameter is 400 with the CLI's
/// one-line message; a font that cannot draw is 400 naming no file.

#include <atomic>
#include <cstdint>
#include <mutex>

#include "rotviz/app/explore/state.hpp"
#include "rotviz/app/explore/frame_cache.hpp"
#include "rotviz/app/explore/header_deadline.hpp"
#include "rotviz/app/explore/render_queue.hpp"
#include "rotviz/app/output/format.hpp"

// After Eigen (state.hpp): httplib.h brings <resolv.h>, whose `_res` macro breaks
// Eigen's headers included after it.
#include <httplib.h>

namespace rotviz::app {

/// Counts the route handlers and the render thread keep beside the queue's and the cache's.
struct ExploreCounters {
  std::atomic<std::uint64_t> drawn{0};  ///< frames the render thread drew
  std::atomic<std::uint64_t> bad{0};    ///< requests answered 400, or refused by the request guard
};

class ExploreRoutes {
 public:
  static constexpr int kMaxVectorAtOnce = 2;  ///< one per core: a PDF is CPU work on a connection's thread

  ExploreRoutes(const SceneLibrary& library, RenderQueue& queue, FrameCache& cache, ExploreCounters& counters,
                const HeaderDeadline& deadline)
      : library_(library), queue_(queue), cache_(cache), counters_(counters), deadline_(deadline) {}

  /// GET /: the page, under a Content-Security-Policy that lets it load nothing from elsewhere.
  static void page(const httplib::Request& req, httplib::Response& res);
  /// GET /render.png: from the frame cache or the render queue (409 when superseded, 503 when
  /// full or stopping), with Server-Timing (the draw time) and X-Alt-Text.
  void render_png(const httplib::Request& req, httplib::Response& res);
  /// GET /render.pdf, /render.svg: the vector backend on this connection's thread, at most
  /// kMaxVectorAtOnce at a time (then 503), as a download.
  void render_vector(const httplib::Request& req, httplib::Response& res, OutputFormat format);
  /// GET /analysis.json: `analyze --json` of the view, plus what the page's inputs show.
  void analysis_json(const httplib::Request& req, httplib::Response& res);
  /// GET /scene.toml: a scene file that remakes the view, as a download.
  void scene_toml(const httplib::Request& req, httplib::Response& res);
  /// GET /scenes.json: the names of the scenes a request may choose.
  void scenes_json(const httplib::Request& req, httplib::Response& res);
  /// GET /stats.json: what was drawn, dropped, refused, cached and cut.
  void stats_json(const httplib::Request& req, httplib::Response& res);

  /// The request's state; on failure answers 400 (counted) and returns nullopt.
  std::optional<ExploreState> state_of(const httplib::Request& req, httplib::Response& res);

 private:
  const SceneLibrary& library_;
  RenderQueue& queue_;
  FrameCache& cache_;
  ExploreCounters& counters_;
  const HeaderDeadline& deadline_;
  std::mutex vector_mutex_;
  int vector_at_work_ = 0;
};

/// `name` + `ext` as a Content-Disposition: the ASCII file name with every character a header or
/// a quoted string cannot hold as '_', and the exact UTF-8 name as filename* (RFC 6266).
std::string attachment(const std::string& name, const char* ext);

}  // namespace rotviz::app
