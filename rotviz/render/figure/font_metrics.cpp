// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/font_metrics.hpp"
#include "rotviz/render/figure/label_metrics.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_ADVANCES_H

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace rotviz::render {

namespace {

/// One file's face and the advances read from it (in em), by code point; a missing glyph is 0.
struct Face {
  FT_Face face = nullptr;
  std::map<char32_t, std::pair<bool, float>> glyphs;  // cp → (has a glyph, advance / em)
};

class Faces {
 public:
  ~Faces() {
    for (auto& [file, f] : faces_) FT_Done_Face(f.face);
    if (library_ != nullptr) FT_Done_FreeType(library_);
  }
  std::pair<bool, float> glyph(const std::string& file, char32_t cp) {
    const std::lock_guard lock(mutex_);
    Face& f = open(file);
    if (const auto it = f.glyphs.find(cp); it != f.glyphs.end()) return it->second;
    const FT_UInt index = FT_Get_Char_Index(f.face, cp);
    FT_Fixed units = 0;
    // Font units (no scaling, no hinting): the width the font was designed with.
    const bool ok = index != 0 && FT_Get_Advance(f.face, index, FT_LOAD_NO_SCALE, &units) == 0;
    const float em = static_cast<float>(f.face->units_per_EM > 0 ? f.face->units_per_EM : 1000);
    return f.glyphs[cp] = {ok, ok ? static_cast<float>(units) / em : 0.0f};
  }

 private:
  Face& open(const std::string& file) {
    if (const auto it = faces_.find(file); it != faces_.end()) return it->second;
    if (library_ == nullptr && FT_Init_FreeType(&library_) != 0) throw std::runtime_error("FreeType cannot start");
    refuse_untrusted_cff_file(file);
    FT_Face face = nullptr;
    if (FT_New_Face(library_, file.c_str(), 0, &face) != 0) {
      // An installed font (fontconfig chose it for a character the label font lacks) is broken.
      std::error_code ec;
      const char* why = !std::filesystem::exists(file, ec)       ? "the file is missing"
                        : std::filesystem::file_size(file, ec) == 0 ? "the file is empty"
                                                                     : "FreeType cannot read it";
      throw std::runtime_error("cannot use the overlay font " + file + ": " + why +
                               " (reinstall the package that holds it — dpkg -S " + file +
                               " names it —; or draw without the overlay: --no-overlay --no-labels)");
    }
    if (face->charmap == nullptr || FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0) {
      FT_Done_Face(face);
      throw std::runtime_error("font " + file + ": no Unicode character map");
    }
    return faces_[file] = Face{face, {}};
  }
  std::mutex mutex_;
  FT_Library library_ = nullptr;
  std::map<std::string, Face> faces_;
};

Faces& faces() {
  static Faces f;
  return f;
}

}  // namespace

float glyph_advance(const std::string& file, char32_t cp, float em_px) { return faces().glyph(file, cp).second * em_px; }

bool has_glyph(const std::string& file, char32_t cp) { return faces().glyph(file, cp).first; }

}  // namespace rotviz::render
