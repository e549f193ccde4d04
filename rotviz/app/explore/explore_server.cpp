// SPDX-License-Identifier: MIT
// `rotviz explore`'s server: httplib handlers, the newest-state-wins render queue, the render thread.
#include "rotviz/app/explore/explore_server.hpp"

#include <httplib.h>

#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <future>
#include <list>
#include <map>
#include <mutex>
#include <thread>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/explore/explore_frame.hpp"
#include "rotviz/app/explore/explore_page.hpp"
#include "rotviz/app/explore/header_deadline.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/explore/explore_request_guard.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include <sys/socket.h>

namespace rotviz::app {
namespace {

/// A drawn figure: the PNG and how long the render thread took (the page sizes its previews by it).
struct Drawn {
  std::string png;
  double draw_ms = 0;
};
using Png = std::shared_ptr<const Drawn>;

/// A render request waiting for the render thread.
struct Job {
  ExploreState state;
  std::promise<Png> done;   // a null Png: superseded
  std::string queue_key;    // the client, or a unique key for an anonymous request
};

/// cpp-httplib's ThreadPool queues connections without bound; this one runs `threads` at once
/// with as many waiting, and past that runs the connection on the accepting thread, which stops
/// accepting until it ends (the kernel's listen backlog holds the rest). Each connection is put
/// under the header deadline as it comes.
class BoundedPool : public httplib::TaskQueue {
 public:
  BoundedPool(std::size_t threads, HeaderDeadline& deadline) : cap_(threads), deadline_(deadline) {
    for (std::size_t i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
  }
  void enqueue(std::function<void()> connection) override {
    std::function<void()> fn = [this, c = deadline_.adopt(), connection = std::move(connection)] {
      HeaderDeadline::serve(c);
      connection();
      HeaderDeadline::serve(nullptr);
      deadline_.finished(c);
    };
    {
      std::unique_lock lock(mutex_);
      if (jobs_.size() < cap_) {
        jobs_.push_back(std::move(fn));
        changed_.notify_one();
        return;
      }
    }
    fn();  // backpressure
  }
  void shutdown() override {
    {
      std::unique_lock lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  void work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        fn = std::move(jobs_.front());
        jobs_.pop_front();
      }
      fn();
    }
  }
  std::size_t cap_;
  HeaderDeadline& deadline_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

QueryParams query_params(const httplib::Request& req) {
  QueryParams params;
  for (const auto& [k, v] : req.params) params.emplace_back(k, v);
  return params;
}

/// UTF-8 text as a header value: percent-encoded (the page reads it with decodeURIComponent).
std::string percent_encoded(const std::string& text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || std::strchr("-_.~ ,;:()=+", c) != nullptr) {
      out += c;
    } else {
      out += '%';
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

void bad_request(httplib::Response& res, const std::string& message) {
  res.status = 400;
  res.set_content(one_line(message) + "\n", "text/plain; charset=utf-8");
}

void unavailable(httplib::Response& res, const std::string& message) {
  res.status = 503;
  res.set_header("Retry-After", "1");
  res.set_content(message + "\n", "text/plain; charset=utf-8");
}

/// Thrown by submit() once the server is stopping, and to the jobs still waiting then.
struct Stopping {};

/// A font that cannot draw the labels, as a 400 that names no file (its message would).
void font_refused(httplib::Response& res, const ExploreState& state) {
  const std::string& font = state.scene.figure.style.label_typeface;
  bad_request(res, (is_font_family_name(font) ? "label-font: \"" + font + "\"" : std::string("the scene's label font")) +
                       " cannot draw the labels (choose another family)");
}

/// A Content-Disposition for `name` + `ext`: the ASCII file name with every character a header
/// or a quoted string cannot hold replaced, and the exact UTF-8 name as filename* (RFC 6266).
std::string attachment(const std::string& name, const char* ext) {
  std::string ascii, encoded;
  for (const unsigned char c : name + ext) {
    const bool plain = std::isalnum(c) || c == '.' || c == '-' || c == '_';
    ascii += plain || c == ' ' ? static_cast<char>(c) : '_';
    if (plain) {
      encoded += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      encoded += {'%', hex[c >> 4], hex[c & 15]};
    }
  }
  return "attachment; filename=\"" + ascii + "\"; filename*=UTF-8''" + encoded;
}

}  // namespace

struct ExploreServer::Impl {
  SceneLibrary library;
  ExploreServerOptions options;
  HeaderDeadline deadline{std::chrono::seconds(10)};  // before `http`: its task queue uses it
  httplib::Server http;

  mutable std::mutex mutex;
  std::condition_variable changed;
  std::list<std::shared_ptr<Job>> waiting;               // arrival order
  std::map<std::string, std::uint64_t> newest_seq;       // per client (bounded: kMaxClients)
  std::list<std::pair<std::string, Png>> cache;          // recent frames by state, newest first
  ExploreStats stats;
  std::uint64_t anonymous = 0;
  bool stopping = false;
  int pdf_at_work = 0;
  int port = -1;  // once bound
  std::thread render_thread;
  std::promise<void> render_ready;

  static constexpr std::size_t kCacheFrames = 8;
  static constexpr std::size_t kMaxClients = 1024;
  static constexpr int kMaxPdfAtOnce = 2;  // one per core: a PDF is CPU work on a connection's thread

  void render_loop() {
    std::optional<ExploreFrameRenderer> renderer;
    try {
      renderer.emplace();
      render_ready.set_value();
    } catch (...) {
      render_ready.set_exception(std::current_exception());
      return;
    }
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [this] { return stopping || !waiting.empty(); });
        if (stopping) break;
        job = waiting.front();
        waiting.pop_front();
      }
      try {
        const auto start = std::chrono::steady_clock::now();
        const auto bytes = renderer->png(job->state);
        const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
        auto png = std::make_shared<const Drawn>(Drawn{std::string(bytes.begin(), bytes.end()), took.count()});
        {
          std::unique_lock lock(mutex);
          ++stats.drawn;
          cache.emplace_front(job->state.canonical, png);
          if (cache.size() > kCacheFrames) cache.pop_back();
        }
        job->done.set_value(std::move(png));
      } catch (...) {
        job->done.set_exception(std::current_exception());
      }
    }
    // Whatever still waits is answered 503: the server is going away.
    std::unique_lock lock(mutex);
    for (auto& j : waiting) j->done.set_exception(std::make_exception_ptr(Stopping{}));
    waiting.clear();
  }

  /// The job for `state`, or null when it is stale already; throws std::length_error when full.
  std::shared_ptr<Job> submit(ExploreState state) {
    std::unique_lock lock(mutex);
    if (stopping) throw Stopping{};  // the render loop has drained the queue for the last time, or will
    auto job = std::make_shared<Job>();
    if (state.client.empty()) {
      job->queue_key = "#" + std::to_string(++anonymous);
    } else {
      auto it = newest_seq.find(state.client);
      if (it != newest_seq.end() && state.seq < it->second) {
        ++stats.superseded;
        return nullptr;
      }
      if (it == newest_seq.end()) {
        if (newest_seq.size() >= kMaxClients) newest_seq.clear();  // forget old clients (no stale request is drawn then, only not dropped)
        newest_seq.emplace(state.client, state.seq);
      } else {
        it->second = state.seq;
      }
      job->queue_key = state.client;
      for (auto w = waiting.begin(); w != waiting.end(); ++w) {
        if ((*w)->queue_key == job->queue_key) {  // a newer state of the same client: the old one goes
          (*w)->done.set_value(nullptr);
          ++stats.superseded;
          waiting.erase(w);
          break;
        }
      }
    }
    if (waiting.size() >= ExploreServer::kMaxWaiting) {
      ++stats.busy;
      throw std::length_error("busy");
    }
    job->state = std::move(state);
    waiting.push_back(job);
    changed.notify_one();
    return job;
  }

  ExploreStats stats_copy() const {
    std::unique_lock lock(mutex);
    return stats;
  }

  Png cached(const std::string& key) {
    std::unique_lock lock(mutex);
    for (const auto& [k, png] : cache) {
      if (k == key) {
        ++stats.cached;
        return png;
      }
    }
    return nullptr;
  }

  /// Parses the request's state; on failure answers 400 and returns nullopt.
  std::optional<ExploreState> state_of(const httplib::Request& req, httplib::Response& res) {
    try {
      return parse_explore_state(query_params(req), library);
    } catch (const UsageError& e) {
      {
        std::unique_lock lock(mutex);
        ++stats.bad;
      }
      bad_request(res, e.what());
      return std::nullopt;
    }
  }

  /// The view's image within the memory budget (limits.hpp); else 400 (too large to draw at
  /// all) or 503 (not now), answered here.
  static bool fits_in_memory(const ExploreState& state, httplib::Response& res) {
    try {
      limits::check_memory(state.scene.figure.output);
      return true;
    } catch (const UsageError& e) {
      bad_request(res, e.what());
    } catch (const EnvironmentError& e) {
      unavailable(res, one_line(e.what()));
    }
    return false;
  }

  void render_png(const httplib::Request& req, httplib::Response& res) {
    auto state = state_of(req, res);
    if (!state || !fits_in_memory(*state, res)) return;
    const std::string alt_text = explore_alt_text(*state);
    Png png = cached(state->canonical);
    if (!png) {
      std::shared_ptr<Job> job;
      try {
        job = submit(std::move(*state));
      } catch (const std::length_error&) {
        return unavailable(res, "the render queue is full; try again");
      } catch (const Stopping&) {
        return unavailable(res, "the server is stopping");
      }
      if (job) {
        try {
          png = job->done.get_future().get();
        } catch (const UsageError& e) {
          return bad_request(res, e.what());
        } catch (const render::LabelFontError&) {
          return font_refused(res, *state);
        } catch (const Stopping&) {
          return unavailable(res, "the server is stopping");
        }
      }
      if (!png) {
        res.status = 409;
        return res.set_content("superseded by a newer request of this client\n", "text/plain; charset=utf-8");
      }
    }
    res.set_header("Cache-Control", "no-store");
    // What the page needs beside the pixels: the draw time (its preview size) and the alt text.
    char timing[48];
    std::snprintf(timing, sizeof timing, "draw;dur=%.1f", png->draw_ms);
    res.set_header("Server-Timing", timing);
    res.set_header("X-Alt-Text", percent_encoded(alt_text));
    res.set_content(png->png.data(), png->png.size(), "image/png");
  }

  /// The view as a PDF or SVG: drawn on this connection's thread (the vector backend needs no GL
  /// context), at most kMaxPdfAtOnce at a time, past that 503.
  void render_vector(const httplib::Request& req, httplib::Response& res, OutputFormat format) {
    auto state = state_of(req, res);
    if (!state || !fits_in_memory(*state, res)) return;
    {
      std::unique_lock lock(mutex);
      if (stopping) return unavailable(res, "the server is stopping");
      if (pdf_at_work >= kMaxPdfAtOnce) return unavailable(res, "PDFs or SVGs are being drawn for other requests; try again");
      ++pdf_at_work;
    }
    struct Done {
      Impl* self;
      ~Done() {
        std::unique_lock lock(self->mutex);
        --self->pdf_at_work;
      }
    } done{this};
    std::vector<std::uint8_t> pdf;
    try {
      pdf = format == OutputFormat::svg ? explore_svg(*state) : explore_pdf(*state);
    } catch (const UsageError& e) {
      return bad_request(res, e.what());
    } catch (const render::LabelFontError&) {
      return font_refused(res, *state);
    }
    res.set_header("Cache-Control", "no-store");
    const bool svg = format == OutputFormat::svg;
    res.set_header("Content-Disposition", attachment(state->scene.name, svg ? ".svg" : ".pdf"));
    res.set_content(reinterpret_cast<const char*>(pdf.data()), pdf.size(), svg ? "image/svg+xml" : "application/pdf");
  }
};

ExploreServer::ExploreServer(SceneLibrary library, ExploreServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->library = std::move(library);
  impl_->options = std::move(options);
  auto& http = impl_->http;
  Impl* self = impl_.get();
  const std::size_t threads = static_cast<std::size_t>(std::max(1, impl_->options.max_connections));
  http.new_task_queue = [threads, self] { return new BoundedPool(threads, self->deadline); };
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
  http.set_pre_routing_handler([self](const httplib::Request& req, httplib::Response& res) {
    RequestHeaders h;
    const auto header = [&](const char* key) -> std::optional<std::string> {
      if (!req.has_header(key)) return std::nullopt;
      return req.get_header_value(key);
    };
    h.host = header("Host");
    h.origin = header("Origin");
    h.sec_fetch_site = header("Sec-Fetch-Site");
    h.ranges = req.ranges.size();
    if (const auto refusal = refuse(h, self->options.host, self->port)) {
      self->deadline.request_started();
      {
        std::unique_lock lock(self->mutex);
        ++self->stats.bad;
      }
      res.status = refusal->status;
      res.set_content(refusal->reason + "\n", "text/plain; charset=utf-8");
      // httplib would still cut this answer into every range asked for (a multipart of 2700 copies):
      // the request object is httplib's own, not const (only the handler's view of it is).
      const_cast<httplib::Request&>(req).ranges.clear();
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  auto get = [&http, self](const char* path, httplib::Server::Handler handler) {
    http.Get(path, [self, handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
      self->deadline.request_started();
      handler(req, res);
    });
  };

  get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_header("Content-Security-Policy",
                   "default-src 'none'; img-src 'self' blob: data:; style-src 'unsafe-inline'; "
                   "script-src 'unsafe-inline'; connect-src 'self'");
    res.set_content(kExplorePage.data(), kExplorePage.size(), "text/html; charset=utf-8");
  });
  get("/render.png", [self](const httplib::Request& req, httplib::Response& res) { self->render_png(req, res); });
  get("/render.pdf", [self](const httplib::Request& req, httplib::Response& res) { self->render_vector(req, res, OutputFormat::pdf); });
  get("/render.svg", [self](const httplib::Request& req, httplib::Response& res) { self->render_vector(req, res, OutputFormat::svg); });
  get("/analysis.json", [self](const httplib::Request& req, httplib::Response& res) {
    auto state = self->state_of(req, res);
    if (!state) return;
    try {
      res.set_content(explore_analysis_json(*state).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
    } catch (const UsageError& e) {
      bad_request(res, e.what());
    }
  });
  get("/scene.toml", [self](const httplib::Request& req, httplib::Response& res) {
    auto state = self->state_of(req, res);
    if (!state) return;
    res.set_header("Content-Disposition", attachment(state->scene.name, ".toml"));
    res.set_content(explore_scene_toml(*state), "application/toml; charset=utf-8");
  });
  get("/scenes.json", [self](const httplib::Request&, httplib::Response& res) {
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (const auto& s : self->library.scenes) names.push_back(s.name);
    res.set_content(names.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
  });
  get("/stats.json", [self](const httplib::Request&, httplib::Response& res) {
    const ExploreStats s = self->stats_copy();
    res.set_content(nlohmann::ordered_json{{"drawn", s.drawn}, {"superseded", s.superseded}, {"busy", s.busy},
                                           {"cached", s.cached}, {"bad", s.bad},
                                           {"header_timeouts", self->deadline.cut()}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                    "application/json");
  });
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
  impl_->deadline.set_port(port);
  impl_->port = port;
  return port;
}

bool ExploreServer::run() { return impl_->http.listen_after_bind(); }

void ExploreServer::stop() {
  impl_->http.stop();
  impl_->deadline.close_idle();  // a browser's idle keep-alive connection would hold the stop up
  {
    std::unique_lock lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
}

ExploreStats ExploreServer::stats() const { return impl_->stats_copy(); }

}  // namespace rotviz::app
