// SPDX-License-Identifier: MIT
#pragma once
/// The overlay's font atlas: one ImGui atlas (one GL texture) of the label font's files
/// (rotviz/render/figure/label_font.hpp) holding exactly the glyphs that a figure's laid-out runs
/// print — the labels (label_layout.hpp) and the panel (panel_layout.hpp) — at the sizes they
/// print them. Rasterising whole glyph ranges at every size cost a still half of its overlay.
///
/// Kept across an animation's frames: a frame whose glyphs the atlas holds reuses it; a new glyph
/// rebuilds it with what it held and the new one (a glyph's bitmap does not depend on its
/// neighbours in the atlas, so the pixels stay the same); a new size or typeface starts afresh.
///
/// Each file's glyphs are checked through FreeType before ImGui sees them (font.hpp): ImGui asserts
/// on a bad font, and its stb_truetype trusts a file's offsets, so an atlas with any file from
/// outside the system font folders is rasterised by ImGui's FreeType builder instead.

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

struct ImFont;

namespace rotviz::render::figure {
class LabelFont;
}

namespace rotviz::render::gl {

class ImGuiGlRenderer;

/// The overlay's fonts, all in the label font (Figure::label_typeface): the panel's upright and
/// italic faces at its em (Figure::panel_style) and their scripts at kScriptScale of it; the
/// labels at Figure::label_font_px — italic letters, upright signs and words, bold italic
/// vectors, upright scripts.
enum class OverlayFont { text, text_italic, superscript, superscript_italic, label, label_upright, label_bold, label_script };
inline constexpr int kOverlayFontCount = 8;

/// What an atlas is asked to hold: the typeface, the two ems, and per font the characters printed.
struct AtlasGlyphs {
  std::string typeface;  ///< the label font's spec
  float label_em = 0.0f;
  float panel_em = 0.0f;  ///< 0: no panel
  std::set<char32_t> cps[kOverlayFontCount];

  void add(OverlayFont font, std::string_view utf8);
  bool same_sizes(const AtlasGlyphs& o) const { return typeface == o.typeface && label_em == o.label_em && panel_em == o.panel_em; }
  /// Same sizes, and every character of `wanted` in the same font.
  bool holds(const AtlasGlyphs& wanted) const;
};

class OverlayFonts {
 public:
  OverlayFonts();
  ~OverlayFonts();
  OverlayFonts(const OverlayFonts&) = delete;
  OverlayFonts& operator=(const OverlayFonts&) = delete;

  /// The current ImGui context's atlas made to hold `wanted`, uploaded through `backend` when
  /// rebuilt. Throws figure::LabelFontError for a label font that cannot be used; nothing
  /// half-built is left (the next call builds afresh).
  void ensure(const AtlasGlyphs& wanted, ImGuiGlRenderer& backend);

  /// The font, or null when the atlas holds none of its glyphs.
  ImFont* font(OverlayFont f) const { return built_ ? fonts_[static_cast<int>(f)] : nullptr; }
  /// True when `f` holds a real glyph (not ImGui's fallback) for `cp`.
  bool has_glyph(char32_t cp, OverlayFont f) const;
  /// The glyphs the atlas holds (empty before the first build).
  const AtlasGlyphs& held() const { return held_; }
  /// How many atlases were built: an animation whose frames print the same glyphs builds one.
  int builds() const { return builds_; }

 private:
  void build(const AtlasGlyphs& glyphs, ImGuiGlRenderer& backend);
  ImFont* add_font(const figure::LabelFont& lf, OverlayFont role, float em, bool freetype_atlas);
  std::vector<char32_t> checked_glyphs(const std::string& file, const std::vector<char32_t>& cps, float em, bool freetype_atlas);
  ImFont* add_file(const std::string& file, std::vector<char32_t> cps, float em, bool merge);
  std::vector<unsigned char>& file_bytes(const std::string& file);
  std::map<std::string, std::vector<char32_t>> files_of(const figure::LabelFont& lf, OverlayFont role) const;
  bool needs_freetype(const figure::LabelFont& lf) const;

  AtlasGlyphs held_;
  bool built_ = false;  ///< the atlas is whole (false while it is rebuilt)
  int builds_ = 0;
  ImFont* fonts_[kOverlayFontCount] = {};
  std::string label_what_;                               ///< "label font \"…\"": the errors' subject
  std::deque<std::vector<std::uint16_t>> ranges_;        ///< a deque: the atlas keeps pointers into it
  std::map<std::string, std::vector<unsigned char>> files_;  ///< the TTF bytes the atlas borrows, by path
};

}  // namespace rotviz::render::gl
