// SPDX-License-Identifier: MIT
// The explorer's request guard (request_guard.hpp).
#include "rotviz/app/explore/request_guard.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <charconv>

namespace rotviz::app {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_ip_literal(const std::string& host) {
  unsigned char buf[16];
  return inet_pton(AF_INET, host.c_str(), buf) == 1 || inet_pton(AF_INET6, host.c_str(), buf) == 1;
}

}  // namespace

bool names_this_server(std::string_view authority, std::string_view bound_host, int port) {
  std::string host;
  std::optional<std::string_view> port_text;  // set: a ':' was given
  if (!authority.empty() && authority.front() == '[') {  // [v6]:port
    const auto close = authority.find(']');
    if (close == std::string_view::npos) return false;
    host = std::string(authority.substr(1, close - 1));
    const std::string_view rest = authority.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') return false;
    if (!rest.empty()) port_text = rest.substr(1);
    unsigned char buf[16];
    if (inet_pton(AF_INET6, host.c_str(), buf) != 1) return false;
  } else {
    const auto colon = authority.find(':');
    host = std::string(authority.substr(0, colon));
    if (colon != std::string_view::npos) port_text = authority.substr(colon + 1);
  }
  int asked = 80;
  if (port_text) {
    const auto [end, ec] = std::from_chars(port_text->data(), port_text->data() + port_text->size(), asked);
    if (port_text->empty() || ec != std::errc() || end != port_text->data() + port_text->size()) return false;
  }
  if (asked != port || host.empty()) return false;
  const std::string h = lower(host);
  return h == "localhost" || is_ip_literal(h) || h == lower(bound_host);
}

std::optional<Refusal> refuse(const RequestHeaders& r, std::string_view bound_host, int port) {
  if (!r.host) return Refusal{403, "no Host header: the explorer answers requests for itself only"};
  if (!names_this_server(*r.host, bound_host, port)) {
    return Refusal{403, "Host is not this explorer (127.0.0.1, localhost or the --host address, with its port): "
                        "a page of another site cannot read it"};
  }
  if (r.origin) {
    const std::string o = lower(*r.origin);
    if (o.rfind("http://", 0) != 0 || !names_this_server(std::string_view(*r.origin).substr(7), bound_host, port)) {
      return Refusal{403, "Origin is another site: the explorer answers its own page only"};
    }
  }
  if (r.sec_fetch_site && lower(*r.sec_fetch_site) == "cross-site") {
    return Refusal{403, "a request from another site (Sec-Fetch-Site: cross-site): the explorer answers its own page only"};
  }
  if (r.ranges > 1) return Refusal{416, "one byte range at most"};
  return std::nullopt;
}

}  // namespace rotviz::app
