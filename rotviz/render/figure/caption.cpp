// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/caption.hpp"

#include <algorithm>
#include <vector>

#include "rotviz/render/figure/panel.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::render::figure {

std::optional<char32_t> unprintable_in_panel(std::string_view text) {
  // The text font's characters, as the overlay's glyph ranges hold them: the Basic Multilingual
  // Plane without controls and U+FFFD.
  static const std::vector<char32_t> printable = [] {
    std::vector<char32_t> cps;
    for (char32_t c = 0x20; c <= 0x7E; ++c) cps.push_back(c);
    std::vector<std::string_view> texts = panel_words();
    texts.push_back(kCaptionGlyphs);
    for (std::string_view t : texts)
      for (const char32_t c : text::decode_utf8(t))
        if (c >= 0x20 && c <= 0xFFFF && c != 0xFFFD) cps.push_back(c);
    std::sort(cps.begin(), cps.end());
    cps.erase(std::unique(cps.begin(), cps.end()), cps.end());
    return cps;
  }();
  for (const char32_t cp : text::decode_utf8(text))
    if (!std::binary_search(printable.begin(), printable.end(), cp)) return cp;
  return std::nullopt;
}

}  // namespace rotviz::render::figure
