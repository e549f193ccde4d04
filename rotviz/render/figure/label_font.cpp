// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/label_font.hpp"

#include "rotviz/text/utf8.hpp"

#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

namespace rotviz::render::figure {

namespace {

struct PatternDeleter {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using Pattern = std::unique_ptr<FcPattern, PatternDeleter>;

FcConfig* config() {
  static FcConfig* c = [] {
    if (!FcInit()) throw LabelFontError("label font: fontconfig cannot start (is fontconfig-config installed?)");
    return FcConfigGetCurrent();
  }();
  return c;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool looks_like_a_file(std::string_view spec) {
  const std::string l = lower(spec);
  const auto ends = [&](std::string_view e) { return l.size() >= e.size() && l.compare(l.size() - e.size(), e.size(), e) == 0; };
  return spec.find('/') != std::string_view::npos || ends(".otf") || ends(".ttf") || ends(".ttc");
}

/// The folders fontconfig searches (their roots, not each subfolder), for messages.
std::string font_dirs() {
  std::vector<std::string> roots;
  FcStrList* dirs = FcConfigGetFontDirs(config());
  while (FcChar8* d = FcStrListNext(dirs)) {
    const std::string dir(reinterpret_cast<const char*>(d));
    if (std::none_of(roots.begin(), roots.end(), [&](const std::string& r) { return dir.rfind(r + "/", 0) == 0; }))
      roots.push_back(dir);
  }
  FcStrListDone(dirs);
  std::string out;
  for (std::size_t i = 0; i < roots.size() && i < 4; ++i) out += (i ? ", " : "") + roots[i];
  if (roots.size() > 4) out += ", …";
  return out.empty() ? "no font folders" : out;
}

std::string get_string(FcPattern* p, const char* object) {
  FcChar8* s = nullptr;
  return FcPatternGetString(p, object, 0, &s) == FcResultMatch ? std::string(reinterpret_cast<const char*>(s)) : "";
}

/// The best match for `pattern` (substituted as fontconfig does), or null.
Pattern match(FcPattern* pattern) {
  FcConfigSubstitute(config(), pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  return Pattern(FcFontMatch(config(), pattern, &result));
}

/// The file of `family` in `slant`/`weight`, or "" when fontconfig offers another family.
std::string face_file(const std::string& family, int slant, int weight) {
  Pattern p(FcPatternCreate());
  FcPatternAddString(p.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  FcPatternAddInteger(p.get(), FC_SLANT, slant);
  FcPatternAddInteger(p.get(), FC_WEIGHT, weight);
  FcPatternAddBool(p.get(), FC_SCALABLE, FcTrue);
  Pattern m = match(p.get());
  if (!m) return "";
  for (int i = 0;; ++i) {  // any of the match's family names (fonts list several)
    FcChar8* f = nullptr;
    if (FcPatternGetString(m.get(), FC_FAMILY, i, &f) != FcResultMatch) return "";
    if (lower(reinterpret_cast<const char*>(f)) == lower(family)) break;
  }
  return get_string(m.get(), FC_FILE);
}

/// Checks that `file` is a font file fontconfig (FreeType) can read; returns its pattern.
Pattern query_file(const std::string& spec, const std::string& file) {
  const auto fail = [&](const std::string& why) { return LabelFontError("label font \"" + spec + "\": " + why); };
  std::error_code ec;
  const std::string where = file == spec ? "" : " " + file;
  if (!std::filesystem::exists(file, ec)) throw fail("the file" + where + " is missing");
  if (!std::filesystem::is_regular_file(file, ec)) throw fail(where.empty() ? "not a regular file" : file + " is not a regular file");
  std::ifstream in(file, std::ios::binary);
  char byte = 0;
  if (!in || !in.read(&byte, 1)) {
    throw fail("the file" + where + (std::filesystem::file_size(file, ec) == 0 ? " is empty" : " cannot be read (" + std::string(std::strerror(errno)) + ")"));
  }
  int count = 0;
  Pattern p(FcFreeTypeQuery(reinterpret_cast<const FcChar8*>(file.c_str()), 0, nullptr, &count));
  if (!p) throw fail("the file" + where + " is not a font FreeType can read");
  // Both backends read sfnt fonts only (ImGui's atlas, cairo's PDF embedding alike).
  const std::string format = get_string(p.get(), FC_FONTFORMAT);
  if (format != "TrueType" && format != "CFF") {
    throw fail("the file" + where + " is a " + (format.empty() ? "font of unknown format" : format + " font") +
               ", not TrueType or OpenType (give an .otf or .ttf file, or another family)");
  }
  return p;
}

/// The default label font's stand-in: the first serif in fontconfig's order for "serif:italic"
/// that has a true italic (DejaVu Serif, the usual serif, has none in fonts-dejavu-core), else
/// the first serif at all; "" when there is none.
std::string installed_serif_italic() {
  Pattern p(FcNameParse(reinterpret_cast<const FcChar8*>("serif:italic:scalable=true")));
  if (!p) return "";
  FcConfigSubstitute(config(), p.get(), FcMatchPattern);
  FcDefaultSubstitute(p.get());
  FcResult result = FcResultNoMatch;
  FcFontSet* sorted = FcFontSort(config(), p.get(), FcFalse, nullptr, &result);
  if (sorted == nullptr) return "";
  std::string first, italic;
  for (int i = 0; i < sorted->nfont && italic.empty(); ++i) {
    int slant = FC_SLANT_ROMAN;
    FcPatternGetInteger(sorted->fonts[i], FC_SLANT, 0, &slant);
    const std::string family = get_string(sorted->fonts[i], FC_FAMILY);
    if (first.empty()) first = family;
    if (slant != FC_SLANT_ROMAN && !family.empty()) italic = family;
  }
  FcFontSetDestroy(sorted);
  return italic.empty() ? first : italic;
}

}  // namespace

LabelFont::~LabelFont() {
  for (const void* cs : charsets_)
    if (cs != nullptr) FcCharSetDestroy(static_cast<FcCharSet*>(const_cast<void*>(cs)));
}

const LabelFont& LabelFont::find(std::string_view spec_in) {
  static std::recursive_mutex mutex;  // recursive: the default's stand-in is found from inside
  static std::map<std::string, std::unique_ptr<LabelFont>> fonts;          // by their files: never dropped (references are out)
  static std::map<std::string, const LabelFont*, std::less<>> spellings;  // by the name asked for: bounded
  const std::lock_guard lock(mutex);
  if (const auto it = spellings.find(spec_in); it != spellings.end()) return *it->second;
  const std::string spec(spec_in);
  if (spec.empty()) throw LabelFontError("label font: the name is empty (a fontconfig family such as \"STIXGeneral\", or a font file)");
  auto font = std::make_unique<LabelFont>();
  font->spec_ = spec;
  const int italic = FC_SLANT_ITALIC, roman = FC_SLANT_ROMAN, regular = FC_WEIGHT_REGULAR, bold = FC_WEIGHT_BOLD;
  if (looks_like_a_file(spec)) {
    Pattern p = query_file(spec, spec);
    font->family_ = get_string(p.get(), FC_FAMILY);
    const std::string upright = font->family_.empty() ? "" : face_file(font->family_, roman, regular);
    const std::string bold_italic = font->family_.empty() ? "" : face_file(font->family_, italic, bold);
    font->files_[static_cast<int>(LabelFace::italic)] = spec;
    font->files_[static_cast<int>(LabelFace::upright)] = upright.empty() ? spec : upright;
    font->files_[static_cast<int>(LabelFace::bold_italic)] = bold_italic.empty() ? spec : bold_italic;
  } else {
    Pattern asked(FcNameParse(reinterpret_cast<const FcChar8*>(spec.c_str())));
    const std::string family = asked ? get_string(asked.get(), FC_FAMILY) : "";
    if (family.empty()) throw LabelFontError("label font \"" + spec + "\": not a font name fontconfig understands");
    font->family_ = family;
    const std::string it = face_file(family, italic, regular);
    if (it.empty() && spec == kDefaultLabelFont) {
      // Not a font the user named: draw with an installed serif italic, and say so once.
      const std::string serif = installed_serif_italic();
      const LabelFont* stand_in = nullptr;
      try {
        if (!serif.empty() && serif != spec) stand_in = &find(serif);
      } catch (const LabelFontError&) {  // unusable too: refuse the default, below
      }
      if (stand_in != nullptr) {
        std::fprintf(stderr, "rotviz: warning: label font \"%s\" is not installed (Debian: fonts-stix); the labels use \"%s\"\n",
                     spec.c_str(), stand_in->family().c_str());
        if (spellings.size() >= kMaxSpellings) spellings.clear();
        spellings.emplace(spec, stand_in);
        return *stand_in;
      }
    }
    if (it.empty()) {
      Pattern p(FcPatternCreate());
      FcPatternAddString(p.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
      Pattern m = match(p.get());
      const std::string offered = m ? get_string(m.get(), FC_FAMILY) : "";
      throw LabelFontError("label font \"" + spec + "\": fontconfig has no such family (looked in " + font_dirs() +
                           (offered.empty() ? "" : "; it offers \"" + offered + "\" instead") +
                           (spec == kDefaultLabelFont ? "; install fonts-stix" : "") +
                           "; fc-list : family lists the families, or give a font file)");
    }
    const std::string up = face_file(family, roman, regular);
    const std::string bi = face_file(family, italic, bold);
    font->files_[static_cast<int>(LabelFace::italic)] = it;
    font->files_[static_cast<int>(LabelFace::upright)] = up.empty() ? it : up;
    font->files_[static_cast<int>(LabelFace::bold_italic)] = bi.empty() ? it : bi;
  }
  for (int f = 0; f < kLabelFaceCount; ++f) {
    Pattern p = query_file(spec, font->files_[f]);
    FcCharSet* cs = nullptr;
    if (FcPatternGetCharSet(p.get(), FC_CHARSET, 0, &cs) == FcResultMatch) font->charsets_[f] = FcCharSetCopy(cs);
  }
  const std::string key = font->family_ + '\n' + font->files_[0] + '\n' + font->files_[1] + '\n' + font->files_[2];
  const LabelFont* kept = fonts.try_emplace(key, std::move(font)).first->second.get();
  if (spellings.size() >= kMaxSpellings) spellings.clear();  // names only: the fonts stay
  spellings.emplace(spec, kept);
  return *kept;
}

const std::string& LabelFont::file_for(LabelFace face, char32_t cp) const {
  const int f = static_cast<int>(face);
  const auto* cs = static_cast<const FcCharSet*>(charsets_[f]);
  if (cs == nullptr || FcCharSetHasChar(cs, cp) || cp == ' ') return files_[f];
  const std::lock_guard lock(mutex_);
  const auto key = std::pair{f, cp};
  if (const auto it = fallback_.find(key); it != fallback_.end()) return it->second;
  // Fontconfig's choice for this character in this style (its charset weighs before the family).
  Pattern p(FcPatternCreate());
  FcPatternAddString(p.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(family_.c_str()));
  FcPatternAddInteger(p.get(), FC_SLANT, face == LabelFace::upright ? FC_SLANT_ROMAN : FC_SLANT_ITALIC);
  FcPatternAddInteger(p.get(), FC_WEIGHT, face == LabelFace::bold_italic ? FC_WEIGHT_BOLD : FC_WEIGHT_REGULAR);
  FcPatternAddBool(p.get(), FC_SCALABLE, FcTrue);
  FcCharSet* want = FcCharSetCreate();
  FcCharSetAddChar(want, cp);
  FcPatternAddCharSet(p.get(), FC_CHARSET, want);
  FcCharSetDestroy(want);
  Pattern m = match(p.get());
  std::string file = files_[f];
  FcCharSet* has = nullptr;
  if (m && FcPatternGetCharSet(m.get(), FC_CHARSET, 0, &has) == FcResultMatch && FcCharSetHasChar(has, cp)) {
    file = get_string(m.get(), FC_FILE);
  }
  return fallback_.emplace(key, file).first->second;
}

std::vector<std::pair<std::string, std::string>> LabelFont::pieces(LabelFace face, std::string_view text) const {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const char32_t cp = rotviz::text::next_code_point(text, i);
    const std::string& file = file_for(face, cp);
    if (out.empty() || out.back().first != file) out.emplace_back(file, "");
    out.back().second += text.substr(at, i - at);
  }
  return out;
}

}  // namespace rotviz::render::figure
