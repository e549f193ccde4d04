// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/font.hpp"

#include "rotviz/text/utf8.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <memory>

#ifndef ROTVIZ_FONT_SANS
#error "ROTVIZ_FONT_SANS (path of DejaVuSans.ttf) is set by render/CMakeLists.txt"
#endif
#ifndef ROTVIZ_FONT_MONO
#error "ROTVIZ_FONT_MONO (path of DejaVuSansMono.ttf) is set by render/CMakeLists.txt"
#endif

namespace rotviz::render::gl::font {

const char* sans_path() { return ROTVIZ_FONT_SANS; }
const char* mono_path() { return ROTVIZ_FONT_MONO; }

std::vector<unsigned char> load_font_file(const char* path, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    if (!what.empty()) return FontError(what + ": " + std::string(path) + ": " + why + " (give a TrueType or OpenType font)");
    return FontError("cannot use the overlay font " + std::string(path) + ": " + why +
                     " (reinstall it: apt-get install --reinstall fonts-dejavu-core; or draw without the overlay: "
                     "--no-overlay --no-labels)");
  };
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in) throw fail(std::filesystem::exists(path, ec) ? "it cannot be read" : "the file is missing");
  if (!std::filesystem::is_regular_file(path, ec)) throw fail("it is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > (std::uintmax_t{64} << 20)) throw fail("it is not a font file of a sensible size");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()))) {
    throw fail("it cannot be read");
  }
  if (bytes.empty()) throw fail("the file is empty");
  const auto be16 = [&](std::size_t at) { return std::uint32_t{bytes[at]} << 8 | bytes[at + 1]; };
  const auto be32 = [&](std::size_t at) { return be16(at) << 16 | be16(at + 2); };
  if (bytes.size() < 12) throw fail("it is too short to be a font");
  const std::uint32_t version = be32(0);
  if (version != 0x00010000u && version != 0x74727565u /* 'true' */ && version != 0x4F54544Fu /* 'OTTO' */) {
    throw fail("it is not a TrueType or OpenType font");
  }
  const std::size_t tables = be16(4);
  if (12 + 16 * tables > bytes.size()) throw fail("its table directory is cut short (a truncated file)");
  std::vector<std::string> found;
  for (std::size_t t = 0; t < tables; ++t) {
    const std::size_t at = 12 + 16 * t;
    const std::uint64_t offset = be32(at + 8), length = be32(at + 12);
    if (offset + length > bytes.size()) throw fail("a table lies past its end (a truncated or corrupt file)");
    found.emplace_back(reinterpret_cast<const char*>(bytes.data() + at), 4);
  }
  for (const char* needed : {"cmap", "head", "hhea", "hmtx", "maxp"}) {
    if (std::find(found.begin(), found.end(), needed) == found.end()) {
      throw fail(std::string("it has no ") + needed + " table (a corrupt file)");
    }
  }
  return bytes;
}

bool glyph_bitmap_fits(long width, long height, const AtlasSize& atlas) {
  const double side = std::max(1.0f, atlas.line_px) * kMaxGlyphLines;
  if (width < 0 || height < 0 || width > side || height > side) return false;
  return !atlas.freetype_builder || (width <= kMaxGlyphSide && height <= kMaxGlyphSide && width * height <= kMaxGlyphPixels);
}

namespace {

std::string hex(char32_t cp) {
  char text[16];
  std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(cp));
  return text;
}

/// One FreeType library and face of a font file in memory (one library per call: FreeType's
/// library is not shared between threads).
struct FreeTypeFace {
  std::unique_ptr<FT_LibraryRec_, FT_Error (*)(FT_Library)> lib{nullptr, FT_Done_FreeType};
  std::unique_ptr<FT_FaceRec_, FT_Error (*)(FT_Face)> face{nullptr, FT_Done_Face};
  const std::string& path;
  const std::string& what;

  FontError fail(const std::string& why) const {
    return FontError((what.empty() ? "overlay font" : what) + ": " + path + ": " + why + " (give a TrueType or OpenType font)");
  }
  FreeTypeFace(const std::vector<unsigned char>& bytes, const std::string& path_, const std::string& what_) : path(path_), what(what_) {
    FT_Library l = nullptr;
    if (FT_Init_FreeType(&l) != 0) throw fail("FreeType cannot start");
    lib.reset(l);
    FT_Face f = nullptr;
    if (FT_New_Memory_Face(l, bytes.data(), static_cast<FT_Long>(bytes.size()), 0, &f) != 0) {
      throw fail("FreeType cannot read it (a corrupt or truncated file)");
    }
    face.reset(f);
    if (FT_Select_Charmap(f, FT_ENCODING_UNICODE) != 0) throw fail("it has no Unicode character map");
  }
  /// ImGui sizes a font by its line, ascender − descender: a line far from an em (a few units
  /// of thousands) makes every glyph huge, or nothing.
  FontError bad_line() const {
    char text[32];
    const FT_Face f = face.get();
    std::snprintf(text, sizeof text, "%.3g", f->units_per_EM > 0 ? (f->ascender - f->descender) / double(f->units_per_EM) : 0.0);
    return fail("its line (ascender − descender) is " + std::string(text) + " em: a corrupt font");
  }
  /// The face at a `line_px` line, as ImGui's FreeType builder (imgui_freetype.cpp, 1.86,
  /// SetPixelHeight) requests it.
  void set_line(std::uint32_t line_px) const {
    FT_Size_RequestRec request{FT_SIZE_REQUEST_TYPE_REAL_DIM, 0, static_cast<FT_Long>(line_px) * 64, 0, 0};
    if (FT_Request_Size(face.get(), &request) != 0) throw fail("FreeType cannot size it (a corrupt file)");
    const double em_px = FT_MulFix(face->units_per_EM, face->size->metrics.y_scale) / 64.0;
    if (em_px > kMaxGlyphLines * double(line_px) || em_px * kMaxGlyphLines < line_px) throw bad_line();
  }
  /// Throws when the loaded glyph of `cp`'s bitmap (its outline's box rounded out, as the
  /// rasteriser makes it) would not fit `atlas` at `line_px`.
  void check_bitmap(char32_t cp, const AtlasSize& atlas, long line_px) const {
    if (face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) return;
    FT_BBox box;  // in 26.6 pixels
    FT_Outline_Get_CBox(&face->glyph->outline, &box);
    const auto px = [](FT_Pos lo, FT_Pos hi) { return static_cast<long>((((hi + 63) & -64) - (lo & -64)) / 64); };
    const long w = px(box.xMin, box.xMax), h = px(box.yMin, box.yMax);
    if (glyph_bitmap_fits(w + 2, h + 2, atlas)) return;  // + 2: ImGui's padding and FreeType's rounding
    const bool lines = w + 2 > kMaxGlyphLines * line_px || h + 2 > kMaxGlyphLines * line_px;
    throw fail("the glyph of " + hex(cp) + " would be " + std::to_string(w) + "×" + std::to_string(h) + " px at a " +
               std::to_string(line_px) + " px line, more than " +
               (lines ? std::to_string(kMaxGlyphLines) + " lines (a corrupt font)"
                      : std::string("the overlay's atlas holds (draw the labels smaller, or install the font)")));
  }
};

}  // namespace

std::vector<char32_t> glyphs_through_freetype(const std::vector<unsigned char>& bytes, const std::vector<char32_t>& cps,
                                              const std::string& path, const std::string& what,
                                              const std::optional<AtlasSize>& atlas) {
  const FreeTypeFace ft(bytes, path, what);
  if (atlas && atlas->line_px < 1.0f) throw ft.bad_line();
  const auto line_px = atlas ? static_cast<std::uint32_t>(std::min(atlas->line_px, 65535.0f)) : 0u;
  const bool sized = line_px > 0;
  if (sized) ft.set_line(line_px);
  // LoadGlyph's flags in ImGui's FreeType builder with ImGuiFreeTypeBuilderFlags_NoHinting.
  const FT_Int32 flags = FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP | (sized ? 0 : FT_LOAD_NO_SCALE);
  std::vector<char32_t> found;
  for (const char32_t cp : cps) {
    const FT_UInt glyph = FT_Get_Char_Index(ft.face.get(), cp);
    if (glyph == 0) continue;
    if (FT_Load_Glyph(ft.face.get(), glyph, flags) != 0) throw ft.fail("the glyph of " + hex(cp) + " is corrupt");
    if (sized) ft.check_bitmap(cp, *atlas, static_cast<long>(line_px));
    found.push_back(cp);
  }
  return found;
}

bool is_system_font(const std::string& path) {
  std::error_code ec;
  const std::string real = std::filesystem::weakly_canonical(path, ec).string();
  return !ec && real.rfind("/usr/share/fonts/", 0) == 0;
}

void refuse_untrusted_cff(const std::vector<unsigned char>& bytes, const std::string& path, const std::string& what) {
  const bool cff = bytes.size() >= 4 && bytes[0] == 'O' && bytes[1] == 'T' && bytes[2] == 'T' && bytes[3] == 'O';
  if (!cff) return;
  // Installed by the package manager: /usr/share (fonts-lmodern's Latin Modern is in texmf).
  std::error_code ec;
  const std::string real = std::filesystem::weakly_canonical(path, ec).string();
  if (!ec && real.rfind("/usr/share/", 0) == 0) return;
  throw FontError((what.empty() ? std::string("font") : what) + ": " + path +
                  ": an OpenType font with CFF outlines is read only from the installed font folders "
                  "(under /usr/share): give a TrueType (.ttf) font, or install this one");
}

float line_per_em(const std::vector<unsigned char>& b) {
  const auto be16 = [&](std::size_t at) { return std::uint32_t{b[at]} << 8 | b[at + 1]; };
  const auto be32 = [&](std::size_t at) { return be16(at) << 16 | be16(at + 2); };
  std::size_t head = 0, hhea = 0;
  for (std::size_t t = 0, n = be16(4); t < n; ++t) {  // load_font_file checked the directory
    const std::size_t at = 12 + 16 * t;
    const std::string tag(reinterpret_cast<const char*>(b.data() + at), 4);
    if (tag == "head") head = be32(at + 8);
    if (tag == "hhea") hhea = be32(at + 8);
  }
  if (head == 0 || hhea == 0 || head + 20 > b.size() || hhea + 8 > b.size()) return 1.2f;
  const float units = static_cast<float>(be16(head + 18));
  const auto ascent = static_cast<std::int16_t>(be16(hhea + 4)), descent = static_cast<std::int16_t>(be16(hhea + 6));
  return units > 0 && ascent - descent > 0 ? static_cast<float>(ascent - descent) / units : 1.2f;
}

std::u32string decode_utf8(std::string_view s) { return text::decode_utf8(s); }

}  // namespace rotviz::render::gl::font
