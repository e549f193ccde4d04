// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/font.hpp"

#include <algorithm>

#ifndef ROTVIZ_FONT_SANS
#error "ROTVIZ_FONT_SANS (path of DejaVuSans.ttf) is set by render/CMakeLists.txt"
#endif
#ifndef ROTVIZ_FONT_MONO
#error "ROTVIZ_FONT_MONO (path of DejaVuSansMono.ttf) is set by render/CMakeLists.txt"
#endif

namespace rotviz::render::font {

const char* sans_path() { return ROTVIZ_FONT_SANS; }
const char* mono_path() { return ROTVIZ_FONT_MONO; }

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c >> 5) == 0x6) {
      extra = 1, cp = c & 0x1F;
    } else if ((c >> 4) == 0xE) {
      extra = 2, cp = c & 0x0F;
    } else if ((c >> 3) == 0x1E) {
      extra = 3, cp = c & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    bool ok = i + extra < s.size();
    for (std::size_t k = 1; ok && k <= extra; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      ok = (d >> 6) == 0x2;
      cp = (cp << 6) | (d & 0x3F);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

std::vector<std::uint16_t> glyph_ranges(const std::vector<std::string_view>& texts, bool with_ascii) {
  std::vector<char32_t> cps;
  if (with_ascii)
    for (char32_t c = 0x20; c <= 0x7E; ++c) cps.push_back(c);
  for (std::string_view t : texts)
    for (char32_t c : decode_utf8(t))
      if (c >= 0x20 && c <= 0xFFFF && c != 0xFFFD) cps.push_back(c);
  std::sort(cps.begin(), cps.end());
  cps.erase(std::unique(cps.begin(), cps.end()), cps.end());
  std::vector<std::uint16_t> ranges;
  for (std::size_t i = 0; i < cps.size();) {
    std::size_t j = i;
    while (j + 1 < cps.size() && cps[j + 1] == cps[j] + 1) ++j;
    ranges.push_back(static_cast<std::uint16_t>(cps[i]));
    ranges.push_back(static_cast<std::uint16_t>(cps[j]));
    i = j + 1;
  }
  ranges.push_back(0);
  return ranges;
}

bool in_ranges(const std::vector<std::uint16_t>& ranges, char32_t cp) {
  for (std::size_t i = 0; i + 1 < ranges.size() && ranges[i] != 0; i += 2)
    if (cp >= ranges[i] && cp <= ranges[i + 1]) return true;
  return false;
}

}  // namespace rotviz::render::font
