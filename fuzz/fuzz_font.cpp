// SPDX-License-Identifier: MIT
/// A label font file as anyone may give it (--label-font, a scene's label_typeface): the checks
/// rotviz makes before a font reaches the atlas (rotviz/render/gl/font.cpp load_font_file, then
/// glyphs_through_freetype over the labels' characters at the atlas size), then what the overlay
/// does with a file
/// that is not a system font: an ImGui atlas of those glyphs built through FreeType only
/// (rotviz/render/gl/overlay.cpp). Bad input must be a FontError with a one-line message; a font
/// that passes must build an atlas holding a glyph for each character it was said to have.
/// Seeds: fuzz/make_font_seeds.py writes truncated and offset-corrupted TTF/OTF files made from
/// the installed DejaVu Sans and STIX fonts (scripts/fuzz.sh runs it; no font file is committed).
#include <imgui.h>
#include <imgui_freetype.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/fuzz_support.hpp"
#include "rotviz/render/gl/font.hpp"

namespace {
constexpr float kLinePx = 18.0f;  // the atlas size: the overlay's label line at 1280×720
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1 << 20)) return -1;
  using namespace rotviz::render;
  using rotviz::fuzz::violated;
  const auto path = rotviz::fuzz::write_temp_file("label.otf", std::string_view(reinterpret_cast<const char*>(data), size));
  std::vector<char32_t> asked;
  for (char32_t c = 0x20; c < 0x7F; ++c) asked.push_back(c);
  for (const char32_t c : std::u32string_view(U"αβγδεθλμπρσφψωΩΦΔ₀₁₂⁺⁻−×·′")) asked.push_back(c);
  std::vector<unsigned char> bytes;
  std::vector<char32_t> has;
  try {
    bytes = gl::font::load_font_file(path.c_str(), "label font");
    gl::font::refuse_untrusted_cff(bytes, path.string(), "label font");
    has = gl::font::glyphs_through_freetype(bytes, asked, path.string(), "label font", gl::font::AtlasSize{kLinePx, true});
  } catch (const gl::font::FontError& e) {
    rotviz::fuzz::check_one_line("font", e.what());
    return 0;
  }
  if (has.empty()) return 0;  // the overlay leaves such a file out
  std::vector<ImWchar> ranges;
  for (const char32_t c : has) ranges.insert(ranges.end(), {static_cast<ImWchar>(c), static_cast<ImWchar>(c)});
  ranges.push_back(0);
  ImFontAtlas atlas;
  ImFontConfig config;
  config.FontDataOwnedByAtlas = false;
  config.OversampleH = config.OversampleV = 1;
  ImFont* f = atlas.AddFontFromMemoryTTF(bytes.data(), static_cast<int>(bytes.size()), kLinePx, &config, ranges.data());
  if (f == nullptr) violated("AddFontFromMemoryTTF: no font");
  atlas.FontBuilderIO = ImGuiFreeType::GetBuilderForFreeType();
  atlas.FontBuilderFlags = ImGuiFreeTypeBuilderFlags_NoHinting;
  atlas.Flags |= ImFontAtlasFlags_NoMouseCursors;
  if (!atlas.Build()) return 0;  // ImGui's builder gave up cleanly: the overlay reports it
  for (const char32_t c : has)
    if (f->FindGlyphNoFallback(static_cast<ImWchar>(c)) == nullptr) violated("atlas: a glyph FreeType found is missing");
  return 0;
}
