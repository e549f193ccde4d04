// SPDX-License-Identifier: MIT
#pragma once
/// UTF-8, in one place: decoding, validating, repairing and cutting text that may be anything
/// (file names are bytes, scene files and web requests are written by anyone).
/// Header-only and below every library (rotviz/text depends on nothing of rotviz), so that
/// render/ (labels, fonts, SVG, PNG text chunks) and app/ (messages, JSON, JUnit, reports) share
/// it without app/ reaching into render/ or the other way round.
/// A byte that does not start a well-formed sequence — a stray continuation byte, a truncated,
/// overlong or surrogate sequence, a code point above U+10FFFF — decodes as U+FFFD and is
/// consumed alone, so decoding always advances and never reads past the end.

#include <cstddef>
#include <string>
#include <string_view>

namespace rotviz::text {

inline constexpr char32_t kReplacement = U'\uFFFD';

/// The code point at s[i] (i < s.size()), advancing i past it; U+FFFD for a bad byte.
inline char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i]);
  if (b < 0x80) {
    ++i;
    return b;
  }
  const std::size_t len = (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
  if (len == 0 || i + len > s.size()) {
    ++i;
    return kReplacement;
  }
  char32_t c = b & (0x7F >> len);
  for (std::size_t k = 1; k < len; ++k) {
    const auto d = static_cast<unsigned char>(s[i + k]);
    if ((d & 0xC0) != 0x80) {
      ++i;
      return kReplacement;
    }
    c = (c << 6) | (d & 0x3F);
  }
  static constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (c < kMin[len] || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) {
    ++i;
    return kReplacement;
  }
  i += len;
  return c;
}

/// The code points of `s`.
inline std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) out.push_back(next_code_point(s, i));
  return out;
}

/// Appends `c` (a code point ≤ U+10FFFF, not a surrogate; else U+FFFD) as UTF-8.
inline void append_utf8(std::string& out, char32_t c) {
  if (c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) c = kReplacement;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

/// True when `s` is well-formed UTF-8 throughout.
inline bool is_valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t at = i;
    if (next_code_point(s, i) == kReplacement && s.compare(at, 3, "\xEF\xBF\xBD") != 0) return false;
  }
  return true;
}

/// `s` with every bad byte replaced by U+FFFD: what a name that is not UTF-8 is shown as.
inline std::string valid_utf8(std::string_view s) {
  if (is_valid_utf8(s)) return std::string(s);
  std::string out;
  out.reserve(s.size() + 8);
  for (std::size_t i = 0; i < s.size();) append_utf8(out, next_code_point(s, i));
  return out;
}

/// The longest prefix of `s` of at most `max_bytes` that does not end inside a code point (it
/// backs up over at most 3 continuation bytes: past that the text is not UTF-8 there, and it is
/// cut at `max_bytes`).
inline std::string_view cut_utf8(std::string_view s, std::size_t max_bytes) {
  if (s.size() <= max_bytes) return s;
  std::size_t end = max_bytes;
  while (end > 0 && max_bytes - end < 3 && (static_cast<unsigned char>(s[end]) & 0xC0) == 0x80) --end;
  if ((static_cast<unsigned char>(s[end]) & 0xC0) == 0x80) end = max_bytes;
  return s.substr(0, end);
}

/// `s` as a message quotes it: whole when it has at most `max_bytes`, else its first
/// `keep_bytes` (cut_utf8) and "… (N bytes)". Input can be any length: a 131 KB argument was once
/// repeated whole in its error.
inline std::string shortened(std::string_view s, std::size_t max_bytes, std::size_t keep_bytes) {
  if (s.size() <= max_bytes) return std::string(s);
  return std::string(cut_utf8(s, keep_bytes)) + "… (" + std::to_string(s.size()) + " bytes)";
}

/// `s` for a terminal or a log: valid UTF-8 (bad bytes as U+FFFD), and every control character
/// (C0, DEL, C1 — ESC starts the sequences that retitle or clear a terminal) shown escaped as
/// \n, \t, \r or \xHH. Tabs and newlines are kept when `keep_lines`.
inline std::string printable(std::string_view s, bool keep_lines = false) {
  std::string out;
  out.reserve(s.size());
  static constexpr char kHex[] = "0123456789abcdef";
  for (std::size_t i = 0; i < s.size();) {
    const char32_t c = next_code_point(s, i);
    if (keep_lines && (c == '\n' || c == '\t')) {
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7F || (c >= 0x80 && c < 0xA0)) {
      out += "\\x";
      out += kHex[(c >> 4) & 0xF];
      out += kHex[c & 0xF];
    } else {
      append_utf8(out, c);
    }
  }
  return out;
}

}  // namespace rotviz::text
