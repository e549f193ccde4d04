// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/overlay.hpp"

#include <cfloat>
#include <cmath>
#include <string>

#include <imgui.h>

#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/gl/drawn_line_contrast.hpp"
#include "rotviz/render/gl/font.hpp"
#include "rotviz/render/gl/imgui_backend.hpp"

namespace rotviz::render::gl {

namespace {

ImU32 color(glm::vec4 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }
ImVec2 at(glm::vec2 p) { return ImVec2(p.x, p.y); }

/// The label font a laid-out run is stamped in.
OverlayFont label_font_of(const figure::LabelGlyphRun& r) {
  if (r.script) return OverlayFont::label_script;
  switch (r.face) {
    case figure::LabelFace::upright: return OverlayFont::label_upright;
    case figure::LabelFace::bold_italic: return OverlayFont::label_bold;
    case figure::LabelFace::italic: break;
  }
  return OverlayFont::label;
}

/// The panel font a glyph run is stamped in.
OverlayFont panel_font_of(const figure::GlyphRun& r) {
  const bool italic = r.face != figure::LabelFace::upright;
  if (r.script) return italic ? OverlayFont::superscript_italic : OverlayFont::superscript;
  return italic ? OverlayFont::text_italic : OverlayFont::text;
}

/// What the atlas must hold for this draw: every character of the runs laid out, in its font.
AtlasGlyphs glyphs_printed(const figure::Figure& fig, const OverlayReport& r) {
  AtlasGlyphs g;
  g.typeface = fig.label_typeface;
  g.label_em = std::max(6.0f, std::round(fig.label_font_px));
  if (r.panel_layout) {
    g.panel_em = fig.panel_style->em_px;
    for (const figure::GlyphRun& run : r.panel_layout->runs) g.add(panel_font_of(run), run.text);
  }
  for (const figure::LaidOutLabel& l : r.label_layout.labels)
    if (l.drawn)
      for (const figure::LabelGlyphRun& run : l.runs) g.add(label_font_of(run), run.text);
  return g;
}

/// The panel's layout stamped into `dl`: its paths, then every glyph of its runs at the x the
/// layout gave it (rotviz/render/figure/panel_layout.hpp): nothing is measured or moved here.
void stamp_panel(ImDrawList* dl, const figure::PanelLayout& l, const OverlayFonts& fonts, std::vector<PrintedText>& record) {
  std::vector<ImVec2> pts;
  for (const figure::PanelPath& p : l.paths) {
    pts.assign(p.points.size(), ImVec2());
    for (std::size_t i = 0; i < p.points.size(); ++i) pts[i] = at(p.points[i]);
    if (p.filled) dl->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), color(p.color));
    else dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), color(p.color), p.closed ? ImDrawFlags_Closed : ImDrawFlags_None, p.width);
  }
  for (const figure::GlyphRun& r : l.runs) {
    const OverlayFont which = panel_font_of(r);
    ImFont* f = fonts.font(which);
    const std::u32string cps = font::decode_utf8(r.text);
    for (std::size_t i = 0; i < cps.size() && i < r.x.size(); ++i)
      if (cps[i] <= 0xFFFF && cps[i] != ' ')
        f->RenderChar(dl, f->FontSize, ImVec2(r.origin.x + r.x[i], r.origin.y - f->Ascent), color(r.color), static_cast<ImWchar>(cps[i]));
    record.push_back({which, r.text});
  }
}

/// A label's halo into `dl`: its text stamped around three circles in the halo's colour, and its
/// marks widened by the halo — every run and mark first, so no halo covers a neighbour's ink.
void stamp_halo(ImDrawList* dl, const figure::LaidOutLabel& l, const OverlayFonts& fonts) {
  const ImU32 halo = color(l.halo);
  constexpr int kStamps = 16;
  for (const figure::LabelGlyphRun& r : l.runs) {
    ImFont* f = fonts.font(label_font_of(r));
    const ImVec2 o(r.origin.x, r.origin.y - f->Ascent);
    for (const float rad : {l.halo_px, l.halo_px - 1.0f, 0.5f * l.halo_px})
      for (int k = 0; k < kStamps; ++k) {
        const float a = 2.0f * static_cast<float>(M_PI) * static_cast<float>(k) / kStamps;
        dl->AddText(f, f->FontSize, ImVec2(o.x + rad * std::cos(a), o.y + rad * std::sin(a)), halo, r.text.data(), r.text.data() + r.text.size());
      }
  }
  for (const figure::LabelLine& m : l.marks) dl->AddLine(at(m.a), at(m.b), halo, m.width_px + 2.0f * l.halo_px);
}

/// A label's text and marks into `dl`, in its ink.
void stamp_ink(ImDrawList* dl, const figure::LaidOutLabel& l, const OverlayFonts& fonts, std::vector<PrintedText>& record) {
  const ImU32 ink = color(l.ink);
  for (const figure::LabelGlyphRun& r : l.runs) {
    ImFont* f = fonts.font(label_font_of(r));
    dl->AddText(f, f->FontSize, ImVec2(r.origin.x, r.origin.y - f->Ascent), ink, r.text.data(), r.text.data() + r.text.size());
    record.push_back({label_font_of(r), r.text});
  }
  for (const figure::LabelLine& m : l.marks) dl->AddLine(at(m.a), at(m.b), ink, m.width_px);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

/// One ImGui context (its atlas: the fonts), its GL renderer.
struct Overlay::State {
  ImGuiContext* context = nullptr;
  std::unique_ptr<ImGuiGlRenderer> backend;
  OverlayFonts fonts;

  State() {
    IMGUI_CHECKVERSION();
    context = ImGui::CreateContext();
    ImGui::SetCurrentContext(context);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
    io.DeltaTime = 1.0f / 60.0f;
    backend = std::make_unique<ImGuiGlRenderer>();
  }
  ~State() {
    backend.reset();
    ImGui::DestroyContext(context);
  }
};

Overlay::Overlay() = default;
Overlay::~Overlay() = default;

bool Overlay::has_glyph(char32_t cp, OverlayFont font) const { return state_ && state_->fonts.has_glyph(cp, font); }

int Overlay::atlas_builds() const { return state_ ? state_->fonts.builds() : 0; }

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
  // The figure decides whether a panel fits (Figure::panel_left_out at tiny sizes). Without
  // panel and labels the framebuffer is left untouched.
  const bool panel = options.overlay.enabled && fig.panel_reserve.has_value();
  if (panel || !fig.labels.empty()) {
    lay_out(fig, analysis, options, extras, panel);
    stamp(frame);
  }
  report_.drawn = figure::drawn_figure(fig, report_.label_layout);
}

void Overlay::lay_out(const figure::Figure& fig, const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                      const figure::PanelExtras& extras, bool panel) {
  // The panel as the figure laid it out (Figure::panel_style, place_panel): stamped, not set.
  if (panel && fig.panel_style.has_value()) {
    report_.panel_layout = figure::place_panel(fig, figure::build_panel(analysis, extras, options));
    report_.panel = figure::Rect{report_.panel_layout->origin, report_.panel_layout->origin + report_.panel_layout->size};
    report_.layout.panel = report_.panel;
  }
  // Labels: laid out in the figure (rotviz/render/figure/label_layout.hpp); a label not drawn
  // (hidden behind a body, or no room) is reported with its reason and an empty box.
  if (!fig.labels.empty()) report_.label_layout = figure::lay_out_labels(fig);
  for (const figure::LaidOutLabel& l : report_.label_layout.labels) report_.labels.push_back(l.drawn ? l.box : figure::Rect{});
}

void Overlay::stamp(const OverlayFrame& frame) {
  const AtlasGlyphs glyphs = glyphs_printed(frame.figure, report_);
  if (std::all_of(std::begin(glyphs.cps), std::end(glyphs.cps), [](const auto& s) { return s.empty(); })) return;  // nothing printed
  if (!state_) state_ = std::make_unique<State>();
  ImGui::SetCurrentContext(state_->context);
  state_->fonts.ensure(glyphs, *state_->backend);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(frame.width), static_cast<float>(frame.height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  // One ImGui frame: its background list holds the panel, leaders and halos, its foreground
  // list the labels' text, drawn in two GL passes (render_passes).
  ImGui::NewFrame();
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  if (report_.panel_layout) stamp_panel(bg, *report_.panel_layout, state_->fonts, report_.texts);
  for (const figure::LaidOutLabel& l : report_.label_layout.labels) {
    if (!l.drawn) continue;
    label_halo_px_ = l.halo_px - 1.0f;  // measured: its inner part, inside the anti-aliased edge
    if (l.leader) bg->AddLine(at(l.leader->a), at(l.leader->b), color(l.leader_color), l.leader->width_px);
    stamp_halo(bg, l, state_->fonts);
    stamp_ink(ImGui::GetForegroundDrawList(), l, state_->fonts, report_.texts);
  }
  ImGui::Render();
  render_passes(frame);
}

void Overlay::render_passes(const OverlayFrame& frame) {
  // Pass 1: halos, leaders and the panel; the layout report reads the labels' backgrounds, so
  // it measures each label against what its glyphs are really seen on — the figure under its
  // halo; pass 2: the label text (the foreground list, last in ImGui's draw data when not empty).
  ImDrawData& data = *ImGui::GetDrawData();
  ImDrawData first = data;
  const bool has_text = data.CmdListsCount > 0 && data.CmdLists[data.CmdListsCount - 1] == ImGui::GetForegroundDrawList();
  if (has_text) --first.CmdListsCount;
  state_->backend->render(first, frame.width, frame.height);
  const bool measure = layout_report_ && !frame.figure.labels.empty();
  if (measure) read_label_backgrounds(frame);
  if (has_text) {
    ImDrawData second = data;
    second.CmdLists = data.CmdLists + (data.CmdListsCount - 1);
    second.CmdListsCount = 1;
    state_->backend->render(second, frame.width, frame.height);
  }
  if (measure) measure_labels(frame);
}

void Overlay::read_label_backgrounds(const OverlayFrame& frame) {
  backgrounds_.clear();
  for (std::size_t i = 0; i < report_.labels.size(); ++i)
    backgrounds_.push_back(report_.label_layout.labels[i].drawn ? std::optional(read_box(report_.labels[i], frame.width, frame.height))
                                                                : std::nullopt);
}

void Overlay::measure_labels(const OverlayFrame& frame) {
  const figure::Figure& fig = frame.figure;
  for (std::size_t i = 0; i < fig.labels.size() && i < report_.layout.labels.size() && i < backgrounds_.size(); ++i) {
    figure::LabelLayoutReport& out = report_.layout.labels[i];
    const figure::LaidOutLabel& l = report_.label_layout.labels[i];
    out.drawn = l.drawn;
    if (l.reason) out.reason = l.reason;
    out.leader = l.leader;
    if (!out.drawn || !backgrounds_[i]) continue;
    out.box = report_.labels[i];
    const BoxPixels after = read_box(report_.labels[i], frame.width, frame.height);
    out.contrast = label_contrast(*backgrounds_[i], after, fig.labels[i].color, fig.palette.background, label_halo_px_);
  }
  backgrounds_.clear();
}

}  // namespace rotviz::render::gl
