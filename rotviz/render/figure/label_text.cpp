// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/label_text.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz::render::figure {

std::optional<VectorDecoration> parse_vector_decoration(std::string_view name) {
  if (name == "plain") return VectorDecoration::plain;
  if (name == "arrow") return VectorDecoration::arrow;
  if (name == "bold") return VectorDecoration::bold;
  return std::nullopt;
}

const char* vector_decoration_name(VectorDecoration d) {
  switch (d) {
    case VectorDecoration::arrow: return "arrow";
    case VectorDecoration::bold: return "bold";
    case VectorDecoration::plain: break;
  }
  return "plain";
}

namespace {

/// One code point of the label: its UTF-8 bytes and what it is.
struct Glyph {
  std::string utf8;
  char32_t cp = 0;
};

std::vector<Glyph> split(std::string_view s) {
  std::vector<Glyph> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 1;
    Glyph g{std::string(s.substr(i, n)), c};
    if (n > 1 && i + n <= s.size()) {
      char32_t cp = c & (0xFF >> (n + 1));
      for (std::size_t k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
      g.cp = cp;
    }
    out.push_back(std::move(g));
    i += n;
  }
  return out;
}

bool is_letter(char32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= 0x391 && c <= 0x3C9) || c == 0x3D5 || c == 0x3D1;
}

/// The vectors of the notes: \vec{v}, \vec{d}, \vec{\omega}, \vec{c}.
bool is_vector_letter(char32_t c) { return c == 'v' || c == 'd' || c == 0x3C9 || c == 'c'; }

enum class Script { none, sub, sup };

/// A script character as the plain character the font draws, or nullopt.
std::optional<std::pair<Script, std::string>> script_of(char32_t c) {
  if (c >= 0x2080 && c <= 0x2089) return std::pair{Script::sub, std::string(1, static_cast<char>('0' + (c - 0x2080)))};
  if (c == 0x2070 || (c >= 0x2074 && c <= 0x2079)) {
    return std::pair{Script::sup, std::string(1, static_cast<char>('0' + (c - 0x2070)))};
  }
  if (c == 0xB9) return std::pair{Script::sup, std::string("1")};
  if (c == 0xB2) return std::pair{Script::sup, std::string("2")};
  if (c == 0xB3) return std::pair{Script::sup, std::string("3")};
  if (c == 0x207A) return std::pair{Script::sup, std::string("+")};
  if (c == 0x207B) return std::pair{Script::sup, std::string("\u2212")};  // minus sign, not a hyphen
  if (c == '*') return std::pair{Script::sup, std::string("\u2217")};     // TeX's ^*: the asterisk operator
  return std::nullopt;
}

}  // namespace

std::vector<LabelRun> label_runs(std::string_view label, VectorDecoration decoration) {
  const std::vector<Glyph> g = split(label);
  std::vector<LabelRun> runs;
  const auto push = [&](LabelRun r) {
    // Neighbours of one face, size and shift (and no arrow) share a run.
    if (!runs.empty() && !r.arrow && !runs.back().arrow && runs.back().face == r.face &&
        runs.back().script == r.script && runs.back().rise == r.rise) {
      runs.back().text += r.text;
      runs.back().source += r.source;
    } else {
      runs.push_back(std::move(r));
    }
  };
  for (std::size_t i = 0; i < g.size();) {
    if (const auto s = script_of(g[i].cp)) {
      LabelRun r;
      r.text = s->second;
      r.source = g[i].utf8;
      r.face = LabelFace::upright;
      r.script = true;
      r.rise = s->first == Script::sub ? -kSubscriptDrop : kSuperscriptRise;
      push(std::move(r));
      ++i;
      continue;
    }
    if (is_letter(g[i].cp)) {
      std::size_t j = i;
      while (j < g.size() && is_letter(g[j].cp)) ++j;
      LabelRun r;
      for (std::size_t k = i; k < j; ++k) r.text += g[k].utf8;
      r.source = r.text;
      if (j - i == 1) {  // a symbol: italic, a vector decorated
        const bool vector = is_vector_letter(g[i].cp);
        r.face = vector && decoration == VectorDecoration::bold ? LabelFace::bold_italic : LabelFace::italic;
        r.arrow = vector && decoration == VectorDecoration::arrow;
      } else {  // a word ("Cayley"): upright text
        r.face = LabelFace::upright;
      }
      push(std::move(r));
      i = j;
      continue;
    }
    LabelRun r;  // digits, signs, brackets, spaces: upright
    r.text = r.source = g[i].utf8;
    r.face = LabelFace::upright;
    push(std::move(r));
    ++i;
  }
  return runs;
}

SetLabel set_label(const std::vector<LabelRun>& runs, float size, float ascent, float descent,
                   const MeasureRun& measure) {
  SetLabel out;
  out.above = ascent;
  out.below = descent;
  float x = 0.0f;
  // Where the scripts of the current base start, and how far its sub- and superscripts reach.
  float base_end = 0.0f, sub_end = 0.0f, sup_end = 0.0f;
  bool base_italic = false;
  for (const LabelRun& run : runs) {
    const float run_size = run.script ? std::round(size * kScriptScale) : size;
    const RunMetrics m = measure(run, run_size);
    SetRun placed{run, 0.0f, std::round(run.rise * size), run_size};
    if (run.script) {
      const bool sup = run.rise > 0.0f;
      // A superscript clears an italic letter's overhang (TeX's italic correction); scripts of
      // one base stack (v₀*: the star over the zero).
      const float start = base_end + (sup && base_italic ? std::round(0.06f * size) : 0.0f);
      float& end = sup ? sup_end : sub_end;
      placed.x = std::max(start, end);
      end = placed.x + m.advance;
      x = std::max({x, sub_end, sup_end});
      out.above = std::max(out.above, placed.rise_px + ascent * kScriptScale);
      out.below = std::max(out.below, -placed.rise_px + descent * kScriptScale);
    } else {
      placed.x = x;
      x += m.advance;
      base_end = sub_end = sup_end = x;
      base_italic = run.face != LabelFace::upright;
      if (run.arrow) {
        OverArrow a;
        a.thickness = std::max(1.0f, std::round(0.06f * size));
        a.head = std::max(2.0f, std::round(0.16f * size));
        a.height = m.ink_top + std::round(0.12f * size) + a.thickness;
        // Over an italic letter the arrow leans with it: shifted right by its slant at that height.
        const float lean = 0.2f * a.height;
        a.x0 = placed.x + 0.05f * m.advance + lean * 0.5f;
        a.x1 = placed.x + m.advance + lean * 0.5f + 0.08f * size;
        out.arrows.push_back(a);
        out.above = std::max(out.above, a.height + 0.5f * a.head + a.thickness);
        x = std::max(x, a.x1 + 0.5f * a.thickness);
        base_end = sub_end = sup_end = placed.x + m.advance;
      }
    }
    out.runs.push_back(std::move(placed));
  }
  out.width = std::ceil(std::max(x, 0.0f));
  out.above = std::ceil(out.above);
  out.below = std::ceil(out.below);
  return out;
}

}  // namespace rotviz::render::figure
