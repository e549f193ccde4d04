// SPDX-License-Identifier: MIT
#pragma once
/// What the explorer checks of a request before any route sees it: the explorer is a local
/// server that any web page the user visits can reach.
/// - Host must name this server: an IP literal, "localhost" or the --host name, with its port.
///   A page that re-points its own domain at 127.0.0.1 (DNS rebinding) sends its domain: refused.
/// - Origin, where a browser sends one, must be such an http origin, and a request a browser
///   marks Sec-Fetch-Site: cross-site (an <img> or fetch() of another site) is refused.
/// - Range: at most one range (httplib builds a multipart answer of every range in memory).

#include <optional>
#include <string>
#include <string_view>

namespace rotviz::app {

/// True when `authority` ("host[:port]", "[v6]:port") names this server listening on `port`,
/// bound to `bound_host`.
bool names_this_server(std::string_view authority, std::string_view bound_host, int port);

/// The headers of a request the guard reads (absent: nullopt).
struct RequestHeaders {
  std::optional<std::string> host, origin, sec_fetch_site;
  std::size_t ranges = 0;  ///< byte ranges asked for
};

/// Null when the request may go on; else the status (403 or 416) and the one-line reason.
struct Refusal {
  int status;
  std::string reason;
};
std::optional<Refusal> refuse(const RequestHeaders& h, std::string_view bound_host, int port);

}  // namespace rotviz::app
