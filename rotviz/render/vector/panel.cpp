// SPDX-License-Identifier: MIT
// The panel as vector paths and text (panel.hpp). The layout below replays what ImGui does with
// the calls of rotviz/render/gl/overlay.cpp (ItemSize, SameLine, SetCursorPosX, groups, the
// auto-resized window); each step names the overlay call it stands for.
#include "rotviz/render/vector/panel.hpp"

#include <algorithm>
#include <cmath>

#include "rotviz/render/vector/cairo_writer.hpp"

namespace rotviz::render::vector {
namespace {

// overlay.cpp's sizes at overlay_scale 1.
constexpr float kPanelFontPx = 15.0f, kSmallFontRatio = 0.72f, kPanelMarginPx = 12.0f;
constexpr float kPi = 3.14159265f;

struct PanelColors {
  glm::vec4 background, border, text, muted;
};
PanelColors panel_colors(Theme theme) {  // overlay.cpp panel_colors
  if (theme == Theme::dark)
    return {{0.10f, 0.11f, 0.13f, 0.90f}, {0.36f, 0.38f, 0.42f, 1.0f}, {0.92f, 0.92f, 0.93f, 1.0f}, {0.62f, 0.64f, 0.68f, 1.0f}};
  return {{1.0f, 1.0f, 1.0f, 0.90f}, {0.72f, 0.72f, 0.74f, 1.0f}, {0.10f, 0.10f, 0.12f, 1.0f}, {0.40f, 0.41f, 0.44f, 1.0f}};
}

/// One font as ImGui sizes it: `px` = line height; the baseline where ImGui's atlas puts it.
struct Font {
  TextFont face;
  float px, em, baseline;
  Font(TextFont f, float line_px) : face(f), px(line_px) {
    const LabelFontMetrics m = label_font_metrics(line_px, f);
    em = m.em_px;
    baseline = std::floor(m.ascent_px + 1.0f);  // ImFontAtlas: Ascent = floor(ascent·scale + 1)
  }
};

/// A rounded rectangle's outline (ImGui's PathRect), corner radius `r`.
std::vector<glm::dvec2> rounded(glm::vec2 a, glm::vec2 b, float r) {
  r = std::min({r, 0.5f * (b.x - a.x), 0.5f * (b.y - a.y)});
  std::vector<glm::dvec2> ring;
  const glm::vec2 centres[4] = {{b.x - r, a.y + r}, {b.x - r, b.y - r}, {a.x + r, b.y - r}, {a.x + r, a.y + r}};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= 6; ++k) {
      const float t = kPi * (-0.5f + 0.5f * static_cast<float>(c) + 0.5f * static_cast<float>(k) / 6.0f);
      ring.emplace_back(centres[c].x + r * std::cos(t), centres[c].y + r * std::sin(t));
    }
  return ring;
}

class PanelLayout {
 public:
  PanelLayout(const PanelContent& content, const Palette& palette, const PanelColors& colors, float scale)
      : palette_(palette), colors_(colors) {
    const float P = std::max(6.0f, std::round(kPanelFontPx * scale));
    s_ = P / kPanelFontPx;
    sans_.emplace(TextFont::sans, P);
    mono_.emplace(TextFont::mono, P);
    small_.emplace(TextFont::sans, std::max(5.0f, std::round(P * kSmallFontRatio)));
    pad_ = glm::vec2(std::floor(11.0f * s_), std::floor(9.0f * s_));  // ImGuiStyle::ScaleAllSizes floors
    spacing_ = glm::vec2(std::floor(8.0f * s_), std::floor(2.0f * s_));
    cursor_ = prev_line_ = max_pos_ = start_ = pad_;
    indent_ = pad_.x;
    float name_w = 0;
    for (const std::string& n : content.column_names) name_w = std::max(name_w, width(*sans_, n));
    value_x_ = pad_.x + std::round(name_w + P * 0.9f);
    for (const PanelRow& row : content.rows) draw_row(row);
  }

  /// The window's size (ImGui's auto-resize: contents + padding).
  glm::vec2 size() const { return glm::floor(max_pos_ - start_) + 2.0f * pad_; }
  float scale() const { return s_; }

  /// Moves everything to the window at `pos` and appends it to `list`, over its box.
  void emit(DrawList& list, glm::vec2 pos) const {
    const glm::vec2 sz = size();
    const float rounding = std::floor(4.0f * s_), border = std::max(1.0f, std::round(s_));
    // The box: a rounded rectangle filled, then its border (ImGui's AddRect strokes 0.5 px inside).
    list.panel_items.push_back(Fill{{rounded(pos, pos + sz, rounding)}, colors_.background, 0.0f, 0});
    const auto edge = rounded(pos + 0.5f, pos + sz - 0.5f, std::max(0.0f, rounding - 0.5f));
    for (std::size_t i = 0; i < edge.size(); ++i)
      list.panel_items.push_back(Line{edge[i], edge[(i + 1) % edge.size()], colors_.border, border, true, true});
    for (const float y : separators_)
      list.panel_items.push_back(Line{{pos.x, pos.y + y + 0.5f}, {pos.x + sz.x, pos.y + y + 0.5f}, colors_.border, 1.0f, false, false});
    const glm::dvec2 off(pos);
    for (DrawItem item : items_) {
      if (Fill* f = std::get_if<Fill>(&item)) {
        for (auto& ring : f->rings)
          for (auto& p : ring) p += off;
      } else {
        Line& l = std::get<Line>(item);
        l.a += off;
        l.b += off;
      }
      list.panel_items.push_back(std::move(item));
    }
    for (Label t : texts_) {
      t.origin += pos;
      t.box_min += pos;
      t.box_max += pos;
      list.panel_texts.push_back(std::move(t));
    }
  }

 private:
  float width(const Font& f, std::string_view s) const {
    float w = 0;
    for (const float a : snapped_advances(s, f.em, f.face)) w += a;
    return w;
  }
  void put_text(const Font& f, glm::vec4 col, std::string_view s, glm::vec2 top_left) {
    Label t;
    t.text = std::string(s);
    t.font = f.face;
    t.size_px = f.em;
    t.color = col;
    t.advances = snapped_advances(s, f.em, f.face);
    if (!t.advances.empty())
      t.letter_spacing_px = (width(f, s) - label_text_width(s, f.em, f.face)) / static_cast<float>(t.advances.size());
    t.origin = glm::vec2(std::floor(top_left.x), std::floor(top_left.y) + f.baseline);  // ImFont::RenderText floors
    t.box_min = top_left;
    t.box_max = top_left + glm::vec2(width(f, s), f.px);
    texts_.push_back(std::move(t));
  }

  // ---- ImGui's layout, reduced to what the overlay uses -------------------------------------
  void item_size(glm::vec2 sz) {  // ImGui::ItemSize
    const float line_h = std::max(line_h_, sz.y);
    prev_line_ = glm::vec2(cursor_.x + sz.x, cursor_.y);
    cursor_ = glm::vec2(indent_, cursor_.y + line_h + spacing_.y);
    max_pos_ = glm::max(max_pos_, glm::vec2(prev_line_.x, cursor_.y - spacing_.y));
    prev_line_h_ = line_h;
    line_h_ = 0;
    last_min_ = prev_line_ - glm::vec2(sz.x, 0);
    last_max_ = last_min_ + sz;
  }
  void same_line(float offset_x = 0.0f, float gap = -1.0f) {  // ImGui::SameLine
    cursor_.x = offset_x != 0.0f ? offset_x + group_offset_ : prev_line_.x + (gap < 0.0f ? spacing_.x : gap);
    cursor_.y = prev_line_.y;
    line_h_ = prev_line_h_;
  }
  void set_x(float x) {  // ImGui::SetCursorPosX
    cursor_.x = x;
    max_pos_.x = std::max(max_pos_.x, x);
  }
  void text(const Font& f, glm::vec4 col, std::string_view s) {  // ImGui::TextUnformatted
    put_text(f, col, s, cursor_);
    item_size({width(f, s), f.px});
  }
  void dummy(glm::vec2 sz) { item_size(sz); }

  // ---- overlay.cpp's PanelWriter --------------------------------------------------------------
  void superscript(std::string_view sup) {
    same_line(0, 0);
    const float raise = std::round(sans_->px * 0.16f);
    put_text(*small_, colors_.text, sup, {cursor_.x + 1.0f, cursor_.y - raise});
    dummy({std::ceil(width(*small_, sup)) + 2.0f, sans_->px});
  }
  void spans(const std::vector<Span>& runs, bool continuing) {
    for (const Span& r : runs) {
      if (r.style == SpanStyle::superscript) {
        superscript(r.text);
        continuing = true;
        continue;
      }
      if (continuing) {
        if (r.spaced) same_line(0, std::round(sans_->px * 0.9f));
        else same_line(0, 0);
      }
      continuing = true;
      if (r.style == SpanStyle::number) text(*mono_, colors_.text, r.text);
      else text(*sans_, r.style == SpanStyle::note ? colors_.muted : colors_.text, r.text);
    }
  }
  void field(const PanelRow& row) {
    spans(row.lead, false);
    if (row.value.empty()) return;
    same_line();
    set_x(value_x_);
    spans(row.value, false);
  }
  void matrix(const PanelRow& row) {
    const float bracket = std::round(mono_->px * 0.6f);
    glm::vec2 top(0), bottom(0);
    float right = 0;
    for (int r = 0; r < 3; ++r) {
      if (r == 1) {
        spans(row.lead, false);
        same_line(0, 0);
        text(*sans_, colors_.text, " =");
        same_line(value_x_ + bracket);
      } else {
        set_x(value_x_ + bracket);
      }
      text(*mono_, colors_.text, row.matrix[static_cast<std::size_t>(r)]);
      if (r == 0) top = last_min_;
      if (r == 2) bottom = last_max_;
      right = std::max(right, last_max_.x);
      if (r == 1 && !row.note.empty()) {
        same_line(0, bracket * 2.0f);
        text(*sans_, colors_.muted, row.note);
      }
    }
    // The brackets: a vertical stroke with short serifs (AddPolyline, square corners).
    const float thick = std::max(1.0f, std::round(mono_->px / 14.0f));
    const float y0 = top.y + 1.0f, y1 = bottom.y - 1.0f;
    const float xl = std::round(top.x - bracket * 0.75f) + 0.5f, xr = std::round(right + bracket * 0.75f) - 0.5f;
    const float serif = bracket * 0.5f, h = 0.5f * thick;
    for (const float x : {xl, xr}) {
      const float dir = x == xl ? 1.0f : -1.0f;
      items_.push_back(Line{{x, y0 - h}, {x, y1 + h}, colors_.text, thick, false, false});
      items_.push_back(Line{{x - dir * h, y0}, {x + dir * serif, y0}, colors_.text, thick, false, false});
      items_.push_back(Line{{x - dir * h, y1}, {x + dir * serif, y1}, colors_.text, thick, false, false});
    }
  }
  void polyline(const std::vector<glm::vec2>& pts, glm::vec4 col, float w, bool closed) {
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i)
      items_.push_back(Line{pts[i], pts[(i + 1) % n], col, w, true, true});
  }
  void unit_circle(glm::vec2 at, float d, const EigenCircle& circle) {  // overlay.cpp unit_circle
    const double phi = circle.angle_rad;
    const float thin = std::max(1.0f, std::round(sans_->px / 15.0f));
    const float tick = 3.0f * thin;
    const glm::vec2 c(std::round(at.x + 0.5f * d) + 0.5f, std::round(at.y + 0.5f * d) + 0.5f);
    const float r = 0.5f * d - tick - thin;
    const glm::vec4 arc(palette_.arc, 1.0f);
    items_.push_back(Line{{c.x - r - tick, c.y}, {c.x + r + tick, c.y}, colors_.muted, thin, false, false});
    items_.push_back(Line{{c.x, c.y - r - tick}, {c.x, c.y + r + tick}, colors_.muted, thin, false, false});
    std::vector<glm::vec2> ring;
    for (int k = 0; k < 64; ++k) {
      const float t = 2.0f * kPi * static_cast<float>(k) / 64.0f;
      ring.emplace_back(c.x + r * std::cos(t), c.y + r * std::sin(t));
    }
    polyline(ring, colors_.muted, thin, true);
    std::vector<glm::vec2> arc_pts;  // screen y is down: +φ is −φ on screen
    for (int k = 0; k <= 48; ++k) {
      const float t = -static_cast<float>(phi) * static_cast<float>(k) / 48.0f;
      arc_pts.emplace_back(c.x + r * std::cos(t), c.y + r * std::sin(t));
    }
    if (phi > 0.0) polyline(arc_pts, arc, 2.0f * thin, false);
    const float dot = 2.5f * thin;
    for (std::size_t k : {1u, 2u, 0u}) {  // λ₁ = 1 last, on top
      const auto& e = circle.eigenvalues[k];
      const glm::vec2 p(c.x + r * static_cast<float>(e.real()), c.y - r * static_cast<float>(e.imag()));
      std::vector<glm::dvec2> disc;
      for (int i = 0; i < 20; ++i) {
        const float t = 2.0f * kPi * static_cast<float>(i) / 20.0f;
        disc.emplace_back(p.x + dot * std::cos(t), p.y + dot * std::sin(t));
      }
      items_.push_back(Fill{{std::move(disc)}, k == 0 ? colors_.text : arc, 0.0f, 0});
    }
    if (!circle.labelled()) return;
    const float half = 0.5f * static_cast<float>(phi);
    const char* kPhi = "φ";
    const glm::vec2 ts(width(*small_, kPhi), small_->px);
    const glm::vec2 lp(c.x + 0.55f * r * std::cos(half) - 0.5f * ts.x, c.y - 0.55f * r * std::sin(half) - 0.5f * ts.y);
    put_text(*small_, arc, kPhi, glm::round(lp));
  }
  /// overlay.cpp timeline: the bar (a fixed width), ticks at the stage starts, the caption
  /// wrapped to the bar's width under it.
  void timeline(const Timeline& tl) {
    const float bar_w = std::round(26.0f * sans_->px), h = std::round(sans_->px * 0.45f);
    dummy({0.0f, std::round(sans_->px * 0.3f)});  // block_gap
    const glm::vec2 at = cursor_;
    dummy({bar_w, h});
    const float u = static_cast<float>(std::clamp(tl.progress, 0.0, 1.0));
    items_.push_back(Fill{{rounded(at, at + glm::vec2(bar_w, h), h * 0.5f)}, colors_.border, 0.0f, 0});
    if (u > 0.0f)
      items_.push_back(Fill{{rounded(at, at + glm::vec2(std::max(h, u * bar_w), h), h * 0.5f)}, glm::vec4(palette_.arc, 1.0f), 0.0f, 0});
    for (const double start : tl.stage_starts) {
      if (start <= 0.0) continue;
      const float tx = std::round(at.x + static_cast<float>(start) * bar_w) + 0.5f;
      items_.push_back(Line{{tx, at.y - 2.0f}, {tx, at.y + h + 2.0f}, colors_.muted, std::max(1.0f, h * 0.2f), false, false});
    }
    if (tl.caption.empty()) return;
    // Greedy word wrap at the bar's right end (ImGui's PushTextWrapPos), one line per row.
    std::vector<std::string> lines(1);
    std::size_t i = 0;
    const std::string& c = tl.caption;
    while (i < c.size()) {
      const std::size_t j = std::min(c.find(' ', i + 1), c.size());
      const std::string word = c.substr(i, j - i);
      std::string trial = lines.back() + word;
      if (!lines.back().empty() && cursor_.x + width(*sans_, trial) > at.x + bar_w) {
        lines.emplace_back(word.substr(word[0] == ' ' ? 1 : 0));
      } else {
        lines.back() = std::move(trial);
      }
      i = j;
    }
    float w = 0;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      put_text(*sans_, colors_.muted, lines[k], {cursor_.x, cursor_.y + static_cast<float>(k) * sans_->px});
      w = std::max(w, width(*sans_, lines[k]));
    }
    item_size({w, static_cast<float>(lines.size()) * sans_->px});
  }

  void draw_row(const PanelRow& row) {
    switch (row.kind) {
      case PanelRow::Kind::field: field(row); break;
      case PanelRow::Kind::matrix: matrix(row); break;
      case PanelRow::Kind::gap: dummy({0.0f, std::round(sans_->px * 0.3f)}); break;
      case PanelRow::Kind::separator:
        separators_.push_back(cursor_.y);
        item_size({0.0f, 0.0f});
        break;
      case PanelRow::Kind::timeline: timeline(*row.timeline); break;
      case PanelRow::Kind::group: {
        // BeginGroup … EndGroup: rows indented at the group's x, then one item its size.
        const glm::vec2 start = cursor_, outer_max = max_pos_;
        const float outer_indent = indent_, outer_offset = group_offset_;
        indent_ = group_offset_ = cursor_.x;
        max_pos_ = cursor_;
        for (const PanelRow& r : row.group) draw_row(r);
        const glm::vec2 group_size = glm::max(max_pos_, start) - start;
        max_pos_ = glm::max(outer_max, max_pos_);
        indent_ = outer_indent;
        group_offset_ = outer_offset;
        cursor_ = start;
        line_h_ = 0;
        item_size(group_size);
        if (row.circle) {
          const float h = group_size.y;
          same_line(0, 2.0f * std::round(sans_->px * 0.9f));
          const glm::vec2 at = cursor_;
          dummy({h, h});
          unit_circle(at, h, *row.circle);
        }
        break;
      }
    }
  }

  const Palette& palette_;
  PanelColors colors_;
  float s_ = 1;
  std::optional<Font> sans_, mono_, small_;
  glm::vec2 pad_{0}, spacing_{0};
  glm::vec2 cursor_{0}, prev_line_{0}, max_pos_{0}, start_{0}, last_min_{0}, last_max_{0};
  float line_h_ = 0, prev_line_h_ = 0, indent_ = 0, group_offset_ = 0, value_x_ = 0;
  std::vector<DrawItem> items_;
  std::vector<Label> texts_;
  std::vector<float> separators_;
};

}  // namespace

void add_panel(DrawList& list, const Figure& fig, const OverlayOptions& overlay, Theme theme, const PanelContent& content) {
  PanelColors colors = panel_colors(theme);
  // The box's 90 % over the page's background, blended here: the figure is framed beside the
  // panel, so nothing else lies under it, and an opaque box keeps EPS (no transparency) vector.
  if (!list.transparent_background)
    colors.background = glm::vec4(glm::mix(list.background, glm::vec3(colors.background), colors.background.a), 1.0f);
  const PanelLayout layout(content, fig.palette, colors, fig.overlay_scale);
  const glm::vec2 sz = layout.size();
  const float margin = std::round(kPanelMarginPx * layout.scale());
  const float W = static_cast<float>(list.width), H = static_cast<float>(list.height);
  glm::vec2 pos(margin, margin), pivot(0, 0);
  switch (overlay.corner) {
    case Corner::top_left: break;
    case Corner::top_right: pos = {W - margin, margin}, pivot = {1, 0}; break;
    case Corner::bottom_left: pos = {margin, H - margin}, pivot = {0, 1}; break;
    case Corner::bottom_right: pos = {W - margin, H - margin}, pivot = {1, 1}; break;
  }
  layout.emit(list, glm::floor(pos - sz * pivot));  // SetNextWindowPos with a pivot floors
  list.panel = content;
  list.panel_pivot = pivot;
}

}  // namespace rotviz::render::vector
