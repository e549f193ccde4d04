// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/overlay_fonts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <imgui.h>
#include <imgui_freetype.h>

#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_text.hpp"
#include "rotviz/render/gl/font.hpp"
#include "rotviz/render/gl/imgui_backend.hpp"

namespace rotviz::render::gl {

namespace {

static_assert(sizeof(ImWchar) == sizeof(std::uint16_t), "ImGui 1.86 built with 16-bit ImWchar");

/// The label font's face a font draws from.
figure::LabelFace face_of(OverlayFont f) {
  switch (f) {
    case OverlayFont::label:
    case OverlayFont::text_italic:
    case OverlayFont::superscript_italic: return figure::LabelFace::italic;
    case OverlayFont::label_bold: return figure::LabelFace::bold_italic;
    default: return figure::LabelFace::upright;
  }
}

/// A font's em: the labels' or the panel's, scripts at kScriptScale of it.
float em_of(OverlayFont f, const AtlasGlyphs& g) {
  switch (f) {
    case OverlayFont::text:
    case OverlayFont::text_italic: return g.panel_em;
    case OverlayFont::superscript:
    case OverlayFont::superscript_italic: return std::round(figure::kScriptScale * g.panel_em);
    case OverlayFont::label_script: return std::round(g.label_em * figure::kScriptScale);
    default: return g.label_em;
  }
}

/// ImGui glyph ranges of `cps`: sorted, merged [first, last] pairs below U+10000, zero-terminated.
std::vector<std::uint16_t> ranges_of(std::vector<char32_t> cps) {
  std::sort(cps.begin(), cps.end());
  cps.erase(std::unique(cps.begin(), cps.end()), cps.end());
  std::vector<std::uint16_t> r;
  for (std::size_t i = 0; i < cps.size();) {
    std::size_t j = i;
    while (j + 1 < cps.size() && cps[j + 1] == cps[j] + 1) ++j;
    if (cps[i] <= 0xFFFF) r.insert(r.end(), {static_cast<std::uint16_t>(cps[i]), static_cast<std::uint16_t>(std::min<char32_t>(cps[j], 0xFFFF))});
    i = j + 1;
  }
  r.push_back(0);
  return r;
}

}  // namespace

void AtlasGlyphs::add(OverlayFont font, std::string_view utf8) {
  for (const char32_t cp : font::decode_utf8(utf8)) cps[static_cast<int>(font)].insert(cp);
}

bool AtlasGlyphs::holds(const AtlasGlyphs& wanted) const {
  if (!same_sizes(wanted)) return false;
  for (int f = 0; f < kOverlayFontCount; ++f)
    if (!std::includes(cps[f].begin(), cps[f].end(), wanted.cps[f].begin(), wanted.cps[f].end())) return false;
  return true;
}

OverlayFonts::OverlayFonts() = default;
OverlayFonts::~OverlayFonts() = default;

void OverlayFonts::ensure(const AtlasGlyphs& wanted, ImGuiGlRenderer& backend) {
  if (built_ && held_.holds(wanted)) return;
  AtlasGlyphs glyphs = wanted;
  if (built_ && held_.same_sizes(wanted))  // a new glyph: keep the old ones, so the next frame needs no rebuild either
    for (int f = 0; f < kOverlayFontCount; ++f) glyphs.cps[f].insert(held_.cps[f].begin(), held_.cps[f].end());
  if (held_.typeface != wanted.typeface) files_.clear();  // only this typeface's files are kept: a stream of families stays bounded
  build(glyphs, backend);
}

bool OverlayFonts::has_glyph(char32_t cp, OverlayFont f) const {
  const ImFont* font = this->font(f);
  return font != nullptr && cp <= 0xFFFF && font->FindGlyphNoFallback(static_cast<ImWchar>(cp)) != nullptr;
}

/// Per file of `role`'s face, the characters it draws (the face's own file first in ImGui's
/// order, and present even when it draws none of them).
std::map<std::string, std::vector<char32_t>> OverlayFonts::files_of(const figure::LabelFont& lf, OverlayFont role) const {
  std::map<std::string, std::vector<char32_t>> out;
  const figure::LabelFace face = face_of(role);
  for (const char32_t cp : held_.cps[static_cast<int>(role)]) out[lf.file_for(face, cp)].push_back(cp);
  out[lf.file(face)];
  return out;
}

/// stb_truetype trusts a file's offsets: only fonts the package manager installed reach it. With
/// any other file the whole atlas goes through FreeType (its glyphs bounded by font::AtlasSize).
bool OverlayFonts::needs_freetype(const figure::LabelFont& lf) const {
  for (int f = 0; f < kOverlayFontCount; ++f)
    if (!held_.cps[f].empty())
      for (const auto& entry : files_of(lf, static_cast<OverlayFont>(f)))
        if (!font::is_system_font(entry.first)) return true;
  return false;
}

std::vector<unsigned char>& OverlayFonts::file_bytes(const std::string& file) {
  auto& bytes = files_[file];
  try {  // a label font's file is the user's: its error is a LabelFontError, like every label font's
    if (bytes.empty()) bytes = font::load_font_file(file.c_str(), label_what_);
    font::refuse_untrusted_cff(bytes, file, label_what_);
  } catch (const font::FontError& e) {
    files_.erase(file);
    throw figure::LabelFontError(e.what());
  }
  return bytes;
}

void OverlayFonts::build(const AtlasGlyphs& glyphs, ImGuiGlRenderer& backend) {
  // Resolved before the atlas is cleared, and built_ is false until the atlas is whole again:
  // a font that fails leaves nothing half-built for the next figure (it rebuilds).
  const figure::LabelFont& lf = figure::LabelFont::find(glyphs.typeface);
  label_what_ = "label font \"" + lf.spec() + "\"";
  built_ = false;
  held_ = glyphs;
  std::fill(std::begin(fonts_), std::end(fonts_), nullptr);
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ranges_.clear();
  const bool freetype_atlas = needs_freetype(lf);
  for (int f = 0; f < kOverlayFontCount; ++f)
    if (!held_.cps[f].empty()) fonts_[f] = add_font(lf, static_cast<OverlayFont>(f), em_of(static_cast<OverlayFont>(f), held_), freetype_atlas);
  io.Fonts->FontBuilderIO = freetype_atlas ? ImGuiFreeType::GetBuilderForFreeType() : nullptr;
  io.Fonts->FontBuilderFlags = ImGuiFreeTypeBuilderFlags_NoHinting;  // as unhinted as stb_truetype's
  io.Fonts->Flags |= ImFontAtlasFlags_NoMouseCursors;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  if (!io.Fonts->Build()) throw std::runtime_error("overlay: building the font atlas failed");
  io.Fonts->GetTexDataAsAlpha8(&pixels, &w, &h);
  io.Fonts->SetTexID(backend.upload_atlas(pixels, w, h));
  io.Fonts->ClearTexData();  // the GL texture has it now
  built_ = true;
  ++builds_;
}

/// One font of the atlas: its face's file, then (merged into it) the files fontconfig gives for
/// the characters that face lacks (label_font.hpp). Each file is given only the characters
/// FreeType finds in it, and a file with none is left out: ImGui cannot start a font from a file
/// without glyphs (it crashed on STIXVariants, which has no letters).
ImFont* OverlayFonts::add_font(const figure::LabelFont& lf, OverlayFont role, float em, bool freetype_atlas) {
  std::map<std::string, std::vector<char32_t>> cps = files_of(lf, role);
  const std::string& main_file = lf.file(face_of(role));
  std::vector<std::string> order{main_file};
  for (const auto& entry : cps)
    if (entry.first != main_file) order.push_back(entry.first);
  ImFont* f = nullptr;
  std::size_t found = 0;
  const auto add = [&](const std::string& file, const std::vector<char32_t>& asked) {
    std::vector<char32_t> has = checked_glyphs(file, asked, em, freetype_atlas);
    found += has.size();
    if (ImFont* added = add_file(file, std::move(has), em, f != nullptr); f == nullptr) f = added;
  };
  for (const std::string& file : order) add(file, cps[file]);
  if (f == nullptr) throw figure::LabelFontError(label_what_ + ": none of its files has a glyph for the labels' characters");
  // A character no file has is drawn as ImGui's fallback, '?' (the atlas of every printable
  // glyph held it; without it ImGui would draw the font's last glyph instead).
  if (found < held_.cps[static_cast<int>(role)].size()) add(main_file, {U'?'});
  return f;
}

/// The characters of `cps` that `file` has, each loaded by FreeType at the size the atlas is
/// asked for: its bitmap is bounded there.
std::vector<char32_t> OverlayFonts::checked_glyphs(const std::string& file, const std::vector<char32_t>& cps, float em,
                                                   bool freetype_atlas) {
  const std::vector<unsigned char>& bytes = file_bytes(file);
  try {
    return font::glyphs_through_freetype(bytes, cps, file, label_what_, font::AtlasSize{em * font::line_per_em(bytes), freetype_atlas});
  } catch (const font::FontError& e) {
    files_.erase(file);
    throw figure::LabelFontError(e.what());
  }
}

/// `cps` of `file` at `em` added to the atlas (merged into the font added last when `merge`);
/// null when none of them lies in the 16-bit range ImGui holds.
ImFont* OverlayFonts::add_file(const std::string& file, std::vector<char32_t> cps, float em, bool merge) {
  std::vector<std::uint16_t> r = ranges_of(std::move(cps));
  if (r.size() < 3) return nullptr;
  ranges_.push_back(std::move(r));
  // Glyphs go to whole pixels (ImGui rounds text positions too), so no oversampling: each
  // glyph is rasterised once, on the pixel grid, as crisp as stb_truetype makes it.
  ImFontConfig config;
  config.OversampleH = 1;
  config.OversampleV = 1;
  config.PixelSnapH = true;
  config.MergeMode = merge;
  config.FontDataOwnedByAtlas = false;  // the atlas borrows the bytes, kept in files_
  std::vector<unsigned char>& bytes = files_.at(file);
  const float px = em * font::line_per_em(bytes);  // ImGui's size is the font's line height
  const auto* glyphs = reinterpret_cast<const ImWchar*>(ranges_.back().data());
  ImFont* f = ImGui::GetIO().Fonts->AddFontFromMemoryTTF(bytes.data(), static_cast<int>(bytes.size()), px, &config, glyphs);
  if (f == nullptr) throw std::runtime_error("overlay: cannot load the font " + file);
  return f;
}

}  // namespace rotviz::render::gl
