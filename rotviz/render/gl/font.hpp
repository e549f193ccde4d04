// SPDX-License-Identifier: MIT
#pragma once
/// The overlay's font files, read and checked before ImGui's atlas (overlay_fonts.hpp) is given
/// them: ImGui asserts, and so aborts, on a bad font. The overlay prints in the label font
/// (rotviz/render/figure/label_font.hpp); DejaVu Sans and Sans Mono, from Debian's
/// fonts-dejavu-core, are found by CMake at configure time (no font file is committed).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotviz::render::gl::font {

/// Absolute paths of the TTF files, fixed at configure time.
const char* sans_path();
const char* mono_path();

/// The whole font file at `path`, checked to be one stb_truetype (inside ImGui) can read without
/// asserting: a regular file holding an sfnt (TrueType or OpenType) whose table directory lies
/// inside it and has the tables a glyph needs. Throws FontError naming the file, what is wrong
/// and how to fix it (ImGui itself asserts, and so aborts the process, on a missing or corrupt font).
/// `what` names the font in the message ("label font \"x\""); empty: an overlay font, with the
/// advice to reinstall fonts-dejavu-core.
std::vector<unsigned char> load_font_file(const char* path, const std::string& what = "");

/// How the overlay's atlas holds a file's glyphs: at `line_px` (ImGui's size for the font: its
/// line height in pixels), rasterised by ImGui's FreeType builder or by stb_truetype.
struct AtlasSize {
  float line_px = 0;
  bool freetype_builder = false;
};

/// The code points of `cps` that FreeType finds a glyph for in `font_file`, each such glyph
/// loaded once so that a corrupt outline is found here, not while the atlas is built. With an
/// `atlas` size each glyph is loaded at that size, as ImGui's FreeType builder loads it, and its
/// bitmap is bounded (glyph_bitmap_fits). Throws FontError naming `what` and `path` when FreeType
/// cannot read the file, it has no Unicode character map, or a glyph is corrupt or too large.
std::vector<char32_t> glyphs_through_freetype(const std::vector<unsigned char>& font_file, const std::vector<char32_t>& cps,
                                              const std::string& path, const std::string& what,
                                              const std::optional<AtlasSize>& atlas = std::nullopt);

/// The largest glyph bitmap an atlas takes. No letter of a working font is more than
/// kMaxGlyphLines line heights on a side (a corrupt font's 4 000 px glyph took FreeType seconds
/// to rasterise). WORKAROUND(imgui 1.86): its FreeType builder copies each bitmap into fixed 256 KiB
/// buffers (4 bytes a pixel) and packs it into an atlas 512 px wide or more, checking neither:
/// through it, a glyph is at most kMaxGlyphSide px on a side and kMaxGlyphPixels in all.
inline constexpr int kMaxGlyphLines = 4;
inline constexpr int kMaxGlyphSide = 500;
inline constexpr int kMaxGlyphPixels = 60000;
bool glyph_bitmap_fits(long width, long height, const AtlasSize& atlas);

/// True for a file under a system font folder (/usr/share/fonts, written by the package
/// manager): ImGui's stb_truetype, which trusts a file's offsets, may read it. An atlas with any
/// other font file is rasterised through FreeType only.
bool is_system_font(const std::string& path);

/// WORKAROUND(FreeType 2.12.1): refuses an OpenType font with CFF outlines ('OTTO') from outside
/// /usr/share: such a file's glyphs would be loaded by FreeType's CFF reader through ImGui's
/// FreeType builder, where fuzz/fuzz_font.cpp found a corrupt file that frees a wild pointer.
/// TrueType outlines, and the installed fonts (STIX is CFF), are unaffected. Throws
/// FontError naming the file, `what` as in load_font_file.
void refuse_untrusted_cff(const std::vector<unsigned char>& bytes, const std::string& path, const std::string& what);

/// (hhea ascender − descender) / head unitsPerEm of a checked font file (load_font_file): ImGui
/// sizes a font by that line height, so a font is em px tall at em × line_per_em px.
float line_per_em(const std::vector<unsigned char>& font_file);

/// A font file that cannot be used; what() is one line.
struct FontError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Code points of a UTF-8 string. Invalid bytes decode to U+FFFD (which no range contains, so a
/// coverage test catches them).
std::u32string decode_utf8(std::string_view utf8);

}  // namespace rotviz::render::gl::font
