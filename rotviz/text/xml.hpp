// SPDX-License-Identifier: MIT
#pragma once
/// XML escaping, in one place (SVG, the HTML report, JUnit): text and attribute values alike.

#include <string>
#include <string_view>

#include "rotviz/text/utf8.hpp"

namespace rotviz::text {

/// `s` as XML character data or a quoted attribute value: & < > " ' as entities, bytes that are
/// not UTF-8 as U+FFFD, and the characters XML 1.0 cannot hold at all (C0 controls but tab,
/// newline and carriage return; U+FFFE, U+FFFF) as U+FFFD, so the document always parses.
inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const char32_t c = next_code_point(s, i);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0xFFFE || c == 0xFFFF) {
          append_utf8(out, kReplacement);
        } else {
          append_utf8(out, c);
        }
    }
  }
  return out;
}

}  // namespace rotviz::text
