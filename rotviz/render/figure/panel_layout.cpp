// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/panel_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "rotviz/render/figure/font_metrics.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::render::figure {

namespace {

constexpr float kPi = 3.14159265f;
// Sizes in em of the panel's text.
constexpr float kLine = 1.27f;        ///< line pitch
constexpr float kBaseline = 1.0f;     ///< a line's baseline below its top
constexpr float kPadX = 0.75f, kPadY = 0.55f;
constexpr float kValueGap = 0.7f;     ///< the widest name ↔ the value column
constexpr float kSpacedGap = 0.8f;    ///< Span::spaced
constexpr float kBlockGap = 0.3f;     ///< a gap row, in lines
constexpr float kColumnGap = 1.6f;    ///< between columns
constexpr float kBracketPad = 0.4f;   ///< bracket ↔ numbers
constexpr float kEntryGap = 0.75f;    ///< between a matrix's columns
constexpr float kTimelineEm = 22.0f;  ///< the timeline bar's width
constexpr std::size_t kCaptionLines = 2;  ///< lines reserved for a stage caption (kMaxCaptionChars wraps in two)

/// A number's padding (the spaces format_fixed puts before it: at the start, after "(" or after
/// the space that follows a comma) as figure spaces (U+2007, a digit wide), so that numbers of
/// one width align; the other spaces (", ", " × ", " ± ") stay word spaces.
std::string figure_spaces(const std::string& s) {
  std::string out;
  bool padding = true;  // at the start of a number
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' && padding) {
      out += "\u2007";
      continue;
    }
    out += c;
    padding = c == '(' || (c == ' ' && i > 0 && s[i - 1] == ',');
  }
  return out;
}

class Writer {
 public:
  Writer(const PanelStyle& style, PanelLayout& out)
      : st_(style), out_(out), font_(LabelFont::find(style.typeface)), em_(style.em_px) {
    line_ = std::round(kLine * em_);
  }
  float em() const { return em_; }
  float line() const { return line_; }

  /// The runs of one span, with their face, size and rise.
  std::vector<LabelRun> runs_of(const Span& s) const {
    if (s.style == SpanStyle::number) {
      LabelRun r;
      r.text = figure_spaces(s.text);
      r.source = s.text;
      r.face = LabelFace::upright;
      return {r};
    }
    std::vector<LabelRun> runs = label_runs(s.text, VectorDecoration::plain);
    if (s.style == SpanStyle::superscript)
      for (LabelRun& r : runs) {
        if (r.script) continue;  // already a script (the ⁻¹ of B's definition)
        r.script = true;
        r.rise = kSuperscriptRise;
      }
    return runs;
  }
  glm::vec4 color_of(const Span& s) const { return s.style == SpanStyle::note ? out_.colors.muted : out_.colors.text; }

  /// Sets `run` with its left end of the baseline at (x, baseline); returns its advance. A figure
  /// space (U+2007, which STIX lacks) is no glyph: it advances by the run's own digit width.
  float put(const LabelRun& r, float x, float baseline, glm::vec4 color, bool draw = true) {
    const float size = r.script ? std::round(kScriptScale * em_) : em_;
    const float rise = std::round(r.rise * em_);
    constexpr std::string_view kFigureSpace = "\u2007";
    float pen = 0.0f;
    std::size_t at = 0;
    const bool padded = r.text.find(kFigureSpace) != std::string::npos;
    while (at <= r.text.size()) {
      const std::size_t end = std::min(r.text.find(kFigureSpace, at), r.text.size());
      const std::string segment = r.text.substr(at, end - at);
      const auto pieces = font_.pieces(r.face, segment);
      for (const auto& [file, text] : pieces) {
        GlyphRun g;
        g.text = text;
        g.source = pieces.size() == 1 && !padded ? r.source : text;
        g.file = file;
        g.face = r.face;
        g.script = r.script;
        g.size_px = size;
        g.color = color;
        const float start = pen;
        for (std::size_t i = 0; i < text.size();) {
          const char32_t cp = rotviz::text::next_code_point(text, i);
          g.x.push_back(std::round(pen) - std::round(start));
          pen += glyph_advance(file, cp, size);
        }
        g.origin = glm::vec2(std::round(x + start), std::round(baseline - rise));
        g.advance = pen - start;
        if (draw && !g.x.empty()) out_.runs.push_back(std::move(g));
      }
      if (end >= r.text.size()) break;
      pen += glyph_advance(font_.file_for(r.face, U'0'), U'0', size);
      at = end + kFigureSpace.size();
    }
    return pen;
  }
  /// A line of spans from x; returns the x where it ends.
  float spans(const std::vector<Span>& spans, float x, float baseline, bool draw = true) {
    bool first = true;
    for (const Span& s : spans) {
      if (s.spaced && !first) x += std::round(kSpacedGap * em_);
      first = false;
      for (const LabelRun& r : runs_of(s)) x += put(r, x, baseline, color_of(s), draw);
    }
    return x;
  }
  float width(const std::vector<Span>& s) { return spans(s, 0.0f, 0.0f, false); }
  float width(const std::string& text) { return spans({Span{SpanStyle::word, text}}, 0.0f, 0.0f, false); }

  void path(std::vector<glm::vec2> pts, glm::vec4 color, float w, bool closed = false, bool filled = false) {
    out_.paths.push_back(PanelPath{std::move(pts), closed, filled, w, color});
  }
  float thin() const { return std::max(1.0f, std::round(em_ / 14.0f)); }

  const PanelStyle& st_;
  PanelLayout& out_;
  const LabelFont& font_;
  float em_, line_;
};

/// The compact form's value: up to its first number (and that number's exponent).
std::vector<Span> first_value(const std::vector<Span>& v) {
  std::vector<Span> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(v[i]);
    if (v[i].style == SpanStyle::number) {
      if (i + 1 < v.size() && v[i + 1].style == SpanStyle::superscript) out.push_back(v[i + 1]);
      break;
    }
  }
  return out;
}
/// One column of rows, laid out from (x0, y0) with its own value column.
class Column {
 public:
  Column(Writer& w, float x0, float y0, float value_x) : w_(w), x0_(x0), y_(y0), value_x_(value_x), right_(x0) {}
  float bottom() const { return y_; }
  float right() const { return right_; }
  /// The rules (separators) to draw across the column, at these y.
  std::vector<float> rules;

  void row(const PanelRow& r, bool compact) {
    switch (r.kind) {
      case PanelRow::Kind::field: field(r, compact); break;
      case PanelRow::Kind::matrix: matrix(r, compact); break;
      case PanelRow::Kind::gap:
        if (!compact) y_ += std::round(kBlockGap * w_.line());
        break;
      case PanelRow::Kind::separator:
        rules.push_back(y_ + std::round(0.25f * w_.line()) + 0.5f);
        y_ += std::round(0.5f * w_.line());
        break;
      case PanelRow::Kind::timeline: timeline(*r.timeline, compact); break;
      case PanelRow::Kind::group: group(r, compact); break;
    }
  }

 private:
  float baseline() const { return y_ + std::round(kBaseline * w_.em()); }
  void extend(float x) { right_ = std::max(right_, x); }

  void field(const PanelRow& r, bool compact) {
    const float b = baseline();
    float end = w_.spans(r.lead, x0_, b);
    if (!r.value.empty()) end = w_.spans(compact ? first_value(r.value) : r.value, x0_ + value_x_, b);
    extend(end);
    y_ += w_.line();
  }
  void matrix(const PanelRow& r, bool compact) {
    const float em = w_.em(), L = w_.line();
    // The entries of each row, right-aligned in three columns.
    std::array<std::array<std::string, 3>, 3> cells;
    std::array<float, 3> col_w{0, 0, 0};
    for (std::size_t i = 0; i < 3; ++i) {
      std::size_t k = 0, p = 0;
      const std::string& s = r.matrix[i];
      while (k < 3 && p < s.size()) {
        while (p < s.size() && s[p] == ' ') ++p;
        const std::size_t q = std::min(s.find(' ', p), s.size());
        if (q > p) cells[i][k++] = s.substr(p, q - p);
        p = q;
      }
      for (std::size_t c = 0; c < 3; ++c) col_w[c] = std::max(col_w[c], w_.width({Span{SpanStyle::number, cells[i][c]}}));
    }
    const float bl = std::round(x0_ + value_x_) + 0.5f;
    const float first = bl + std::round(kBracketPad * em);
    std::array<float, 3> right{};
    float x = first;
    for (std::size_t c = 0; c < 3; ++c) {
      x += col_w[c];
      right[c] = x;
      x += std::round(kEntryGap * em);
    }
    const float br = std::round(right[2] + kBracketPad * em) + 0.5f;
    for (std::size_t i = 0; i < 3; ++i) {
      const float b = baseline() + static_cast<float>(i) * L;
      for (std::size_t c = 0; c < 3; ++c) {
        const std::vector<Span> cell{Span{SpanStyle::number, cells[i][c]}};
        w_.spans(cell, right[c] - w_.width(cell), b);
      }
    }
    // The name and " =" on the middle row, the note after the right bracket.
    const float mid = baseline() + L;
    std::vector<Span> name = r.lead;
    name.push_back(Span{SpanStyle::word, " ="});
    w_.spans(name, x0_, mid);
    float end = br + 1.0f;
    if (!r.note.empty() && !compact) end = w_.spans({Span{SpanStyle::note, r.note}}, br + std::round(kSpacedGap * em), mid);
    extend(end);
    // Brackets: a stroke with serifs, from the top of the first row's digits to below the last's.
    const float top = y_ + std::round(0.22f * em), bottom = y_ + 2.0f * L + std::round(1.3f * em);
    const float serif = std::round(0.3f * em), t = w_.thin();
    const glm::vec4 ink = w_.out_.colors.text;
    w_.path({{bl + serif, top}, {bl, top}, {bl, bottom}, {bl + serif, bottom}}, ink, t);
    w_.path({{br - serif, top}, {br, top}, {br, bottom}, {br - serif, bottom}}, ink, t);
    y_ += 3.0f * L + std::round(0.15f * L);
  }
  void group(const PanelRow& r, bool compact) {
    const float top = y_;
    const float left = right_;
    right_ = x0_;
    for (const PanelRow& g : r.group)
      if (!compact || g.essential) row(g, compact);
    const float h = y_ - top;
    if (r.circle && !compact && h > 0.0f) {
      const float at = right_ + std::round(1.2f * w_.em());
      unit_circle({at, top}, h, *r.circle);
      right_ = at + h;
    }
    right_ = std::max(right_, left);
  }
  /// The eigenvalue circle in an h × h box at `at`: axes, the circle, the arc from 1 to e^{+jφ},
  /// the eigenvalues as dots (λ₁ = 1 on top), φ on the arc's bisector.
  void unit_circle(glm::vec2 at, float d, const EigenCircle& circle) {
    const float thin = w_.thin(), tick = 3.0f * thin;
    const glm::vec2 c(std::round(at.x + 0.5f * d) + 0.5f, std::round(at.y + 0.5f * d) + 0.5f);
    const float r = 0.5f * d - tick - thin;
    const glm::vec4 muted = w_.out_.colors.muted, ink = w_.out_.colors.text;
    const glm::vec4 arc(w_.st_.arc, 1.0f);
    w_.path({{c.x - r - tick, c.y}, {c.x + r + tick, c.y}}, muted, thin);
    w_.path({{c.x, c.y - r - tick}, {c.x, c.y + r + tick}}, muted, thin);
    std::vector<glm::vec2> ring;
    for (int k = 0; k < 64; ++k) {
      const float t = 2.0f * kPi * static_cast<float>(k) / 64.0f;
      ring.emplace_back(c.x + r * std::cos(t), c.y + r * std::sin(t));
    }
    w_.path(std::move(ring), muted, thin, true);
    const float phi = static_cast<float>(circle.angle_rad);
    if (phi > 0.0f) {  // screen y is down: +φ (counter-clockwise) is −φ on screen
      std::vector<glm::vec2> a;
      for (int k = 0; k <= 48; ++k) {
        const float t = -phi * static_cast<float>(k) / 48.0f;
        a.emplace_back(c.x + r * std::cos(t), c.y + r * std::sin(t));
      }
      w_.path(std::move(a), arc, 2.0f * thin);
    }
    const float dot = 2.5f * thin;
    for (const std::size_t k : {1u, 2u, 0u}) {
      const auto& e = circle.eigenvalues[k];
      const glm::vec2 p(c.x + r * static_cast<float>(e.real()), c.y - r * static_cast<float>(e.imag()));
      std::vector<glm::vec2> disc;
      for (int i = 0; i < 20; ++i) {
        const float t = 2.0f * kPi * static_cast<float>(i) / 20.0f;
        disc.emplace_back(p.x + dot * std::cos(t), p.y + dot * std::sin(t));
      }
      w_.path(std::move(disc), k == 0 ? ink : arc, 0.0f, true, true);
    }
    if (!circle.labelled()) return;
    LabelRun phi_run;
    phi_run.text = phi_run.source = "φ";
    phi_run.face = LabelFace::italic;
    phi_run.script = true;
    const float half = 0.5f * phi, w = w_.put(phi_run, 0, 0, arc, false);
    const float sz = std::round(kScriptScale * w_.em());
    w_.put(phi_run, c.x + 0.55f * r * std::cos(half) - 0.5f * w, c.y - 0.55f * r * std::sin(half) + 0.35f * sz, arc);
  }
  /// The bar from u = 0 to 1 (a fixed width, so that no frame depends on another), ticks at the
  /// stage starts, the caption wrapped under it in kCaptionLines lines always reserved.
  void timeline(const Timeline& tl, bool compact) {
    const float em = w_.em(), L = w_.line();
    const float bar = std::round(kTimelineEm * em), h = std::round(0.4f * em);
    const glm::vec2 at(x0_, y_ + std::round(0.3f * L));
    const glm::vec4 border = w_.out_.colors.border, muted = w_.out_.colors.muted;
    const auto pill = [&](float x1, glm::vec4 col) {
      std::vector<glm::vec2> p;
      const float r = 0.5f * h;
      for (int k = 0; k <= 8; ++k) {
        const float t = kPi * (0.5f + static_cast<float>(k) / 8.0f);
        p.emplace_back(at.x + r + r * std::cos(t), at.y + r - r * std::sin(t));
      }
      for (int k = 0; k <= 8; ++k) {
        const float t = kPi * (-0.5f + static_cast<float>(k) / 8.0f);
        p.emplace_back(x1 - r + r * std::cos(t), at.y + r - r * std::sin(t));
      }
      w_.path(std::move(p), col, 0.0f, true, true);
    };
    pill(at.x + bar, border);
    const float u = static_cast<float>(std::clamp(tl.progress, 0.0, 1.0));
    if (u > 0.0f) pill(at.x + std::max(h, u * bar), glm::vec4(w_.st_.arc, 1.0f));
    for (const double s : tl.stage_starts) {
      if (s <= 0.0) continue;
      const float x = std::round(at.x + static_cast<float>(s) * bar) + 0.5f;
      w_.path({{x, at.y - 2.0f}, {x, at.y + h + 2.0f}}, muted, std::max(1.0f, std::round(0.2f * h)));
    }
    extend(at.x + bar);
    y_ = at.y + h + std::round(0.3f * L);
    if (compact) return;
    // Greedy word wrap at the bar's width.
    std::vector<std::string> lines(1);
    const std::string& c = tl.caption;
    for (std::size_t i = 0; i < c.size();) {
      const std::size_t j = std::min(c.find(' ', i + 1), c.size());
      const std::string word = c.substr(i, j - i);
      const std::string trial = lines.back() + word;
      if (!lines.back().empty() && w_.width(trial) > bar) lines.push_back(word.substr(word[0] == ' ' ? 1 : 0));
      else lines.back() = trial;
      i = j;
    }
    // Never cut: a caption of wide letters takes a third line (the reserve holds two).
    for (std::size_t k = 0; k < lines.size(); ++k)
      w_.spans({Span{SpanStyle::note, lines[k]}}, x0_, baseline() + static_cast<float>(k) * L);
    y_ += static_cast<float>(std::max(kCaptionLines, lines.size())) * L;
  }

  Writer& w_;
  float x0_, y_, value_x_, right_;
};

/// The width of the names before the value column, over `rows`.
float names_width(Writer& w, const std::vector<const PanelRow*>& rows) {
  float n = 0.0f;
  for (const PanelRow* r : rows) {
    if (r->kind == PanelRow::Kind::group) {
      std::vector<const PanelRow*> g;
      for (const PanelRow& x : r->group) g.push_back(&x);
      n = std::max(n, names_width(w, g));
    } else if (r->kind == PanelRow::Kind::field && !r->value.empty()) {
      n = std::max(n, w.width(r->lead));
    } else if (r->kind == PanelRow::Kind::matrix) {
      std::vector<Span> name = r->lead;
      name.push_back(Span{SpanStyle::word, " ="});
      n = std::max(n, w.width(name));
    }
  }
  return n;
}

/// The rows of the form, in blocks (the rows between gaps): all, or the compact form's essential
/// ones, at most `max_rows` of them (a group's rows count one by one), without matrices when
/// `matrices` is off. An animation frame's rows (after the separator: t, φ(t), the timeline)
/// are kept first, then the still's in order; they are shown in the panel's order.
std::vector<std::vector<PanelRow>> blocks_of(const PanelContent& c, const PanelStyle& st) {
  // The compact form's choice: (row, sub-row or npos) pairs in the order they are kept.
  std::vector<std::pair<std::size_t, std::size_t>> chosen;
  if (st.compact) {
    std::vector<std::pair<std::size_t, std::size_t>> frame, still;
    bool after_separator = false;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      const PanelRow& r = c.rows[i];
      after_separator = after_separator || r.kind == PanelRow::Kind::separator;
      auto& to = after_separator ? frame : still;
      if (!r.essential || (r.kind == PanelRow::Kind::matrix && !st.matrices)) continue;
      if (r.kind == PanelRow::Kind::group) {
        for (std::size_t k = 0; k < r.group.size(); ++k)
          if (r.group[k].essential) to.emplace_back(i, k);
      } else {
        to.emplace_back(i, std::string::npos);
      }
    }
    frame.insert(frame.end(), still.begin(), still.end());
    if (frame.size() > st.max_rows) frame.resize(st.max_rows);
    chosen = std::move(frame);
  }
  const auto kept = [&](std::size_t i, std::size_t k) {
    return std::find(chosen.begin(), chosen.end(), std::pair{i, k}) != chosen.end();
  };
  std::vector<std::vector<PanelRow>> blocks(1);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const PanelRow& r = c.rows[i];
    if (r.kind == PanelRow::Kind::gap || r.kind == PanelRow::Kind::separator) {
      if (!blocks.back().empty()) blocks.emplace_back();
      if (r.kind == PanelRow::Kind::separator && !st.compact) blocks.back().push_back(r);
      continue;
    }
    if (!st.compact) {
      blocks.back().push_back(r);
    } else if (r.kind == PanelRow::Kind::group) {
      PanelRow g = r;
      g.group.clear();
      for (std::size_t k = 0; k < r.group.size(); ++k)
        if (kept(i, k)) g.group.push_back(r.group[k]);
      if (!g.group.empty()) blocks.back().push_back(std::move(g));
    } else if (kept(i, std::string::npos)) {
      blocks.back().push_back(r);
    }
  }
  if (blocks.back().empty()) blocks.pop_back();
  return blocks;
}

}  // namespace

PanelColors panel_colors(Theme theme) {
  if (theme == Theme::dark)
    return {{0.10f, 0.11f, 0.13f, 0.90f}, {0.36f, 0.38f, 0.42f, 1.0f}, {0.92f, 0.92f, 0.93f, 1.0f}, {0.62f, 0.64f, 0.68f, 1.0f}};
  return {{1.0f, 1.0f, 1.0f, 0.90f}, {0.72f, 0.72f, 0.74f, 1.0f}, {0.10f, 0.10f, 0.12f, 1.0f}, {0.40f, 0.41f, 0.44f, 1.0f}};
}

void PanelLayout::translate(glm::vec2 d) {
  origin += d;
  for (PanelPath& p : paths)
    for (glm::vec2& q : p.points) q += d;
  for (GlyphRun& r : runs) r.origin += d;
}

std::vector<std::vector<std::vector<PanelRow>>> panel_columns(const PanelContent& content, const PanelStyle& style) {
  auto blocks = blocks_of(content, style);
  if (style.compact)  // the compact form shows a value up to its first number
    for (auto& block : blocks)
      for (PanelRow& r : block) {
        r.value = first_value(r.value);
        for (PanelRow& g : r.group) g.value = first_value(g.value);
      }
  // Each block's height (laid out apart, then thrown away) for the columns' balance.
  std::vector<float> heights;
  for (const auto& b : blocks) {
    PanelLayout scratch;
    scratch.colors = panel_colors(style.theme);
    Writer sw(style, scratch);
    Column c(sw, 0.0f, 0.0f, 0.0f);
    for (const PanelRow& r : b) c.row(r, style.compact);
    heights.push_back(c.bottom());
  }
  // Blocks in order into n columns, the split with the lowest tallest column.
  const std::size_t n = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, style.columns)), 1, std::max<std::size_t>(1, blocks.size()));
  std::vector<std::size_t> best_starts;
  float best = std::numeric_limits<float>::max();
  const auto column_h = [&](std::size_t a, std::size_t b) {
    float h = 0;
    for (std::size_t k = a; k < b; ++k) h += heights[k];
    return h;
  };
  std::vector<std::size_t> starts(n, 0);
  const auto search = [&](auto&& self, std::size_t col, std::size_t from) -> void {
    starts[col] = from;
    if (col + 1 == n) {
      float tallest = column_h(from, blocks.size());
      for (std::size_t c = 0; c + 1 < n; ++c) tallest = std::max(tallest, column_h(starts[c], starts[c + 1]));
      if (tallest < best - 0.5f) best = tallest, best_starts = starts;
      return;
    }
    for (std::size_t next = from + 1; next + (n - col - 1) <= blocks.size(); ++next) self(self, col + 1, next);
  };
  if (!blocks.empty()) search(search, 0, 0);
  std::vector<std::vector<std::vector<PanelRow>>> columns;
  for (std::size_t c = 0; c < best_starts.size(); ++c) {
    const std::size_t a = best_starts[c], b = c + 1 < best_starts.size() ? best_starts[c + 1] : blocks.size();
    columns.emplace_back(blocks.begin() + static_cast<std::ptrdiff_t>(a), blocks.begin() + static_cast<std::ptrdiff_t>(b));
  }
  return columns;
}

PanelLayout layout_panel(const PanelContent& content, const PanelStyle& style) {
  PanelLayout out;
  out.style = style;
  out.colors = panel_colors(style.theme);
  // The box's fill and border come first in paint order; their two paths are reserved here and
  // set once the size is known (at the end).
  out.paths.resize(2);
  Writer w(style, out);
  const float em = w.em();
  const float pad_x = std::round(kPadX * em), pad_y = std::round(kPadY * em);
  const auto columns = panel_columns(content, style);
  float x = pad_x, bottom = pad_y;
  std::vector<std::pair<std::pair<float, float>, std::vector<float>>> rules;  // per column: its x range and rule ys
  for (const auto& blocks : columns) {
    std::vector<const PanelRow*> rows;
    for (const auto& block : blocks)
      for (const PanelRow& r : block) rows.push_back(&r);
    const float value_x = std::round(names_width(w, rows) + kValueGap * em);
    Column col(w, x, pad_y, value_x);
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      if (k > 0) col.row(PanelRow{PanelRow::Kind::gap}, style.compact);
      for (const PanelRow& r : blocks[k]) col.row(r, style.compact);
    }
    rules.push_back({{x, col.right()}, col.rules});
    bottom = std::max(bottom, col.bottom());
    x = std::round(col.right() + kColumnGap * em);
  }
  const float right = columns.empty() ? pad_x : x - std::round(kColumnGap * em);
  out.size = glm::vec2(std::round(right + pad_x), std::round(bottom + pad_y - (style.compact ? 0.0f : 0.15f * w.line())));
  for (const auto& [range, ys] : rules)
    for (const float y : ys) out.paths.push_back(PanelPath{{{range.first, y}, {range.second, y}}, false, false, 1.0f, out.colors.border});
  // The box: a rounded rectangle, filled, and its border half a pixel inside.
  const auto rounded = [&](glm::vec2 a, glm::vec2 b, float r) {
    std::vector<glm::vec2> ring;
    const glm::vec2 centres[4] = {{b.x - r, a.y + r}, {b.x - r, b.y - r}, {a.x + r, b.y - r}, {a.x + r, a.y + r}};
    for (int q = 0; q < 4; ++q)
      for (int k = 0; k <= 6; ++k) {
        const float t = kPi * (-0.5f + 0.5f * static_cast<float>(q) + 0.5f * static_cast<float>(k) / 6.0f);
        ring.emplace_back(centres[q].x + r * std::cos(t), centres[q].y + r * std::sin(t));
      }
    return ring;
  };
  const float radius = std::round(0.3f * em), border = w.thin();
  out.paths[0] = PanelPath{rounded({0, 0}, out.size, radius), true, true, 0.0f, out.colors.background};
  out.paths[1] = PanelPath{rounded(glm::vec2(0.5f * border), out.size - 0.5f * border, std::max(0.0f, radius - 0.5f * border)), true,
                           false, border, out.colors.border};
  return out;
}

float panel_area_share(float width, float height) { return width >= 1.5f * height ? 0.12f : 0.15f; }

std::optional<PanelStyle> choose_panel_style(const PanelContent& content, PanelStyle base, float em_max, float em_min,
                                             const PanelFits& fits) {
  em_max = std::max(std::round(em_max), std::round(em_min));
  const auto try_style = [&](PanelStyle s) -> std::optional<PanelStyle> {
    const PanelLayout l = layout_panel(content, s);
    if (!l.runs.empty() && fits(l.size, s.em_px)) return s;
    return std::nullopt;
  };
  // Full forms: fewer columns first while the text stays within 3/4 of the size wanted (one
  // column beside a narrow figure rather than a strip over it); below that the largest text
  // first, in one, two or three columns.
  const float em_low = std::round(em_min);
  const float em_floor = std::max(em_low, std::round(0.75f * em_max));
  const auto full = [&](float em, int columns) {
    PanelStyle s = base;
    s.em_px = em;
    s.columns = columns;
    s.compact = false;
    return try_style(s);
  };
  for (int columns = 1; columns <= 3; ++columns)
    for (float em = em_max; em >= em_floor; em -= 1.0f)
      if (auto ok = full(em, columns)) return ok;
  for (float em = em_floor - 1.0f; em >= em_low; em -= 1.0f)
    for (int columns = 1; columns <= 3; ++columns)
      if (auto ok = full(em, columns)) return ok;
  // Compact at the smallest legible size, fewer rows until it fits.
  std::size_t essential = 0;
  for (const PanelRow& r : content.rows)
    essential += r.kind == PanelRow::Kind::group
                     ? static_cast<std::size_t>(std::count_if(r.group.begin(), r.group.end(), [](const PanelRow& g) { return g.essential; }))
                     : r.essential ? 1u : 0u;
  // With the matrices first, then without them (three lines each: the first to go).
  for (const bool matrices : {true, false})
    for (std::size_t rows = essential; rows >= 1; --rows)
      for (int columns = 1; columns <= 3; ++columns) {
        PanelStyle s = base;
        s.em_px = std::round(em_min);
        s.columns = columns;
        s.compact = true;
        s.max_rows = rows;
        s.matrices = matrices;
        if (auto ok = try_style(s)) return ok;
      }
  return std::nullopt;
}

}  // namespace rotviz::render::figure
