// SPDX-License-Identifier: MIT
#pragma once
/// The label font: a family name or a font file, found through fontconfig, as the files each
/// backend loads — the italic face (letters), the upright face (digits, signs, words, scripts)
/// and the bold italic face (VectorDecoration::bold). The default is STIX General (fonts-stix),
/// a font made for mathematics whose italic has the Greek letters too (Latin Modern's text
/// italic has no lowercase Greek). A character a face lacks comes from the font fontconfig
/// offers for it in that style.
/// No GL, no cairo: both backends ask here, so the PNG and the vector files use the same files.

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotviz/render/figure/label_text.hpp"

namespace rotviz::render::figure {

/// The family fontconfig is asked for when no --label-font / [style] label_typeface is given.
inline constexpr const char* kDefaultLabelFont = "STIXGeneral";

/// A label font that cannot be found or used; what() is one line naming the font and where it
/// was looked for.
struct LabelFontError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LabelFont {
 public:
  /// `spec`: a fontconfig family ("STIXGeneral", "Latin Modern Roman") or a font file (a path
  /// with a '/' or ending in .otf/.ttf/.ttc: its family's upright and bold italic faces come
  /// from fontconfig, the file itself when there are none). Throws LabelFontError, also for a
  /// file that is not TrueType or OpenType. Thread-safe; the fonts found are kept for the
  /// process, one per set of files (spellings of one family share it, so a stream of case
  /// variants cannot grow the cache: it holds at most kMaxSpellings names).
  static const LabelFont& find(std::string_view spec);
  static constexpr std::size_t kMaxSpellings = 256;
  LabelFont() = default;
  ~LabelFont();  ///< releases the faces' character sets

  const std::string& spec() const { return spec_; }
  const std::string& family() const { return family_; }
  /// The file of `face`.
  const std::string& file(LabelFace face) const { return files_[static_cast<int>(face)]; }
  /// The file that draws `cp` in `face`: the face's own, or fontconfig's fallback for it.
  const std::string& file_for(LabelFace face, char32_t cp) const;
  /// `text` in `face` split where the file changes: (file, text) pairs in order.
  std::vector<std::pair<std::string, std::string>> pieces(LabelFace face, std::string_view text) const;

 private:
  std::string spec_, family_;
  std::string files_[kLabelFaceCount];
  const void* charsets_[kLabelFaceCount] = {};  // per face: its file's FcCharSet (kept for the process)
  mutable std::mutex mutex_;  // guards fallback_ (the explorer draws PNGs and PDFs on several threads)
  mutable std::map<std::pair<int, char32_t>, std::string> fallback_;
};

}  // namespace rotviz::render::figure
