// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/font_metrics.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

#include "rotviz/text/utf8.hpp"

namespace rotviz::render::figure {

namespace {

/// What one glyph measures, in font units: read once.
struct Glyph {
  bool present = false;
  FT_Pos advance = 0;                 ///< horizontal advance
  std::optional<FT_Pos> ink_top;      ///< the top of its ink above the baseline; none: no ink (a space)
};

struct Face {
  FT_Face face = nullptr;
  std::map<char32_t, Glyph> glyphs;
};

/// One FreeType library and its faces, by file, for the process; measured pieces cached by
/// (file, text, size): a figure measures the same dozen labels again every frame.
class Faces {
 public:
  /// Runs `f(face, glyph)` with the lock held.
  template <class F>
  auto with_glyph(const std::string& file, char32_t cp, F&& f) {
    const std::lock_guard lock(mutex_);
    Face& face = open(file);
    return f(face.face, glyph(face, cp));
  }
  RunMetrics piece(const std::string& file, std::string_view text, float em_px) {
    const std::lock_guard lock(mutex_);
    const auto key = std::make_tuple(file, std::string(text), em_px);
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
    Face& face = open(file);
    RunMetrics m;
    if (face.face->units_per_EM > 0) {
      const float scale = em_px / static_cast<float>(face.face->units_per_EM);
      for (const char32_t cp : text::decode_utf8(text)) {
        const Glyph& g = glyph(face, cp);
        if (!g.present) continue;
        m.advance += std::round(static_cast<float>(g.advance) * scale);
        if (g.ink_top) m.ink_top = std::max(m.ink_top, static_cast<float>(*g.ink_top) * scale);
      }
    }
    if (cache_.size() >= kMaxCache) cache_.clear();
    cache_.emplace(key, m);
    return m;
  }

 private:
  static constexpr std::size_t kMaxCache = 4096;  // bounded: sizes vary with the figure

  Face& open(const std::string& file) {
    if (const auto it = faces_.find(file); it != faces_.end()) return it->second;
    if (library_ == nullptr && FT_Init_FreeType(&library_) != 0) throw LabelFontError("label font: FreeType cannot start");
    refuse_untrusted_cff_file(file);
    FT_Face face = nullptr;
    if (FT_New_Face(library_, file.c_str(), 0, &face) != 0) {
      // The label font was checked when it was found: this is an installed font that fontconfig
      // chose for a character the label font lacks, and it is broken.
      std::error_code ec;
      const char* why = !std::filesystem::exists(file, ec)         ? "the file is missing"
                        : std::filesystem::file_size(file, ec) == 0 ? "the file is empty"
                                                                     : "FreeType cannot read it";
      throw LabelFontError("cannot use the overlay font " + file + ": " + why +
                           " (reinstall the package that holds it — dpkg -S " + file +
                           " names it —; or draw without the overlay: --no-overlay --no-labels)");
    }
    if (face->charmap == nullptr || FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0) {
      FT_Done_Face(face);
      throw LabelFontError("font " + file + ": no Unicode character map");
    }
    return faces_[file] = Face{face, {}};
  }
  static const Glyph& glyph(Face& f, char32_t cp) {
    if (const auto it = f.glyphs.find(cp); it != f.glyphs.end()) return it->second;
    Glyph g;
    const FT_UInt index = FT_Get_Char_Index(f.face, cp);
    // Font units (no scaling, no hinting): the width the font was designed with.
    if (index != 0 && FT_Load_Glyph(f.face, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0) {
      g.present = true;
      g.advance = f.face->glyph->metrics.horiAdvance;
      if (f.face->glyph->metrics.height > 0) g.ink_top = f.face->glyph->metrics.horiBearingY;
    }
    return f.glyphs[cp] = g;
  }

  std::mutex mutex_;
  FT_Library library_ = nullptr;
  std::map<std::string, Face> faces_;
  std::map<std::tuple<std::string, std::string, float>, RunMetrics> cache_;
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

float glyph_advance(const std::string& file, char32_t cp, float em_px) {
  return faces().with_glyph(file, cp, [&](FT_Face face, const Glyph& g) {
    const float em = static_cast<float>(face->units_per_EM > 0 ? face->units_per_EM : 1000);
    return g.present ? static_cast<float>(g.advance) / em * em_px : 0.0f;
  });
}

RunMetrics measure_piece(const std::string& file, std::string_view text, float em_px) {
  return faces().piece(file, text, em_px);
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

}  // namespace rotviz::render::figure
