// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/label_metrics.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <tuple>

#include "rotviz/text/utf8.hpp"

namespace rotviz::render {

namespace {

/// One FreeType library and its faces, by file, for the process; results cached by
/// (file, text, size): a figure measures the same dozen runs again every frame.
struct Faces {
  std::mutex mutex;
  FT_Library library = nullptr;
  std::map<std::string, FT_Face> faces;
  std::map<std::tuple<std::string, std::string, float>, RunMetrics> cache;
  static constexpr std::size_t kMaxCache = 4096;  // bounded: sizes vary with the figure

  FT_Face face(const std::string& file) {
    if (library == nullptr && FT_Init_FreeType(&library) != 0)
      throw LabelFontError("label font: FreeType cannot start");
    if (const auto it = faces.find(file); it != faces.end()) return it->second;
    refuse_untrusted_cff_file(file);
    FT_Face f = nullptr;
    if (FT_New_Face(library, file.c_str(), 0, &f) != 0) throw LabelFontError("label font: FreeType cannot read " + file);
    faces.emplace(file, f);
    return f;
  }
};

Faces& faces() {
  static Faces* f = new Faces;  // never destroyed: measurements may run while the process exits
  return *f;
}

}  // namespace

void refuse_untrusted_cff_file(const std::string& file) {
  char magic[4] = {};
  std::ifstream(file, std::ios::binary).read(magic, 4);
  if (std::string_view(magic, 4) != "OTTO") return;  // CFF outlines: only what the package manager installed
  std::error_code ec;
  const std::string real = std::filesystem::weakly_canonical(file, ec).string();
  if (ec || real.rfind("/usr/share/", 0) != 0)
    throw LabelFontError("label font: " + file +
                         ": an OpenType font with CFF outlines is read only from the installed font folders "
                         "(under /usr/share): give a TrueType (.ttf) font, or install this one");
}

RunMetrics measure_piece(const std::string& file, std::string_view text, float em_px) {
  Faces& all = faces();
  std::lock_guard lock(all.mutex);
  const auto key = std::make_tuple(file, std::string(text), em_px);
  if (const auto it = all.cache.find(key); it != all.cache.end()) return it->second;
  FT_Face face = all.face(file);
  RunMetrics m;
  if (face->units_per_EM > 0) {
    const float scale = em_px / static_cast<float>(face->units_per_EM);
    for (const char32_t cp : text::decode_utf8(text)) {
      const FT_UInt glyph = FT_Get_Char_Index(face, cp);
      if (glyph == 0 || FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0)
        continue;
      m.advance += std::round(static_cast<float>(face->glyph->metrics.horiAdvance) * scale);
      if (face->glyph->metrics.height > 0)
        m.ink_top = std::max(m.ink_top, static_cast<float>(face->glyph->metrics.horiBearingY) * scale);
    }
  }
  if (all.cache.size() >= Faces::kMaxCache) all.cache.clear();
  all.cache.emplace(key, m);
  return m;
}

RunMetrics measure_run(const LabelFont& font, const LabelRun& run, float em_px) {
  RunMetrics m;
  for (const auto& [file, piece] : font.pieces(run.face, run.text)) {
    const RunMetrics p = measure_piece(file, piece, em_px);
    m.advance += p.advance;
    m.ink_top = std::max(m.ink_top, p.ink_top);
  }
  return m;
}

}  // namespace rotviz::render
