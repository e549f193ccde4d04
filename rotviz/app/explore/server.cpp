// SPDX-License-Identifier: MIT
// `rotviz explore`'s server: the render thread, and httplib wired to the routes, the request
// guard and the connection guard.
#include "rotviz/app/explore/server.hpp"

#include <sys/socket.h>

#include <chrono>
#include <future>
#include <optional>
#include <thread>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/explore/connection_guard.hpp"
#include "rotviz/app/explore/frame.hpp"
#include "rotviz/app/explore/request_guard.hpp"
#include "rotviz/app/explore/frame_cache.hpp"
#include "rotviz/app/explore/header_deadline.hpp"
#include "rotviz/app/explore/pipelined_server.hpp"
#include "rotviz/app/explore/render_queue.hpp"
#include "rotviz/app/explore/routes.hpp"

namespace rotviz::app {

struct ExploreServer::Impl {
  SceneLibrary library;
  ExploreServerOptions options;
  HeaderDeadline deadline{std::chrono::seconds(10)};  // before `http`, which serves under it
  RenderQueue queue;
  FrameCache cache;
  ExploreCounters counters;
  ExploreRoutes routes{library, queue, cache, counters, deadline};
  PipelinedServer http{deadline};
  std::atomic<int> port{-1};  // once bound
  std::thread render_thread;
  std::promise<void> render_ready;

  Impl(SceneLibrary l, ExploreServerOptions o) : library(std::move(l)), options(std::move(o)) {}

  /// The render thread: one GL context, the queue's jobs in arrival order, each frame cached.
  void render_loop() {
    std::optional<ExploreFrameRenderer> renderer;
    try {
      renderer.emplace();
      render_ready.set_value();
    } catch (...) {
      render_ready.set_exception(std::current_exception());
      return;
    }
    while (const auto job = queue.take()) {
      try {
        const auto start = std::chrono::steady_clock::now();
        std::string alt_text;
        const auto bytes = renderer->png(job->state, &alt_text);
        const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
        auto frame = std::make_shared<const DrawnFrame>(
            DrawnFrame{std::string(bytes.begin(), bytes.end()), took.count(), std::move(alt_text)});
        ++counters.drawn;
        cache.put(job->state.canonical, frame);
        job->done.set_value(std::move(frame));
      } catch (...) {
        job->done.set_exception(std::current_exception());
      }
    }
  }

  /// Before any route: the request guard (request_guard.hpp) on Host, Origin,
  /// Sec-Fetch-Site and Range.
  httplib::Server::HandlerResponse guard(const httplib::Request& req, httplib::Response& res) {
    RequestHeaders h;
    const auto header = [&](const char* key) -> std::optional<std::string> {
      if (!req.has_header(key)) return std::nullopt;
      return req.get_header_value(key);
    };
    h.host = header("Host");
    h.origin = header("Origin");
    h.sec_fetch_site = header("Sec-Fetch-Site");
    h.ranges = req.ranges.size();
    const auto refusal = refuse(h, options.host, port);
    if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
    deadline.request_started();
    ++counters.bad;
    res.status = refusal->status;
    res.set_content(refusal->reason + "\n", "text/plain; charset=utf-8");
    // httplib would still cut this answer into every range asked for (a multipart of 2700 copies):
    // the request object is httplib's own, not const (only the handler's view of it is).
    const_cast<httplib::Request&>(req).ranges.clear();
    return httplib::Server::HandlerResponse::Handled;
  }

  /// Routes GET `path` to `handler`, the header deadline's clock stopped while it runs.
  template <typename Handler>
  void get(const char* path, Handler handler) {
    http.Get(path, [this, handler](const httplib::Request& req, httplib::Response& res) {
      deadline.request_started();
      handler(req, res);
    });
  }
};

ExploreServer::ExploreServer(SceneLibrary library, ExploreServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(library), std::move(options))) {
  auto& http = impl_->http;
  Impl* self = impl_.get();
  const std::size_t threads = static_cast<std::size_t>(std::max(1, impl_->options.max_connections));
  http.new_task_queue = [threads] { return new ConnectionGuard(threads); };
  http.set_payload_max_length(4096);
  http.set_tcp_nodelay(true);  // a response is headers then body: without it, delayed ACKs add 40 ms a request
  http.set_read_timeout(5, 0);
  http.set_write_timeout(5, 0);
  http.set_keep_alive_timeout(5);
  http.set_keep_alive_max_count(100);
  http.set_default_headers({{"X-Content-Type-Options", "nosniff"}});
  // The header deadline's clock: stopped while a handler runs, started again once the response
  // is written (httplib's logger runs then), for the next request of a keep-alive connection.
  http.set_logger([self](const httplib::Request&, const httplib::Response&) { self->deadline.response_done(); });
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second explorer on the
  // same port binds too and the kernel splits the connections between the two.
  http.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  http.set_pre_routing_handler([self](const httplib::Request& req, httplib::Response& res) { return self->guard(req, res); });
  auto& routes = self->routes;
  self->get("/", &ExploreRoutes::page);
  self->get("/render.png", [&routes](const auto& req, auto& res) { routes.render_png(req, res); });
  self->get("/render.pdf", [&routes](const auto& req, auto& res) { routes.render_vector(req, res, OutputFormat::pdf); });
  self->get("/render.svg", [&routes](const auto& req, auto& res) { routes.render_vector(req, res, OutputFormat::svg); });
  self->get("/analysis.json", [&routes](const auto& req, auto& res) { routes.analysis_json(req, res); });
  self->get("/scene.toml", [&routes](const auto& req, auto& res) { routes.scene_toml(req, res); });
  self->get("/scenes.json", [&routes](const auto& req, auto& res) { routes.scenes_json(req, res); });
  self->get("/stats.json", [&routes](const auto& req, auto& res) { routes.stats_json(req, res); });
  http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::bad_alloc&) {
      what = "out of memory";
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    res.status = 500;
    res.set_content(one_line(what) + "\n", "text/plain; charset=utf-8");
  });
}

ExploreServer::~ExploreServer() {
  stop();
  if (impl_->render_thread.joinable()) impl_->render_thread.join();
}

int ExploreServer::bind() {
  impl_->render_thread = std::thread([self = impl_.get()] { self->render_loop(); });
  try {
    impl_->render_ready.get_future().get();
  } catch (const std::exception& e) {
    impl_->render_thread.join();
    throw EnvironmentError(std::string("explore: cannot start the renderer: ") + e.what());
  }
  const auto& o = impl_->options;
  int port = o.port;
  if (o.port == 0) {
    port = impl_->http.bind_to_any_port(o.host);
  } else if (!impl_->http.bind_to_port(o.host, o.port)) {
    port = -1;
  }
  if (port < 0) {
    throw EnvironmentError("explore: cannot listen on " + o.host + ":" + std::to_string(o.port) +
                           " (in use, or not an address of this machine)");
  }
  impl_->port = port;
  return port;
}

bool ExploreServer::run() { return impl_->http.listen_after_bind(); }

void ExploreServer::stop() {
  impl_->http.stop();
  impl_->deadline.close_idle();  // a browser's idle keep-alive connection would hold the stop up
  impl_->queue.stop();           // the requests still waiting are answered 503
}

ExploreStats ExploreServer::stats() const {
  const Impl& i = *impl_;
  return {i.counters.drawn, i.queue.superseded(), i.queue.busy(), i.cache.hits(), i.counters.bad};
}

}  // namespace rotviz::app
