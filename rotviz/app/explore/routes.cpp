// SPDX-License-Identifier: MIT
// The explorer's endpoints (routes.hpp).
#include "rotviz/app/explore/routes.hpp"

#include <cctype>
#include <cstdio>
#include <cstring>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/limits.hpp"
#include "rotviz/app/explore/frame.hpp"
#include "rotviz/app/explore/page.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/text/percent.hpp"

namespace rotviz::app {
namespace {

QueryParams query_params(const httplib::Request& req) {
  QueryParams params;
  for (const auto& [k, v] : req.params) params.emplace_back(k, v);
  return params;
}

/// UTF-8 text as a header value: percent-encoded (the page reads it with decodeURIComponent).
std::string percent_encoded(const std::string& text) { return rotviz::text::percent_encoded(text, " ,;:()=+"); }

void bad_request(httplib::Response& res, const std::string& message) {
  res.status = 400;
  res.set_content(one_line(message) + "\n", "text/plain; charset=utf-8");
}

void unavailable(httplib::Response& res, const std::string& message) {
  res.status = 503;
  res.set_header("Retry-After", "1");
  res.set_content(message + "\n", "text/plain; charset=utf-8");
}

/// A font that cannot draw the labels, as a 400 that names no file (its message would).
void font_refused(httplib::Response& res, const ExploreState& state) {
  const std::string& font = state.scene.figure.style.label_typeface;
  bad_request(res, (is_font_family_name(font) ? "label-font: \"" + font + "\"" : std::string("the scene's label font")) +
                       " cannot draw the labels (choose another family)");
}

/// The view's image within the memory budget (limits.hpp); else 400 (too large to draw at all)
/// or 503 (not now), answered here.
bool fits_in_memory(const ExploreState& state, httplib::Response& res) {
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

std::string json_text(const nlohmann::ordered_json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

}  // namespace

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

std::optional<ExploreState> ExploreRoutes::state_of(const httplib::Request& req, httplib::Response& res) {
  try {
    return parse_explore_state(query_params(req), library_);
  } catch (const UsageError& e) {
    ++counters_.bad;
    bad_request(res, e.what());
    return std::nullopt;
  }
}

void ExploreRoutes::page(const httplib::Request&, httplib::Response& res) {
  res.set_header("Content-Security-Policy",
                 "default-src 'none'; img-src 'self' blob: data:; style-src 'unsafe-inline'; "
                 "script-src 'unsafe-inline'; connect-src 'self'");
  res.set_content(kExplorePage.data(), kExplorePage.size(), "text/html; charset=utf-8");
}

void ExploreRoutes::render_png(const httplib::Request& req, httplib::Response& res) {
  auto state = state_of(req, res);
  if (!state || !fits_in_memory(*state, res)) return;
  FramePtr frame = cache_.find(state->canonical);
  if (!frame) {
    std::optional<RenderQueue::Ticket> ticket;
    try {
      ticket = queue_.submit(*state);
    } catch (const RenderQueue::Full&) {
      return unavailable(res, "the render queue is full; try again");
    } catch (const RenderQueue::Stopping&) {
      return unavailable(res, "the server is stopping");
    }
    if (ticket) {
      try {
        frame = ticket->get();
      } catch (const UsageError& e) {
        return bad_request(res, e.what());
      } catch (const render::figure::LabelFontError&) {
        return font_refused(res, *state);
      } catch (const RenderQueue::Stopping&) {
        return unavailable(res, "the server is stopping");
      }
    }
    if (!frame) {
      res.status = 409;
      return res.set_content("superseded by a newer request of this client\n", "text/plain; charset=utf-8");
    }
  }
  res.set_header("Cache-Control", "no-store");
  // What the page needs beside the pixels: the draw time (its preview size) and the alt text.
  char timing[48];
  std::snprintf(timing, sizeof timing, "draw;dur=%.1f", frame->draw_ms);
  res.set_header("Server-Timing", timing);
  res.set_header("X-Alt-Text", percent_encoded(frame->alt_text));
  res.set_content(frame->png.data(), frame->png.size(), "image/png");
}

void ExploreRoutes::render_vector(const httplib::Request& req, httplib::Response& res, OutputFormat format) {
  auto state = state_of(req, res);
  if (!state || !fits_in_memory(*state, res)) return;
  if (queue_.stopping()) return unavailable(res, "the server is stopping");
  {
    std::unique_lock lock(vector_mutex_);
    if (vector_at_work_ >= kMaxVectorAtOnce) {
      return unavailable(res, "PDFs or SVGs are being drawn for other requests; try again");
    }
    ++vector_at_work_;
  }
  struct Done {
    ExploreRoutes* self;
    ~Done() {
      std::unique_lock lock(self->vector_mutex_);
      --self->vector_at_work_;
    }
  } done{this};
  const bool svg = format == OutputFormat::svg;
  std::vector<std::uint8_t> bytes;
  try {
    bytes = svg ? explore_svg(*state) : explore_pdf(*state);
  } catch (const UsageError& e) {
    return bad_request(res, e.what());
  } catch (const render::figure::LabelFontError&) {
    return font_refused(res, *state);
  }
  res.set_header("Cache-Control", "no-store");
  res.set_header("Content-Disposition", attachment(state->scene.name, svg ? ".svg" : ".pdf"));
  res.set_content(reinterpret_cast<const char*>(bytes.data()), bytes.size(), svg ? "image/svg+xml" : "application/pdf");
}

void ExploreRoutes::analysis_json(const httplib::Request& req, httplib::Response& res) {
  auto state = state_of(req, res);
  if (!state) return;
  try {
    res.set_content(json_text(explore_analysis_json(*state)), "application/json");
  } catch (const UsageError& e) {
    bad_request(res, e.what());
  }
}

void ExploreRoutes::scene_toml(const httplib::Request& req, httplib::Response& res) {
  auto state = state_of(req, res);
  if (!state) return;
  res.set_header("Content-Disposition", attachment(state->scene.name, ".toml"));
  res.set_content(explore_scene_toml(*state), "application/toml; charset=utf-8");
}

void ExploreRoutes::scenes_json(const httplib::Request&, httplib::Response& res) {
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const auto& s : library_.scenes) names.push_back(s.name);
  res.set_content(json_text(names), "application/json");
}

void ExploreRoutes::stats_json(const httplib::Request&, httplib::Response& res) {
  res.set_content(json_text({{"drawn", counters_.drawn.load()},
                             {"superseded", queue_.superseded()},
                             {"busy", queue_.busy()},
                             {"cached", cache_.hits()},
                             {"bad", counters_.bad.load()},
                             {"header_timeouts", deadline_.cut()}}),
                  "application/json");
}

}  // namespace rotviz::app
