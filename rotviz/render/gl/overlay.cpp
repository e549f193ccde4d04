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

#include "rotviz/render/figure/caption.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/label_text.hpp"
#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/gl/drawn_line_contrast.hpp"
#include "rotviz/render/gl/font.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/imgui_backend.hpp"

namespace rotviz::render::gl {

namespace {

// ---------------------------------------------------------------------------------------------
// Glyphs beyond the panel's own words and numbers (rotviz/render/figure/panel.hpp panel_words,
// kPanelNumberGlyphs, kPanelSuperscriptGlyphs); tests/render/overlay_test.cpp checks that every
// string actually printed is covered.
// Stage captions: kCaptionGlyphs (rotviz/render/figure/caption.hpp).
/// Every label text of rotviz/render/figure/figure.hpp (LabelAnchor::text).
constexpr const char* kLabelGlyphs = "v₀ v₁ d⁺ d⁻ ω φ(t) φ/2 φ(t)/2 D C c₂ c₃ v₀* v₁* x y z Cayley geodesic";
/// What the panel's numbers add (figure spaces align them) and its scripts (the φ of the
/// eigenvalue circle, the ∗ of v₀*).
constexpr const char* kPanelExtraGlyphs = "\u2007 \u2217 φ";

ImU32 color(glm::vec3 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

constexpr float kPanelFontPx = 15.0f;    ///< the panel's em at overlay_scale 1 (label margins follow it)
constexpr float kLabelMarginPx = 4.0f;    ///< label ↔ picture edge

/// Font pixel sizes of one atlas; the atlas is rebuilt when they change.
struct FontSizes {
  float panel = 0, label = 0;  ///< ems; no panel fonts when panel is 0
  std::string typeface;  ///< the label font's spec
  bool operator==(const FontSizes&) const = default;
};

/// The label font a run is printed in.
OverlayFont label_font_of(const figure::LabelRun& run) {
  if (run.script) return OverlayFont::label_script;
  switch (run.face) {
    case figure::LabelFace::upright: return OverlayFont::label_upright;
    case figure::LabelFace::bold_italic: return OverlayFont::label_bold;
    case figure::LabelFace::italic: break;
  }
  return OverlayFont::label;
}
figure::LabelFace face_of(OverlayFont f) {
  switch (f) {
    case OverlayFont::label:
    case OverlayFont::text_italic:
    case OverlayFont::superscript_italic: return figure::LabelFace::italic;
    case OverlayFont::label_bold: return figure::LabelFace::bold_italic;
    default: return figure::LabelFace::upright;
  }
}
/// The panel font a glyph run is stamped in.
OverlayFont panel_font_of(const figure::GlyphRun& r) {
  const bool italic = r.face != figure::LabelFace::upright;
  if (r.script) return italic ? OverlayFont::superscript_italic : OverlayFont::superscript;
  return italic ? OverlayFont::text_italic : OverlayFont::text;
}
bool is_panel_font(OverlayFont f) {
  return f == OverlayFont::text || f == OverlayFont::text_italic || f == OverlayFont::superscript || f == OverlayFont::superscript_italic;
}

/// The run texts of every label, per label font (every decoration: the atlas serves them all).
const std::vector<std::string>& label_run_texts(OverlayFont f) {
  static const auto texts = [] {
    std::map<OverlayFont, std::vector<std::string>> out;
    const std::string_view all = kLabelGlyphs;
    for (std::size_t i = 0; i < all.size();) {
      const std::size_t j = std::min(all.find(' ', i), all.size());
      for (const figure::VectorDecoration d : {figure::VectorDecoration::plain, figure::VectorDecoration::arrow, figure::VectorDecoration::bold})
        for (const figure::LabelRun& r : figure::label_runs(all.substr(i, j - i), d)) out[label_font_of(r)].push_back(r.text);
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
  bool built = false;        ///< the atlas is whole (false while it is rebuilt)
  ImFont* panel[4] = {};     ///< per OverlayFont text … superscript_italic; null without a panel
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
      ranges[f] = font::glyph_ranges(printable_texts(static_cast<OverlayFont>(f)), is_panel_font(static_cast<OverlayFont>(f)));
  }
  ~State() {
    backend.reset();
    ImGui::DestroyContext(context);
  }

  void ensure_fonts(const FontSizes& wanted) {
    if (built && wanted == sizes) return;
    // Resolved before the atlas is cleared, and `built` is false until the atlas is whole again:
    // a font that fails leaves nothing half-built for the next figure (it rebuilds).
    const figure::LabelFont& lf = figure::LabelFont::find(wanted.typeface);
    const std::string label_what = "label font \"" + lf.spec() + "\"";
    built = false;
    for (ImFont*& f : panel) f = nullptr;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    merged_ranges.clear();
    font_files.clear();  // the atlas borrowed them; only this build's files are kept (a stream of families stays bounded)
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
      if (em > 0.0f) px = em * font::line_per_em(bytes);
      config.FontDataOwnedByAtlas = false;
      ImFont* f = io.Fonts->AddFontFromMemoryTTF(bytes.data(), static_cast<int>(bytes.size()), px, &config, glyphs);
      if (f == nullptr) throw std::runtime_error("overlay: cannot load the font " + path);
      return f;
    };
    // The label fonts: each face's file, then (merged into it) the files fontconfig gives for
    // the characters that face lacks (rotviz/render/figure/label_font.hpp). Each file is given
    // only the characters FreeType finds in it, and a file with none is left out: ImGui cannot
    // start a font from a file without glyphs (it crashed on STIXVariants, which has no letters).
    const auto files_of = [&](OverlayFont role) {  // per file: the characters it is asked for
      std::map<std::string, std::vector<char32_t>> cps;
      const figure::LabelFace face = face_of(role);
      for (const std::string_view t : printable_texts(role))
        for (const char32_t cp : font::decode_utf8(t)) cps[lf.file_for(face, cp)].push_back(cp);
      if (is_panel_font(role))
        for (char32_t cp = 32; cp < 127; ++cp) cps[lf.file_for(face, cp)].push_back(cp);
      cps[lf.file(face)];  // the face's own file, even when it draws none of them
      return cps;
    };
    // stb_truetype trusts a file's offsets; only fonts the package manager installed reach it.
    // With any other file the whole atlas is rasterised through FreeType, whose ImGui builder
    // bounds no glyph: each label glyph is measured at its atlas size first (glyphs_through_freetype).
    // The panel is set in the label font too (rotviz/render/figure/panel_layout.hpp).
    std::vector<OverlayFont> roles{OverlayFont::label, OverlayFont::label_upright, OverlayFont::label_bold,
                                   OverlayFont::label_script};
    if (wanted.panel > 0.0f)
      roles.insert(roles.end(), {OverlayFont::text, OverlayFont::text_italic, OverlayFont::superscript,
                                 OverlayFont::superscript_italic});
    bool freetype_atlas = false;
    for (const OverlayFont role : roles)
      for (const auto& entry : files_of(role)) freetype_atlas = freetype_atlas || !font::is_system_font(entry.first);
    auto add_label = [&](OverlayFont role, float em) {
      const figure::LabelFace face = face_of(role);
      std::map<std::string, std::vector<char32_t>> cps = files_of(role);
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
          // At the size add() asks the atlas for: each glyph's bitmap is bounded there.
          has = font::glyphs_through_freetype(bytes, cps[file], file, label_what,
                                              font::AtlasSize{em * font::line_per_em(bytes), freetype_atlas});
        } catch (const font::FontError& e) {
          font_files.erase(file);
          throw figure::LabelFontError(e.what());
        }
        std::vector<std::uint16_t> r = ranges_of(has);
        if (r.size() < 3) continue;  // no glyph in the 16-bit range ImGui holds
        merged_ranges.push_back(std::move(r));
        ImFont* added = add(file, 0.0f, role, &merged_ranges.back(), em, f != nullptr, label_what);
        if (f == nullptr) f = added;
      }
      if (f == nullptr) throw figure::LabelFontError(label_what + ": none of its files has a glyph for the labels' characters");
      return f;
    };
    label = add_label(OverlayFont::label, wanted.label);
    label_upright = add_label(OverlayFont::label_upright, wanted.label);
    label_bold = add_label(OverlayFont::label_bold, wanted.label);
    label_script = add_label(OverlayFont::label_script, std::round(wanted.label * figure::kScriptScale));
    // The panel (rotviz/render/figure/panel_layout.hpp): the label font at the panel's em, its
    // scripts at kScriptScale of it, upright and italic.
    if (wanted.panel > 0.0f) {
      const float script = std::round(figure::kScriptScale * wanted.panel);
      panel[0] = add_label(OverlayFont::text, wanted.panel);
      panel[1] = add_label(OverlayFont::text_italic, wanted.panel);
      panel[2] = add_label(OverlayFont::superscript, script);
      panel[3] = add_label(OverlayFont::superscript_italic, script);
    }
    io.Fonts->FontBuilderIO = freetype_atlas ? ImGuiFreeType::GetBuilderForFreeType() : nullptr;
    io.Fonts->FontBuilderFlags = ImGuiFreeTypeBuilderFlags_NoHinting;  // as unhinted as stb_truetype's
    io.Fonts->Flags |= ImFontAtlasFlags_NoMouseCursors;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    if (!io.Fonts->Build()) throw std::runtime_error("overlay: building the font atlas failed");
    io.Fonts->GetTexDataAsAlpha8(&pixels, &w, &h);
    io.Fonts->SetTexID(backend->upload_atlas(pixels, w, h));
    io.Fonts->ClearTexData();  // the GL texture has it now
    sizes = wanted;
    built = true;
  }
};

namespace {

/// The panel's layout stamped into `dl`: its paths, then every glyph of its runs at the x the
/// layout gave it (rotviz/render/figure/panel_layout.hpp): nothing is measured or moved here.
void stamp_panel(ImDrawList* dl, const figure::PanelLayout& l, ImFont* const fonts[4], std::vector<PrintedText>& record) {
  std::vector<ImVec2> pts;
  for (const figure::PanelPath& p : l.paths) {
    pts.assign(p.points.size(), ImVec2());
    for (std::size_t i = 0; i < p.points.size(); ++i) pts[i] = ImVec2(p.points[i].x, p.points[i].y);
    const ImU32 c = ImGui::ColorConvertFloat4ToU32(ImVec4(p.color.r, p.color.g, p.color.b, p.color.a));
    if (p.filled) dl->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), c);
    else dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), c, p.closed ? ImDrawFlags_Closed : ImDrawFlags_None, p.width);
  }
  for (const figure::GlyphRun& r : l.runs) {
    const OverlayFont which = panel_font_of(r);
    ImFont* f = fonts[static_cast<int>(which)];
    const ImU32 c = ImGui::ColorConvertFloat4ToU32(ImVec4(r.color.r, r.color.g, r.color.b, r.color.a));
    const std::u32string cps = font::decode_utf8(r.text);
    for (std::size_t i = 0; i < cps.size() && i < r.x.size(); ++i)
      if (cps[i] <= 0xFFFF && cps[i] != ' ')
        f->RenderChar(dl, f->FontSize, ImVec2(r.origin.x + r.x[i], r.origin.y - f->Ascent), c, static_cast<ImWchar>(cps[i]));
    record.push_back({which, r.text});
  }
}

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

BoxPixels read_box(const figure::Rect& box, int width, int height) {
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
    backgrounds_.push_back(!report_.label_layout.labels[i].drawn ? BoxPixelsHandle{} : std::make_shared<BoxPixels>(read_box(report_.labels[i], frame.width, frame.height)));
}

void Overlay::measure_labels(const OverlayFrame& frame, float halo_px) {
  // The local background of a label's text: the pixels around its glyphs — within the halo's
  // radius of a glyph pixel, not on one — as they are before the text is drawn (figure, panel
  // and halo: read_label_backgrounds). Glyph pixels are those the text changed (read again
  // now). Its mean in linear light, each pixel composited over the background (a transparent
  // figure is judged on its own background colour), against the label's colour.
  const figure::Figure& fig = frame.figure;
  const glm::vec3 bg = fig.palette.background;
  const int r = std::max(1, static_cast<int>(std::lround(halo_px)));
  for (std::size_t i = 0; i < fig.labels.size() && i < report_.layout.labels.size() && i < backgrounds_.size(); ++i) {
    figure::LabelLayoutReport& out = report_.layout.labels[i];
    out.drawn = report_.label_layout.labels[i].drawn;
    if (const char* why = report_.label_layout.labels[i].reason) out.reason = why;
    out.leader = report_.label_layout.labels[i].leader;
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
        sum += figure::relative_luminance(glm::clamp(c, 0.0f, 1.0f));
        ++n;
      }
    if (n == 0) continue;
    const double l_bg = sum / static_cast<double>(n);
    const double l_text = figure::relative_luminance(fig.labels[i].color);
    out.contrast = (std::max(l_bg, l_text) + 0.05) / (std::min(l_bg, l_text) + 0.05);
  }
  backgrounds_.clear();
}
Overlay::~Overlay() = default;

const std::vector<std::string_view>& Overlay::printable_texts(OverlayFont font) {
  // Every panel font holds every character the panel can print (words, numbers, scripts and
  // captions): a run's face and size decide the font, not its characters.
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> w = figure::panel_words();
    for (const char* extra : {figure::kCaptionGlyphs, figure::kPanelNumberGlyphs, figure::kPanelSuperscriptGlyphs, kPanelExtraGlyphs}) w.push_back(extra);
    return w;
  }();
  static const auto label_views = [] {
    std::map<OverlayFont, std::vector<std::string_view>> out;
    for (const OverlayFont f : {OverlayFont::label, OverlayFont::label_upright, OverlayFont::label_bold, OverlayFont::label_script})
      for (const std::string& t : label_run_texts(f)) out[f].push_back(t);
    return out;
  }();
  switch (font) {
    case OverlayFont::text:
    case OverlayFont::text_italic:
    case OverlayFont::superscript:
    case OverlayFont::superscript_italic: return words;
    case OverlayFont::label:
    case OverlayFont::label_upright:
    case OverlayFont::label_bold:
    case OverlayFont::label_script: return label_views.at(font);
  }
  return words;
}

bool Overlay::has_glyph(char32_t cp, OverlayFont font) const {
  if (!state_ || !state_->built || cp > 0xFFFF) return false;
  const ImFont* fonts[] = {state_->panel[0], state_->panel[1], state_->panel[2], state_->panel[3], state_->label,
                           state_->label_upright, state_->label_bold, state_->label_script};
  const ImFont* f = fonts[static_cast<int>(font)];
  return f != nullptr && f->FindGlyphNoFallback(static_cast<ImWchar>(cp)) != nullptr;
}

OverlayPass Overlay::pass(const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                          const figure::PanelExtras& extras) {
  return [this, &analysis, &options, extras](const OverlayFrame& frame) { draw(frame, analysis, options, extras); };
}

void Overlay::draw(const OverlayFrame& frame, const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                   const figure::PanelExtras& extras) {
  report_ = OverlayReport{};
  const figure::Figure& fig = frame.figure;
  if (layout_report_) {
    report_.layout = figure::figure_layout(fig);
    report_.layout.elements = drawn_line_contrast(frame);  // the figure before labels and panel
  }
  // The figure decides whether a panel fits (Figure::panel_left_out at tiny sizes).
  const bool panel = options.overlay.enabled && fig.panel_reserve.has_value();
  if (!panel && fig.labels.empty()) {  // leave the framebuffer untouched
    report_.drawn = figure::drawn_figure(fig, report_.label_layout);
    return;
  }

  if (!state_) state_ = std::make_unique<State>();
  State& st = *state_;
  ImGui::SetCurrentContext(st.context);
  if (!st.backend) st.backend = std::make_unique<ImGuiGlRenderer>();

  // The panel as the figure laid it out (Figure::panel_style, place_panel): stamped, not set.
  const bool panel_drawn = panel && fig.panel_style.has_value();
  if (panel_drawn) report_.panel_layout = figure::place_panel(fig, figure::build_panel(analysis, extras, options));
  FontSizes sizes;
  sizes.panel = panel_drawn ? fig.panel_style->em_px : 0.0f;
  sizes.label = std::max(6.0f, std::round(fig.label_font_px));
  sizes.typeface = fig.label_typeface;
  st.ensure_fonts(sizes);
  const float s = std::round(kPanelFontPx * fig.overlay_scale) / kPanelFontPx;  // the label margins' scale

  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(frame.width), static_cast<float>(frame.height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;

  // One ImGui frame: its background list holds the panel, leaders and halos, its foreground
  // list the labels' text.
  {
    const bool final_pass = true;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui::NewFrame();
    if (panel_drawn) {
      const figure::PanelLayout& l = *report_.panel_layout;
      stamp_panel(ImGui::GetBackgroundDrawList(), l, st.panel, report_.texts);
      report_.panel = figure::Rect{l.origin, l.origin + l.size};
      report_.layout.panel = report_.panel;
    }
    if (final_pass && !fig.labels.empty()) {
      // Labels: laid out in the figure (rotviz/render/figure/label_layout.hpp), stamped here:
      // leaders and halos below the panel (background list), the text above everything
      // (foreground list). They are drawn in two GL passes, so the layout report measures each
      // label against what its glyphs are really seen on — the figure under its halo.
      report_.label_layout = figure::lay_out_labels(fig);
      const auto font_of = [&](const figure::LabelGlyphRun& r) {
        if (r.script) return st.label_script;
        switch (r.face) {
          case figure::LabelFace::upright: return st.label_upright;
          case figure::LabelFace::bold_italic: return st.label_bold;
          case figure::LabelFace::italic: break;
        }
        return st.label;
      };
      const auto role_of = [](const figure::LabelGlyphRun& r) {
        return r.script ? OverlayFont::label_script
               : r.face == figure::LabelFace::upright ? OverlayFont::label_upright
               : r.face == figure::LabelFace::bold_italic ? OverlayFont::label_bold
                                                  : OverlayFont::label;
      };
      ImDrawList* dl = ImGui::GetBackgroundDrawList();
      ImDrawList* text_dl = ImGui::GetForegroundDrawList();
      for (const figure::LaidOutLabel& l : report_.label_layout.labels) {
        if (!l.drawn) {  // hidden behind a body, or no room: reported with its reason
          report_.labels.push_back(figure::Rect{});
          continue;
        }
        label_halo_px_ = l.halo_px - 1.0f;  // measured: its inner part, inside the anti-aliased edge
        const ImU32 halo_col = color(glm::vec3(l.halo), l.halo.a);
        const ImU32 ink = color(glm::vec3(l.ink), l.ink.a);
        if (l.leader)
          dl->AddLine(ImVec2(l.leader->a.x, l.leader->a.y), ImVec2(l.leader->b.x, l.leader->b.y),
                      color(glm::vec3(l.leader_color), l.leader_color.a), l.leader->width_px);
        // Halo first (every run and mark, so no halo covers a neighbour's ink): the text stamped
        // around two circles in the halo's colour, on the background list; then the ink, on the
        // foreground list (the second pass).
        for (const bool halo_pass : {true, false}) {
          for (const figure::LabelGlyphRun& r : l.runs) {
            ImFont* f = font_of(r);
            const ImVec2 at(r.origin.x, r.origin.y - f->Ascent);
            const char* b = r.text.data();
            const char* e = b + r.text.size();
            if (!halo_pass) {
              text_dl->AddText(f, f->FontSize, at, ink, b, e);
              report_.texts.push_back({role_of(r), r.text});
              continue;
            }
            constexpr int kStamps = 16;
            for (const float rad : {l.halo_px, l.halo_px - 1.0f, 0.5f * l.halo_px})
              for (int k = 0; k < kStamps; ++k) {
                const float a = 2.0f * static_cast<float>(M_PI) * static_cast<float>(k) / kStamps;
                dl->AddText(f, f->FontSize, ImVec2(at.x + rad * std::cos(a), at.y + rad * std::sin(a)), halo_col, b, e);
              }
          }
          for (const figure::LabelLine& m : l.marks) {
            const float w = m.width_px + (halo_pass ? 2.0f * l.halo_px : 0.0f);
            (halo_pass ? dl : text_dl)->AddLine(ImVec2(m.a.x, m.a.y), ImVec2(m.b.x, m.b.y), halo_pass ? halo_col : ink, w);
          }
        }
        report_.labels.push_back(l.box);
      }
    }
    ImGui::Render();
  }
  report_.drawn = figure::drawn_figure(fig, report_.label_layout);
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

}  // namespace rotviz::render::gl
