// SPDX-License-Identifier: MIT
#pragma once
/// Percent-encoding (RFC 3986 §2.1) of bytes, for URLs and header values: every byte but the
/// unreserved characters (ASCII letters, digits, - _ . ~) and those in `also_keep` becomes %XX.

#include <string>
#include <string_view>

namespace rotviz::text {

inline std::string percent_encoded(std::string_view s, std::string_view also_keep = {}) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                            c == '_' || c == '.' || c == '~';
    if (unreserved || (c != 0 && also_keep.find(ch) != std::string_view::npos)) {
      out += ch;
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

}  // namespace rotviz::text
