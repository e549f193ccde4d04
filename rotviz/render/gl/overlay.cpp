// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/overlay.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <string>
#include <string_view>

#include <imgui.h>
#include <imgui_freetype.h>

#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_text.hpp"
#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/gl/drawn_line_contrast.hpp"
#include "rotviz/render/gl/font.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/imgui_backend.hpp"

namespace rotviz::render {

namespace {

// ---------------------------------------------------------------------------------------------
// Glyphs beyond the panel's own words and numbers (rotviz/render/figure/panel.hpp panel_words,
// kPanelNumberGlyphs, kPanelSuperscriptGlyphs); tests/render/overlay_test.cpp checks that every
// string actually printed is covered.
/// Beyond printable ASCII, what a stage caption may use (app checks captions with
/// Overlay::printable): Greek, sub- and superscripts, and the signs of the notes.
constexpr const char* kCaptionGlyphs =
    "αβγδεθλμπρστφχψωΦΩ ₀₁₂₃₄₅₆₇₈₉ ⁰¹²³⁺⁻ ⊥ ∥ · × − ± → ← ↦ ≈ ≠ ≤ ≥ ∈ ‖ ° § — – … ’ “ ” é";
/// Every label text of rotviz/render/figure/figure.hpp (LabelAnchor::text).
constexpr const char* kLabelGlyphs = "v₀ v₁ d⁺ d⁻ ω φ(t) φ/2 φ(t)/2 D C c₂ c₃ v₀* v₁* x y z Cayley geodesic";
/// The φ of the eigenvalue circle.
constexpr const char* kCirclePhi = "φ";

ImU32 color(glm::vec3 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

/// Pixel sizes at overlay_scale 1 (a 720 px tall framebuffer).
constexpr float kPanelFontPx = 15.0f;
constexpr float kSmallFontRatio = 0.72f;  ///< superscripts (e^{±jφ})
constexpr float kPanelMarginPx = 12.0f;   ///< panel ↔ picture edge
constexpr float kLabelMarginPx = 4.0f;    ///< label ↔ picture edge

struct PanelColors {
  ImVec4 background, border, text, muted;
};
PanelColors panel_colors(rotviz::render::Theme theme) {
  if (theme == rotviz::render::Theme::dark)
    return {ImVec4(0.10f, 0.11f, 0.13f, 0.90f), ImVec4(0.36f, 0.38f, 0.42f, 1.0f), ImVec4(0.92f, 0.92f, 0.93f, 1.0f),
            ImVec4(0.62f, 0.64f, 0.68f, 1.0f)};
  return {ImVec4(1.0f, 1.0f, 1.0f, 0.90f), ImVec4(0.72f, 0.72f, 0.74f, 1.0f), ImVec4(0.10f, 0.10f, 0.12f, 1.0f),
          ImVec4(0.40f, 0.41f, 0.44f, 1.0f)};
}

/// Font pixel sizes of one atlas; the atlas is rebuilt when they change.
struct FontSizes {
  float panel = 0, small = 0, label = 0;
  std::string typeface;  ///< the label font's spec
  bool operator==(const FontSizes&) const = default;
};

/// The label font a run is printed in.
OverlayFont label_font_of(const LabelRun& run) {
  if (run.script) return OverlayFont::label_script;
  switch (run.face) {
    case LabelFace::upright: return OverlayFont::label_upright;
    case LabelFace::bold_italic: return OverlayFont::label_bold;
    case LabelFace::italic: break;
  }
  return OverlayFont::label;
}
LabelFace face_of(OverlayFont f) {
  return f == OverlayFont::label ? LabelFace::italic : f == OverlayFont::label_bold ? LabelFace::bold_italic : LabelFace::upright;
}

/// The run texts of every label, per label font (every decoration: the atlas serves them all).
const std::vector<std::string>& label_run_texts(OverlayFont f) {
  static const auto texts = [] {
    std::map<OverlayFont, std::vector<std::string>> out;
    const std::string_view all = kLabelGlyphs;
    for (std::size_t i = 0; i < all.size();) {
      const std::size_t j = std::min(all.find(' ', i), all.size());
      for (const VectorDecoration d : {VectorDecoration::plain, VectorDecoration::arrow, VectorDecoration::bold})
        for (const LabelRun& r : label_runs(all.substr(i, j - i), d)) out[label_font_of(r)].push_back(r.text);
      i = j + 1;
    }
    return out;
  }();
  static const std::vector<std::string> none;
  const auto it = texts.find(f);
  return it == texts.end() ? none : it->second;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct Overlay::State {
  ImGuiContext* context = nullptr;
  std::unique_ptr<ImGuiGlRenderer> backend;
  FontSizes sizes;
  std::vector<std::uint16_t> ranges[kOverlayFontCount];  // per OverlayFont
  std::deque<std::vector<std::uint16_t>> merged_ranges;  // a deque: the atlas keeps pointers into it  // the label fonts' fallback files' ranges
  std::map<std::string, std::vector<unsigned char>> font_files;  // the TTF bytes the atlas borrows, by path
  ImFont* sans = nullptr;
  ImFont* mono = nullptr;
  ImFont* small = nullptr;
  ImFont* label = nullptr;  ///< italic letters
  ImFont* label_upright = nullptr;
  ImFont* label_bold = nullptr;
  ImFont* label_script = nullptr;

  State() {
    IMGUI_CHECKVERSION();
    context = ImGui::CreateContext();
    ImGui::SetCurrentContext(context);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
    io.DeltaTime = 1.0f / 60.0f;
    for (int f = 0; f < kOverlayFontCount; ++f)
      ranges[f] = font::glyph_ranges(printable_texts(static_cast<OverlayFont>(f)), f == static_cast<int>(OverlayFont::text));
  }
  ~State() {
    backend.reset();
    ImGui::DestroyContext(context);
  }

  void ensure_fonts(const FontSizes& wanted) {
    if (sans != nullptr && wanted == sizes) return;
    // Resolved before the atlas is cleared, and `sans` is null until the atlas is whole again:
    // a font that fails leaves nothing half-built for the next figure (it rebuilds).
    const LabelFont& lf = LabelFont::find(wanted.typeface);
    const std::string label_what = "label font \"" + lf.spec() + "\"";
    sans = nullptr;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    merged_ranges.clear();
    font_files.clear();  // the atlas borrowed them; only this build's files are kept (a stream of families stays bounded)
    bool only_system_fonts = true;
    static_assert(sizeof(ImWchar) == sizeof(std::uint16_t), "ImGui 1.86 built with 16-bit ImWchar");
    // `px`: ImGui's size (the font's line height); `em` instead (> 0): the size whose em is that tall.
    // `only`: these ranges, not the role's; `merge`: the glyphs join the font added last.
    auto add = [&](const std::string& path, float px, OverlayFont role, const std::vector<std::uint16_t>* only = nullptr,
                   float em = 0.0f, bool merge = false, const std::string& what = "") {
      const auto* glyphs = reinterpret_cast<const ImWchar*>((only ? *only : ranges[static_cast<int>(role)]).data());
      // Glyphs go to whole pixels (ImGui rounds text positions too), so no oversampling: each
      // glyph is rasterised once, on the pixel grid, as crisp as stb_truetype makes it.
      ImFontConfig config;
      config.OversampleH = 1;
      config.OversampleV = 1;
      config.PixelSnapH = true;
      config.MergeMode = merge;
      // The file is read and checked here (font::load_font_file), not by ImGui, which asserts
      // (aborts) on a missing or corrupt font; the atlas borrows the bytes, kept in font_files.
      auto& bytes = font_files[path];
      if (bytes.empty()) {
        bytes = font::load_font_file(path.c_str(), what);
        font::refuse_untrusted_cff(bytes, path, what);
      }
      only_system_fonts = only_system_fonts && font::is_system_font(path);
      if (em > 0.0f) px = em * font::line_per_em(bytes);
      config.FontDataOwnedByAtlas = false;
      ImFont* f = io.Fonts->AddFontFromMemoryTTF(bytes.data(), static_cast<int>(bytes.size()), px, &config, glyphs);
      if (f == nullptr) throw std::runtime_error("overlay: cannot load the font " + path);
      return f;
    };
    ImFont* const text_font = add(font::sans_path(), wanted.panel, OverlayFont::text);
    mono = add(font::mono_path(), wanted.panel, OverlayFont::numbers);
    small = add(font::sans_path(), wanted.small, OverlayFont::superscript);
    // The label fonts: each face's file, then (merged into it) the files fontconfig gives for
    // the characters that face lacks (rotviz/render/figure/label_font.hpp). Each file is given
    // only the characters FreeType finds in it, and a file with none is left out: ImGui cannot
    // start a font from a file without glyphs (it crashed on STIXVariants, which has no letters).
    auto add_label = [&](OverlayFont role, float em) {
      const LabelFace face = face_of(role);
      std::map<std::string, std::vector<char32_t>> cps;  // per file: the characters it is asked for
      for (const std::string& t : label_run_texts(role))
        for (const char32_t cp : font::decode_utf8(t)) cps[lf.file_for(face, cp)].push_back(cp);
      const std::string& main_file = lf.file(face);
      const auto ranges_of = [](std::vector<char32_t> list) {  // sorted, merged [first, last] pairs
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        std::vector<std::uint16_t> r;
        for (std::size_t i = 0; i < list.size();) {
          std::size_t j = i;
          while (j + 1 < list.size() && list[j + 1] == list[j] + 1) ++j;
          if (list[i] <= 0xFFFF) r.insert(r.end(), {static_cast<std::uint16_t>(list[i]), static_cast<std::uint16_t>(std::min<char32_t>(list[j], 0xFFFF))});
          i = j + 1;
        }
        r.push_back(0);
        return r;
      };
      std::vector<std::string> order{main_file};
      for (const auto& entry : cps)
        if (entry.first != main_file) order.push_back(entry.first);
      ImFont* f = nullptr;
      for (const std::string& file : order) {
        auto& bytes = font_files[file];
        std::vector<char32_t> has;
        try {  // a label font's file is the user's: its error is a LabelFontError, like every label font's
          if (bytes.empty()) bytes = font::load_font_file(file.c_str(), label_what);
          font::refuse_untrusted_cff(bytes, file, label_what);
          has = font::glyphs_through_freetype(bytes, cps[file], file, label_what);
        } catch (const font::FontError& e) {
          font_files.erase(file);
          throw LabelFontError(e.what());
        }
        std::vector<std::uint16_t> r = ranges_of(has);
        if (r.size() < 3) continue;  // no glyph in the 16-bit range ImGui holds
        merged_ranges.push_back(std::move(r));
        ImFont* added = add(file, 0.0f, role, &merged_ranges.back(), em, f != nullptr, label_what);
        if (f == nullptr) f = added;
      }
      if (f == nullptr) throw LabelFontError(label_what + ": none of its files has a glyph for the labels' characters");
      return f;
    };
    label = add_label(OverlayFont::label, wanted.label);
    label_upright = add_label(OverlayFont::label_upright, wanted.label);
    label_bold = add_label(OverlayFont::label_bold, wanted.label);
    label_script = add_label(OverlayFont::label_script, std::round(wanted.label * kScriptScale));
    // stb_truetype trusts a file's offsets; only fonts the package manager installed reach it.
    // With any other file the whole atlas is rasterised through FreeType.
    io.Fonts->FontBuilderIO = only_system_fonts ? nullptr : ImGuiFreeType::GetBuilderForFreeType();
    io.Fonts->FontBuilderFlags = ImGuiFreeTypeBuilderFlags_NoHinting;  // as unhinted as stb_truetype's
    io.Fonts->Flags |= ImFontAtlasFlags_NoMouseCursors;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    if (!io.Fonts->Build()) throw std::runtime_error("overlay: building the font atlas failed");
    io.Fonts->GetTexDataAsAlpha8(&pixels, &w, &h);
    io.Fonts->SetTexID(backend->upload_atlas(pixels, w, h));
    io.Fonts->ClearTexData();  // the GL texture has it now
    sizes = wanted;
    sans = text_font;
  }
};

namespace {

struct Fonts {
  ImFont* sans;
  ImFont* mono;
  ImFont* small;
};

/// One panel under construction: helpers that print in a font and colour and record the text.
struct PanelWriter {
  Fonts st;
  const PanelColors& colors;
  std::vector<PrintedText>* record;  // null in the layout frame
  float value_x = 0;                 // start of the value column (window-local)

  void text(ImFont* font, const ImVec4& col, std::string_view s) {
    ImGui::PushFont(font);
    ImGui::PushStyleColor(ImGuiCol_Text, col);
    ImGui::TextUnformatted(s.data(), s.data() + s.size());
    ImGui::PopStyleColor();
    ImGui::PopFont();
    if (record) record->push_back({font == st.mono ? OverlayFont::numbers : OverlayFont::text, std::string(s)});
  }
  void same() { ImGui::SameLine(0.0f, 0.0f); }
  /// Vertical space between the blocks of the panel.
  void block_gap() { ImGui::Dummy(ImVec2(0.0f, std::round(st.sans->FontSize * 0.3f))); }
  void label(std::string_view s) { text(st.sans, colors.text, s); }
  /// Continue the line at the value column (window-local x, also inside a group).
  void column() {
    ImGui::SameLine();
    ImGui::SetCursorPosX(value_x);
  }
  void number(std::string_view s) { text(st.mono, colors.text, s); }
  void word(std::string_view s) { text(st.sans, colors.text, s); }
  void note(std::string_view s) { text(st.sans, colors.muted, s); }
  /// `sup` in the small font, raised, continuing the line (drawn, with its space reserved).
  void superscript(std::string_view sup, const ImVec4& col) {
    same();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float px = st.small->FontSize;
    const ImVec2 size = st.small->CalcTextSizeA(px, FLT_MAX, 0, sup.data(), sup.data() + sup.size());
    const float raise = std::round(st.sans->FontSize * 0.16f);
    ImGui::GetWindowDrawList()->AddText(st.small, px, ImVec2(at.x + 1.0f, at.y - raise), ImGui::GetColorU32(col),
                                        sup.data(), sup.data() + sup.size());
    if (record) record->push_back({OverlayFont::superscript, std::string(sup)});
    ImGui::Dummy(ImVec2(std::ceil(size.x) + 2.0f, ImGui::GetTextLineHeight()));
  }
  /// A run of spans continuing the line: each directly after the previous one, a spaced one
  /// after a gap of 0.9 em, a superscript raised.
  void spans(const std::vector<Span>& runs, bool continuing) {
    for (const Span& r : runs) {
      if (r.style == SpanStyle::superscript) {
        superscript(r.text, colors.text);  // continues the line itself
        continuing = true;
        continue;
      }
      if (continuing) {
        if (r.spaced) ImGui::SameLine(0.0f, std::round(st.sans->FontSize * 0.9f));
        else same();
      }
      continuing = true;
      switch (r.style) {
        case SpanStyle::name: label(r.text); break;
        case SpanStyle::word: word(r.text); break;
        case SpanStyle::number: number(r.text); break;
        case SpanStyle::note: note(r.text); break;
        case SpanStyle::superscript: break;
      }
    }
  }
  /// A field row: its lead from the left edge, its value at the value column.
  void field(const PanelRow& row) {
    spans(row.lead, false);
    if (row.value.empty()) return;
    column();
    spans(row.value, false);
  }

  /// Three rows of a matrix in the value column, in square brackets, the name on the middle
  /// row, the note after the middle row.
  void matrix(const PanelRow& row) {
    const float bracket = std::round(st.mono->FontSize * 0.6f);
    ImVec2 top(0, 0), bottom(0, 0);
    float right = 0;
    for (int r = 0; r < 3; ++r) {
      if (r == 1) {
        spans(row.lead, false);
        same();
        label(" =");
        ImGui::SameLine(value_x + bracket);
      } else {
        ImGui::SetCursorPosX(value_x + bracket);
      }
      number(row.matrix[static_cast<std::size_t>(r)]);
      if (r == 0) top = ImGui::GetItemRectMin();
      if (r == 2) bottom = ImGui::GetItemRectMax();
      right = std::max(right, ImGui::GetItemRectMax().x);
      if (r == 1 && !row.note.empty()) {
        ImGui::SameLine(0.0f, bracket * 2.0f);
        note(row.note);
      }
    }
    // Brackets: a vertical stroke with short serifs, one glyph-width away from the numbers.
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float thick = std::max(1.0f, std::round(st.mono->FontSize / 14.0f));
    const ImU32 col = ImGui::GetColorU32(colors.text);
    const float y0 = top.y + 1.0f, y1 = bottom.y - 1.0f;
    const float xl = std::round(top.x - bracket * 0.75f) + 0.5f, xr = std::round(right + bracket * 0.75f) - 0.5f;
    const float serif = bracket * 0.5f;
    const ImVec2 left_pts[] = {{xl + serif, y0}, {xl, y0}, {xl, y1}, {xl + serif, y1}};
    const ImVec2 right_pts[] = {{xr - serif, y0}, {xr, y0}, {xr, y1}, {xr - serif, y1}};
    dl->AddPolyline(left_pts, 4, col, ImDrawFlags_None, thick);
    dl->AddPolyline(right_pts, 4, col, ImDrawFlags_None, thick);
  }
};

}  // namespace

Overlay::Overlay() = default;

/// The pixels of `box` (clamped to the frame), RGBA8 as GL stores them, rows bottom first.
struct BoxPixels {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::vector<std::uint8_t> px;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  const std::uint8_t* at(int x, int y) const { return px.data() + (static_cast<std::size_t>(y) * w() + x) * 4; }
};

namespace {

BoxPixels read_box(const Rect& box, int width, int height) {
  BoxPixels b;
  b.x0 = std::clamp(static_cast<int>(std::floor(box.min.x)), 0, width);
  b.x1 = std::clamp(static_cast<int>(std::ceil(box.max.x)), 0, width);
  b.y0 = std::clamp(static_cast<int>(std::floor(box.min.y)), 0, height);
  b.y1 = std::clamp(static_cast<int>(std::ceil(box.max.y)), 0, height);
  if (b.w() <= 0 || b.h() <= 0) return b;
  b.px.resize(static_cast<std::size_t>(b.w()) * static_cast<std::size_t>(b.h()) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(b.x0, height - b.y1, b.w(), b.h(), GL_RGBA, GL_UNSIGNED_BYTE, b.px.data());
  return b;
}

}  // namespace

void Overlay::read_label_backgrounds(const OverlayFrame& frame) {
  backgrounds_.clear();
  for (std::size_t i = 0; i < report_.labels.size(); ++i)
    backgrounds_.push_back(report_.placements[i].dropped ? BoxPixelsHandle{} : std::make_shared<BoxPixels>(read_box(report_.labels[i], frame.width, frame.height)));
}

void Overlay::measure_labels(const OverlayFrame& frame, float halo_px) {
  // The local background of a label's text: the pixels around its glyphs — within the halo's
  // radius of a glyph pixel, not on one — as they are before the text is drawn (figure, panel
  // and halo: read_label_backgrounds). Glyph pixels are those the text changed (read again
  // now). Its mean in linear light, each pixel composited over the background (a transparent
  // figure is judged on its own background colour), against the label's colour.
  const Figure& fig = frame.figure;
  const glm::vec3 bg = fig.palette.background;
  const int r = std::max(1, static_cast<int>(std::lround(halo_px)));
  for (std::size_t i = 0; i < fig.labels.size() && i < report_.layout.labels.size() && i < backgrounds_.size(); ++i) {
    LabelLayoutReport& out = report_.layout.labels[i];
    out.drawn = !report_.placements[i].dropped;
    if (!out.drawn || !backgrounds_[i]) continue;
    out.box = report_.labels[i];
    const BoxPixels& before = *backgrounds_[i];
    if (before.w() <= 0 || before.h() <= 0) continue;
    const BoxPixels after = read_box(report_.labels[i], frame.width, frame.height);
    const int w = before.w(), h = before.h();
    std::vector<char> glyph(static_cast<std::size_t>(w) * h, 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::uint8_t *p = before.at(x, y), *q = after.at(x, y);
        glyph[static_cast<std::size_t>(y) * w + x] =
            std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) + std::abs(p[3] - q[3]) > 24;
      }
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (glyph[static_cast<std::size_t>(y) * w + x]) continue;
        bool near = false;
        for (int dy = -r; dy <= r && !near; ++dy)
          for (int dx = -r; dx <= r && !near; ++dx) {
            const int nx = x + dx, ny = y + dy;
            near = nx >= 0 && ny >= 0 && nx < w && ny < h && dx * dx + dy * dy <= r * r &&
                   glyph[static_cast<std::size_t>(ny) * w + nx];
          }
        if (!near) continue;
        const std::uint8_t* p = before.at(x, y);
        const float a = static_cast<float>(p[3]) / 255.0f;
        const glm::vec3 c = glm::vec3(p[0], p[1], p[2]) / 255.0f + (1.0f - a) * bg;
        sum += relative_luminance(glm::clamp(c, 0.0f, 1.0f));
        ++n;
      }
    if (n == 0) continue;
    const double l_bg = sum / static_cast<double>(n);
    const double l_text = relative_luminance(fig.labels[i].color);
    out.contrast = (std::max(l_bg, l_text) + 0.05) / (std::min(l_bg, l_text) + 0.05);
  }
  backgrounds_.clear();
}
Overlay::~Overlay() = default;

const std::vector<std::string_view>& Overlay::printable_texts(OverlayFont font) {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> w = panel_words();
    w.push_back(kCaptionGlyphs);
    return w;
  }();
  static const std::vector<std::string_view> numbers = {kPanelNumberGlyphs};
  static const std::vector<std::string_view> superscripts = {kPanelSuperscriptGlyphs, kCirclePhi};
  static const auto label_views = [] {
    std::map<OverlayFont, std::vector<std::string_view>> out;
    for (const OverlayFont f : {OverlayFont::label, OverlayFont::label_upright, OverlayFont::label_bold, OverlayFont::label_script})
      for (const std::string& t : label_run_texts(f)) out[f].push_back(t);
    return out;
  }();
  switch (font) {
    case OverlayFont::text: return words;
    case OverlayFont::numbers: return numbers;
    case OverlayFont::superscript: return superscripts;
    case OverlayFont::label:
    case OverlayFont::label_upright:
    case OverlayFont::label_bold:
    case OverlayFont::label_script: return label_views.at(font);
  }
  return words;
}

std::optional<char32_t> Overlay::unprintable(std::string_view text) {
  static const std::vector<std::uint16_t> ranges = font::glyph_ranges(printable_texts(OverlayFont::text), true);
  for (const char32_t cp : font::decode_utf8(text))
    if (!font::in_ranges(ranges, cp)) return cp;
  return std::nullopt;
}

bool Overlay::has_glyph(char32_t cp, OverlayFont font) const {
  if (!state_ || state_->sans == nullptr || cp > 0xFFFF) return false;
  const ImFont* fonts[] = {state_->sans,  state_->mono,          state_->small,     state_->label,
                           state_->label_upright, state_->label_bold, state_->label_script};
  return fonts[static_cast<int>(font)]->FindGlyphNoFallback(static_cast<ImWchar>(cp)) != nullptr;
}

OverlayPass Overlay::pass(const core::RotationAnalysis& analysis, const FigureOptions& options,
                          const PanelExtras& extras) {
  return [this, &analysis, &options, extras](const OverlayFrame& frame) { draw(frame, analysis, options, extras); };
}

namespace {

/// The eigenvalue circle in a d × d box at `at` (rotviz/render/figure/panel.hpp EigenCircle),
/// the arc in the colour of the figure's arc φ.
void unit_circle(PanelWriter& w, ImVec2 at, float d, const EigenCircle& circle, const Palette& palette) {
  const Fonts& st = w.st;
  const auto& ev = circle.eigenvalues;
  const double phi = circle.angle_rad;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float thin = std::max(1.0f, std::round(st.sans->FontSize / 15.0f));
  const float tick = 3.0f * thin;
  const ImVec2 c(std::round(at.x + 0.5f * d) + 0.5f, std::round(at.y + 0.5f * d) + 0.5f);
  const float r = 0.5f * d - tick - thin;
  const ImU32 muted = ImGui::GetColorU32(w.colors.muted);
  const ImU32 ink = ImGui::GetColorU32(w.colors.text);
  const ImU32 arc = color(palette.arc);
  dl->AddLine(ImVec2(c.x - r - tick, c.y), ImVec2(c.x + r + tick, c.y), muted, thin);
  dl->AddLine(ImVec2(c.x, c.y - r - tick), ImVec2(c.x, c.y + r + tick), muted, thin);
  dl->AddCircle(c, r, muted, 64, thin);
  // Screen y is down: the angle +φ (counter-clockwise) is −φ on screen.
  dl->PathArcTo(c, r, 0.0f, -static_cast<float>(phi), 48);
  dl->PathStroke(arc, ImDrawFlags_None, 2.0f * thin);
  const float dot = 2.5f * thin;
  for (std::size_t k : {1u, 2u, 0u}) {  // λ₁ = 1 last, on top (at φ = 0 all three coincide)
    const ImVec2 p(c.x + r * static_cast<float>(ev[k].real()), c.y - r * static_cast<float>(ev[k].imag()));
    dl->AddCircleFilled(p, dot, k == 0 ? ink : arc, 20);
  }
  // "φ" inside the circle, on the bisector of the arc (when the arc leaves room for it).
  if (!circle.labelled()) return;
  const float half = 0.5f * static_cast<float>(phi);
  const float px = st.small->FontSize;
  const ImVec2 ts = st.small->CalcTextSizeA(px, FLT_MAX, 0, kCirclePhi);
  const ImVec2 lp(c.x + 0.55f * r * std::cos(half) - 0.5f * ts.x, c.y - 0.55f * r * std::sin(half) - 0.5f * ts.y);
  dl->AddText(st.small, px, ImVec2(std::round(lp.x), std::round(lp.y)), arc, kCirclePhi);
  if (w.record) w.record->push_back({OverlayFont::superscript, kCirclePhi});
}

/// The timeline: u from 0 to 1, a tick where each stage begins, the stage's caption below.
/// A fixed width (about the still panel's): never the window's own size, which ImGui keeps
/// from earlier draws — a frame must not depend on the frames drawn before it.
void timeline(PanelWriter& w, const Timeline& tl, const Palette& palette) {
  const Fonts& st = w.st;
  const float width = std::round(26.0f * st.sans->FontSize);
  const float h = std::round(st.sans->FontSize * 0.45f);
  w.block_gap();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float u = static_cast<float>(tl.progress);
  const ImU32 muted = ImGui::GetColorU32(w.colors.muted), fill = color(palette.arc);
  dl->AddRectFilled(at, ImVec2(at.x + width, at.y + h), ImGui::GetColorU32(w.colors.border), h * 0.5f);
  if (u > 0.0f) dl->AddRectFilled(at, ImVec2(at.x + std::max(h, u * width), at.y + h), fill, h * 0.5f);
  for (const double start : tl.stage_starts) {
    if (start <= 0.0) continue;
    const float tx = std::round(at.x + static_cast<float>(start) * width) + 0.5f;
    dl->AddLine(ImVec2(tx, at.y - 2.0f), ImVec2(tx, at.y + h + 2.0f), muted, std::max(1.0f, h * 0.2f));
  }
  if (!tl.caption.empty()) {  // wrapped to the bar: the caption never widens the panel
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
    w.note(tl.caption);
    ImGui::PopTextWrapPos();
  }
}

void draw_row(PanelWriter& w, const PanelRow& row, const Palette& palette) {
  switch (row.kind) {
    case PanelRow::Kind::field: w.field(row); break;
    case PanelRow::Kind::matrix: w.matrix(row); break;
    case PanelRow::Kind::gap: w.block_gap(); break;
    case PanelRow::Kind::separator: ImGui::Separator(); break;
    case PanelRow::Kind::timeline: timeline(w, *row.timeline, palette); break;
    case PanelRow::Kind::group: {
      ImGui::BeginGroup();
      for (const PanelRow& r : row.group) draw_row(w, r, palette);
      ImGui::EndGroup();
      if (row.circle) {  // beside the group, as tall
        const float group_h = ImGui::GetItemRectSize().y;
        ImGui::SameLine(0.0f, 2.0f * std::round(w.st.sans->FontSize * 0.9f));
        const ImVec2 at = ImGui::GetCursorScreenPos();
        ImGui::Dummy(ImVec2(group_h, group_h));
        unit_circle(w, at, group_h, *row.circle, palette);
      }
      break;
    }
  }
}

/// Sets the panel content (rotviz/render/figure/panel.hpp) in the current window.
void draw_panel(PanelWriter& w, const PanelContent& content, const Palette& palette) {
  const Fonts& st = w.st;
  // Value column: after the widest name of the left column.
  float name_w = 0;
  for (const std::string& n : content.column_names)
    name_w = std::max(name_w, st.sans->CalcTextSizeA(st.sans->FontSize, FLT_MAX, 0, n.c_str()).x);
  w.value_x = ImGui::GetStyle().WindowPadding.x + std::round(name_w + st.sans->FontSize * 0.9f);
  for (const PanelRow& row : content.rows) draw_row(w, row, palette);
}

}  // namespace

void Overlay::draw(const OverlayFrame& frame, const core::RotationAnalysis& analysis, const FigureOptions& options,
                   const PanelExtras& extras) {
  report_ = OverlayReport{};
  const Figure& fig = frame.figure;
  if (layout_report_) {
    report_.layout = figure_layout(fig);
    report_.layout.elements = drawn_line_contrast(frame);  // the figure before labels and panel
  }
  // The figure decides whether a panel fits (Figure::panel_left_out at tiny sizes).
  const bool panel = options.overlay.enabled && fig.panel_reserve.has_value();
  if (!panel && fig.labels.empty()) return;  // leave the framebuffer untouched

  if (!state_) state_ = std::make_unique<State>();
  State& st = *state_;
  ImGui::SetCurrentContext(st.context);
  if (!st.backend) st.backend = std::make_unique<ImGuiGlRenderer>();

  const float scale = fig.overlay_scale;
  FontSizes sizes;
  sizes.panel = std::max(6.0f, std::round(kPanelFontPx * scale));
  sizes.small = std::max(5.0f, std::round(sizes.panel * kSmallFontRatio));
  sizes.label = std::max(6.0f, std::round(fig.label_font_px));
  sizes.typeface = fig.label_typeface;
  st.ensure_fonts(sizes);

  // Style: ImGui's defaults scaled, then rotviz's panel look for the theme.
  const PanelColors colors = panel_colors(options.style.theme);
  const float s = sizes.panel / kPanelFontPx;  // the scale the rounded font size really has
  ImGuiStyle style;
  style.WindowPadding = ImVec2(11, 9);
  style.ItemSpacing = ImVec2(8, 2);
  style.WindowRounding = 4;
  style.WindowBorderSize = 1;
  style.AntiAliasedFill = true;
  style.AntiAliasedLines = true;
  style.ScaleAllSizes(s);
  style.WindowBorderSize = std::max(1.0f, std::round(s));
  style.Colors[ImGuiCol_WindowBg] = colors.background;
  style.Colors[ImGuiCol_Border] = colors.border;
  style.Colors[ImGuiCol_BorderShadow] = ImVec4(0, 0, 0, 0);
  style.Colors[ImGuiCol_Text] = colors.text;
  style.Colors[ImGuiCol_Separator] = colors.border;
  ImGui::GetStyle() = style;

  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(frame.width), static_cast<float>(frame.height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;

  const float margin = std::round(kPanelMarginPx * s);
  ImVec2 pos(margin, margin), pivot(0, 0);
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;
  switch (options.overlay.corner) {
    case Corner::top_left: break;
    case Corner::top_right: pos = ImVec2(W - margin, margin), pivot = ImVec2(1, 0); break;
    case Corner::bottom_left: pos = ImVec2(margin, H - margin), pivot = ImVec2(0, 1); break;
    case Corner::bottom_right: pos = ImVec2(W - margin, H - margin), pivot = ImVec2(1, 1); break;
  }
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs |
                                      ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoFocusOnAppearing;

  const PanelContent content = panel ? build_panel(analysis, extras, options.overlay) : PanelContent{};
  // Two frames: the first lays out (an auto-resized window learns its size), the second draws.
  for (int pass = 0; pass < 2; ++pass) {
    const bool final_pass = pass == 1;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui::NewFrame();
    if (panel) {
      ImGui::SetNextWindowPos(pos, ImGuiCond_Always, pivot);
      ImGui::Begin("rotviz panel", nullptr, kFlags);
      PanelWriter writer{Fonts{st.sans, st.mono, st.small}, colors, final_pass ? &report_.texts : nullptr};
      draw_panel(writer, content, fig.palette);
      if (final_pass) {
        const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
        report_.panel = Rect{{p.x, p.y}, {p.x + sz.x, p.y + sz.y}};
        report_.layout.panel = report_.panel;
      }
      ImGui::End();
    }
    if (final_pass && !fig.labels.empty()) {
      // Labels: placed around the panel, drawn below it (background draw list). Each is set in
      // runs (rotviz/render/figure/label_text.hpp): italic letters, upright scripts, arrows.
      const float size = st.sizes.label;  // the labels' em
      // The halo: `halo_in` px of opaque background around each glyph (≥ 2: one px lets the
      // figure through), and one more px for its anti-aliased edge. The layout report
      // measures the inner `halo_in` px.
      const float halo_in = std::max(2.0f, std::round(size * 0.11f));
      const float halo = halo_in + 1.0f;
      label_halo_px_ = halo_in;
      const auto font_of = [&](const LabelRun& r) {
        switch (label_font_of(r)) {
          case OverlayFont::label_upright: return st.label_upright;
          case OverlayFont::label_bold: return st.label_bold;
          case OverlayFont::label_script: return st.label_script;
          default: return st.label;
        }
      };
      const MeasureRun measure = [&](const LabelRun& r, float) {
        ImFont* f = font_of(r);
        const char* b = r.text.data();
        RunMetrics m;
        m.advance = f->CalcTextSizeA(f->FontSize, FLT_MAX, 0, b, b + r.text.size()).x;
        float top = 0.0f;  // the highest ink of the run above the baseline
        for (const char32_t cp : font::decode_utf8(r.text))
          if (const ImFontGlyph* g = cp <= 0xFFFF ? f->FindGlyphNoFallback(static_cast<ImWchar>(cp)) : nullptr)
            top = std::max(top, f->Ascent - g->Y0);
        m.ink_top = top;
        return m;
      };
      std::vector<SetLabel> set(fig.labels.size());
      for (std::size_t i = 0; i < fig.labels.size(); ++i)
        set[i] = set_label(label_runs(fig.labels[i].text, fig.vector_decoration), size, kLabelAscent * size,
                           kLabelDescent * size, measure);
      auto box_size = [&](const LabelAnchor& l) {
        // By text (the placement may hand over a copy of the anchor): one text, one setting.
        const auto it = std::find_if(fig.labels.begin(), fig.labels.end(), [&](const LabelAnchor& a) { return a.text == l.text; });
        const SetLabel& t = set[static_cast<std::size_t>(it - fig.labels.begin())];
        return glm::vec2(t.width + 2 * halo, t.above + t.below + 2 * halo);
      };
      std::vector<Rect> obstacles;
      if (report_.panel) obstacles.push_back(report_.panel->expanded(std::round(4.0f * s)));
      LabelLayout layout;
      const float inset = std::round(kLabelMarginPx * s);
      layout.bounds = Rect{{inset, inset}, {W - inset, H - inset}};
      layout.gap_px = std::round(0.25f * size);
      layout.spacing_px = std::round(0.1f * size);
      report_.placements = place_figure_labels(fig, box_size, obstacles, layout);

      // Leaders and halos go below the panel (background list), the text above everything
      // (foreground list): they are drawn in two GL passes, so the layout report measures each
      // label against what its glyphs are really seen on — the figure under its halo.
      ImDrawList* dl = ImGui::GetBackgroundDrawList();
      ImDrawList* text_dl = ImGui::GetForegroundDrawList();
      const glm::vec3 bg = fig.palette.background;
      const ImU32 halo_col = color(bg, 1.0f);
      for (std::size_t i = 0; i < fig.labels.size(); ++i) {
        const LabelAnchor& l = fig.labels[i];
        const LabelPlacement& placement = report_.placements[i];
        const Rect& box = placement.box;
        if (placement.dropped) {  // hidden behind a body, or given way to a more important label
          report_.labels.push_back(Rect{});
          continue;
        }
        const float left = std::round(box.min.x + halo);
        const float baseline = std::round(box.min.y + halo + set[i].above);
        // A label fading in (l.alpha < 1) fades with its halo; the halo's stamps overlap,
        // so it fades as alpha², or a faint label would sit in a bright blot.
        const ImU32 halo_l = l.alpha < 1.0f ? color(bg, l.alpha * l.alpha) : halo_col;
        const ImU32 ink = color(l.color, l.alpha);
        if (placement.leader) {  // a label moved off its anchor: a thin line back to it, haloed
          const ImVec2 a((*placement.leader)[0].x, (*placement.leader)[0].y);
          const ImVec2 b((*placement.leader)[1].x, (*placement.leader)[1].y);
          const float thick = std::max(1.0f, std::round(size * 0.06f));
          dl->AddLine(a, b, halo_l, thick + 2.0f * std::max(1.0f, std::round(0.5f * halo_in)));
          dl->AddLine(a, b, ink, thick);
        }
        // Halo first (every run and arrow, so no halo covers a neighbour's ink): the text stamped
        // around two circles in the (opaque) background colour, on the background list; then
        // the ink, on the foreground list (the second pass).
        for (const bool halo_pass : {true, false}) {
          for (const SetRun& r : set[i].runs) {
            ImFont* f = font_of(r.run);
            const ImVec2 at(left + r.x, baseline - r.rise_px - f->Ascent);
            const char* b = r.run.text.data();
            const char* e = b + r.run.text.size();
            if (!halo_pass) {
              text_dl->AddText(f, f->FontSize, at, ink, b, e);
              report_.texts.push_back({label_font_of(r.run), r.run.text});
              continue;
            }
            constexpr int kStamps = 16;
            for (const float rad : {halo, halo_in, 0.5f * halo_in})
              for (int k = 0; k < kStamps; ++k) {
                const float a = 2.0f * static_cast<float>(M_PI) * static_cast<float>(k) / kStamps;
                dl->AddText(f, f->FontSize, ImVec2(at.x + rad * std::cos(a), at.y + rad * std::sin(a)), halo_l, b, e);
              }
          }
          for (const OverArrow& a : set[i].arrows) {
            const float y = baseline - a.height;
            const float w = a.thickness + (halo_pass ? 2.0f * halo : 0.0f);
            const ImU32 c = halo_pass ? halo_l : ink;
            ImDrawList* to = halo_pass ? dl : text_dl;
            const ImVec2 p0(left + a.x0, y), p1(left + a.x1, y);
            to->AddLine(p0, p1, c, w);
            to->AddLine(ImVec2(p1.x - a.head, y - 0.45f * a.head), p1, c, w);
            to->AddLine(ImVec2(p1.x - a.head, y + 0.45f * a.head), p1, c, w);
          }
        }
        report_.labels.push_back(box);
      }
    }
    ImGui::Render();
  }
  // Pass 1: halos, leaders and the panel; the layout report reads the labels' backgrounds;
  // pass 2: the label text (the foreground list, last in ImGui's draw data when not empty).
  ImDrawData& data = *ImGui::GetDrawData();
  ImDrawData first = data;
  const bool has_text = data.CmdListsCount > 0 && data.CmdLists[data.CmdListsCount - 1] == ImGui::GetForegroundDrawList();
  if (has_text) --first.CmdListsCount;
  st.backend->render(first, frame.width, frame.height);
  const bool measure = layout_report_ && !fig.labels.empty();
  if (measure) read_label_backgrounds(frame);
  if (has_text) {
    ImDrawData second = data;
    second.CmdLists = data.CmdLists + (data.CmdListsCount - 1);
    second.CmdListsCount = 1;
    st.backend->render(second, frame.width, frame.height);
  }
  if (measure) measure_labels(frame, label_halo_px_);
}

}  // namespace rotviz::render
