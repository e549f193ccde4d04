// SPDX-License-Identifier: MIT
/// The baked-in overlay (rotviz/render/gl/overlay.hpp) on real renders: the panel in its corner, off when
/// disabled, the same layout at any size, labels inside and apart, determinism, glyph coverage.

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <unistd.h>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/gl/font.hpp"
#include "rotviz/render/gl/imgui_backend.hpp"
#include "rotviz/render/gl/overlay_fonts.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

gl::Renderer& renderer() { return testing::shared_renderer(); }
gl::Overlay& overlay() { return testing::shared_overlay(); }

/// The default figure (labels on) of the reference rotation at a given size.
figure::FigureOptions figure(int width, int height) {
  figure::FigureOptions o;
  o.output.width = width;
  o.output.height = height;
  return o;
}

/// Share of pixels in the rectangle that differ from `bg` by more than 8 levels in some channel.
double share_changed(const image::Image& img, const image::Image& bg, int x0, int y0, int x1, int y1) {
  int changed = 0, total = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t *p = img.pixel(x, y), *q = bg.pixel(x, y);
      ++total;
      for (int c = 0; c < 4; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > 8) {
          ++changed;
          break;
        }
    }
  return total ? double(changed) / total : 0.0;
}

struct Render {
  image::Image image;
  gl::OverlayReport report;
};
Render render(const core::RotationAnalysis& a, const figure::FigureOptions& o, const figure::PanelExtras& x = {}) {
  Render r;
  r.image = renderer().render(a, o, testing::reference_matrix(), overlay().pass(a, o, x));
  r.report = overlay().last_report();
  return r;
}

TEST(Overlay, PanelAppearsInTheChosenCornerOnly) {
  const auto a = testing::reference_analysis();
  for (figure::Corner corner : {figure::Corner::top_left, figure::Corner::top_right, figure::Corner::bottom_left, figure::Corner::bottom_right}) {
    figure::FigureOptions o = figure(1280, 720);
    o.show.labels = false;
    o.overlay.corner = corner;
    // Transparent: the 90 %-opaque box raises the alpha of every pixel it covers (a white box
    // over a white background would change only its text).
    o.style.transparent_background = true;
    const image::Image plain = renderer().render(a, o, testing::reference_matrix());
    const Render r = render(a, o);
    if (std::getenv("ROTVIZ_OVERLAY_TEST_DUMP"))
      image::save_png(std::string(std::getenv("ROTVIZ_OVERLAY_TEST_DUMP")) + "/corner" + std::to_string(int(corner)) + ".png", r.image);
    ASSERT_TRUE(r.report.panel);
    const figure::Rect p = *r.report.panel;
    const bool left = corner == figure::Corner::top_left || corner == figure::Corner::bottom_left;
    const bool top = corner == figure::Corner::top_left || corner == figure::Corner::top_right;
    EXPECT_EQ(p.min.x < 640, left);
    EXPECT_EQ(p.min.y < 360, top);
    // A square of 100 px inside the panel's corner (the panel is > 250 px wide and tall at
    // 720 px): the box covers all of it, so every pixel differs from the render without overlay
    // (alpha 0 → ≥ 0.9 on the background; under the box, figure pixels move by ≥ 10 % towards
    // white, > 8 levels except where they are white already: 0.97 leaves room for those).
    const int cx = left ? 20 : 1280 - 120, cy = top ? 20 : 720 - 120;
    EXPECT_GT(share_changed(r.image, plain, cx, cy, cx + 100, cy + 100), 0.97) << int(corner);
    // The opposite corner is untouched: identical pixels.
    const int ox = left ? 1280 - 140 : 20, oy = top ? 720 - 140 : 20;
    EXPECT_EQ(share_changed(r.image, plain, ox, oy, ox + 120, oy + 120), 0.0) << int(corner);
  }
}

TEST(Overlay, DisabledLeavesTheImageIdenticalToTheNoOverlayRender) {
  const auto a = testing::reference_analysis();
  figure::FigureOptions o = figure(640, 360);
  o.show.labels = false;
  o.overlay.enabled = false;
  const image::Image plain = renderer().render(a, o, testing::reference_matrix());
  const Render r = render(a, o);
  EXPECT_FALSE(r.report.panel);
  EXPECT_TRUE(r.image == plain);
}

TEST(Overlay, PanelCoversTheSameShareOfTheImageAtAnySizeAboveTheTextMinimum) {
  const auto a = testing::reference_analysis();
  figure::FigureOptions small = figure(640, 360), large = figure(1280, 720), huge = figure(3840, 2160);
  const Render rs = render(a, small), rl = render(a, large), rh = render(a, huge);
  ASSERT_TRUE(rs.report.panel && rl.report.panel && rh.report.panel);
  auto share = [](const figure::Rect& p, double w, double h) { return glm::dvec2(p.width() / w, p.height() / h); };
  const glm::dvec2 s = share(*rs.report.panel, 640, 360), l = share(*rl.report.panel, 1280, 720),
                   h = share(*rh.report.panel, 3840, 2160);
  // Font sizes are whole pixels, glyph advances round too: 4 % relative slack at 2160 px. At
  // 360 px the text stays at the legible minimum (11 px instead of 7.5), in a form that keeps
  // the panel within its 12 % of a 16:9 image (issue 22).
  // (The share caps the text at 1280×720 in whole pixels, 13 px: one pixel is 1/13.)
  EXPECT_NEAR(h.x / l.x, 1.0, 0.08);
  EXPECT_NEAR(h.y / l.y, 1.0, 0.08);
  for (const glm::dvec2 q : {s, l, h}) {
    EXPECT_LE(q.x * q.y, 0.12);
    EXPECT_GT(q.x * q.y, 0.03);  // a real panel, not a speck
  }
  EXPECT_GT(l.x, 0.15);
  EXPECT_LT(l.x, 0.5);  // and not half the picture
}

TEST(Overlay, PanelScaleOptionScalesIt) {
  const auto a = testing::reference_analysis();
  // Below the size at which the panel's share of the image caps it (scale 1 at 1920×1080 is
  // capped): at 16:9 the text is asked 1.25 × larger (figure.cpp kWideTextBoost), so 0.64 →
  // 18 px text, 0.48 → 14 px, in the same form.
  figure::FigureOptions o = figure(1920, 1080);
  o.overlay.scale = 0.64f;
  const Render one = render(a, o);
  o.overlay.scale = 0.48f;
  const Render smaller = render(a, o);
  ASSERT_TRUE(one.report.panel && smaller.report.panel);
  EXPECT_NEAR(smaller.report.panel->height() / one.report.panel->height(), 0.75, 0.06);
}

TEST(Overlay, LabelsStayInsideTheImageApartAndOffThePanel) {
  const auto a = testing::reference_analysis();
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{400, 400}}) {
    figure::FigureOptions o = figure(w, h);
    o.show.eigenbasis = true;  // every label the figure has
    const Render r = render(a, o);
    ASSERT_GE(r.report.labels.size(), 10u);
    const figure::Rect image{{0, 0}, {float(w), float(h)}};
    for (std::size_t i = 0; i < r.report.labels.size(); ++i) {
      const figure::Rect& b = r.report.labels[i];
      EXPECT_TRUE(image.contains(b)) << w << "×" << h << " label " << i;
      for (std::size_t k = i + 1; k < r.report.labels.size(); ++k)
        EXPECT_FALSE(b.overlaps(r.report.labels[k])) << w << "×" << h << " labels " << i << ", " << k;
      if (w >= 640) {
        EXPECT_FALSE(b.overlaps(*r.report.panel)) << w << "×" << h << " label " << i;
      }
    }
  }
}

TEST(Overlay, SameFigureTwiceGivesIdenticalPixels) {
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(640, 360);
  const Render first = render(a, o);
  figure::FigureOptions other = figure(800, 500);  // a different frame in between: state must not leak
  other.style.theme = figure::Theme::dark;
  render(a, other);
  const Render second = render(a, o);
  EXPECT_TRUE(first.image == second.image);
}

/// φ = π (no b, no B), φ = 0 (no axis), no point (no rhombus), with animation extras.
std::vector<std::pair<core::RotationAnalysis, figure::PanelExtras>> panel_cases() {
  const Eigen::Vector3d w = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  figure::PanelExtras x;
  x.t = 0.5;
  x.angle_t_rad = 0.8;
  x.frame_index = 29;
  x.frame_count = 60;
  return {{testing::reference_analysis(), x},
          {core::analyze(core::rotation_from_axis_angle(w, M_PI), Eigen::Vector3d(1.0, 0.6, 0.3)), {}},
          {core::analyze(core::rotation_from_axis_angle(w, -2.0), Eigen::Vector3d(1.0, 0.6, 0.3)), {}},
          {core::analyze(testing::reference_matrix()), {}}};
}

/// The panel's text as laid out (its runs' sources in order) contains `text`.
bool printed(const gl::OverlayReport& r, std::string_view text) {
  if (!r.panel_layout) return false;
  std::string all;
  for (const figure::GlyphRun& g : r.panel_layout->runs) all += g.source;
  return all.find(text) != std::string::npos;
}

TEST(Overlay, DegenerateCasesSayWhatDoesNotExist) {
  const auto cases = panel_cases();
  figure::FigureOptions o = figure(640, 360);
  const Render half_turn = render(cases[1].first, o, cases[1].second);
  ASSERT_FALSE(cases[1].first.gibbs);  // really the φ = π branch
  EXPECT_TRUE(printed(half_turn.report, "do not exist at φ = π"));
  EXPECT_TRUE(printed(half_turn.report, "b, B"));
  const Render no_point = render(cases[3].first, o);
  EXPECT_TRUE(printed(no_point.report, "no point v₀ given"));
  EXPECT_FALSE(printed(no_point.report, "do not exist at φ = π"));
}

TEST(Overlay, EveryPrintedCodePointHasAGlyph) {
  // The default rows, then every section of the panel (the notes' sections' rows too).
  std::vector<std::vector<figure::PanelSection>> row_sets{figure::OverlayOptions{}.rows, {}};
  for (const auto& n : figure::kPanelSectionNames) row_sets[1].push_back(n.section);
  for (const auto& rows : row_sets)
  for (const auto& [a, x] : panel_cases()) {
    figure::FigureOptions o = figure(640, 360);
    o.show.eigenbasis = true;
    o.show.projections = true;
    o.overlay.rows = rows;
    o.overlay.euler = figure::GivenEulerAngles{"zyx", {60.0, -30.5, 20.0}};
    const Render r = render(a, o, x);
    ASSERT_FALSE(r.report.texts.empty());
    // Each string in the font that printed it: that font must have a real glyph for every
    // code point (else ImGui draws its '?' fallback).
    for (const gl::PrintedText& t : r.report.texts)
      for (char32_t cp : gl::font::decode_utf8(t.text))
        EXPECT_TRUE(overlay().has_glyph(cp, t.font))
            << "U+" << std::hex << unsigned(cp) << " in \"" << t.text << "\" (font " << int(t.font) << ")";
  }
}

/// Every code point the overlay's last draw printed, per font.
std::map<gl::OverlayFont, std::set<char32_t>> printed_code_points(const gl::OverlayReport& r) {
  std::map<gl::OverlayFont, std::set<char32_t>> out;
  for (const gl::PrintedText& t : r.texts)
    for (char32_t cp : gl::font::decode_utf8(t.text)) out[t.font].insert(cp);
  return out;
}

TEST(OverlayFonts, TheAtlasHoldsExactlyTheGlyphsTheFigurePrints) {
  // A fresh overlay: the shared one holds what earlier tests printed. Rasterising whole glyph
  // ranges at every size cost a still half of its overlay time (issue 19).
  gl::Overlay fresh;
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(640, 360);
  renderer().render(a, o, testing::reference_matrix(), fresh.pass(a, o));
  const auto printed = printed_code_points(fresh.last_report());
  ASSERT_TRUE(printed.count(gl::OverlayFont::label) && printed.count(gl::OverlayFont::text)) << "labels and panel printed";
  for (int f = 0; f < gl::kOverlayFontCount; ++f) {
    const auto font = static_cast<gl::OverlayFont>(f);
    const auto it = printed.find(font);
    for (char32_t cp = 0x21; cp < 0x7F; ++cp)
      EXPECT_EQ(fresh.has_glyph(cp, font), it != printed.end() && it->second.count(cp) > 0)
          << "'" << char(cp) << "' in font " << f;
  }
  EXPECT_FALSE(fresh.has_glyph(U'\u2080', gl::OverlayFont::label)) << "the italic label font holds no scripts";
  EXPECT_EQ(fresh.atlas_builds(), 1);
}

TEST(OverlayFonts, FramesThatPrintNoNewGlyphKeepTheAtlasANewGlyphAddsToIt) {
  gl::Overlay fresh;
  const auto a = testing::reference_analysis();
  figure::FigureOptions o = figure(640, 360);
  o.overlay.enabled = false;  // the labels only: their glyphs are known
  const auto draw = [&](const figure::FigureOptions& opt) { return renderer().render(a, opt, testing::reference_matrix(), fresh.pass(a, opt)); };
  const image::Image first = draw(o);
  ASSERT_EQ(fresh.atlas_builds(), 1);
  ASSERT_FALSE(fresh.has_glyph(U'c', gl::OverlayFont::label));
  const std::set<char32_t> italic = printed_code_points(fresh.last_report())[gl::OverlayFont::label];
  EXPECT_TRUE(draw(o) == first);  // an animation's next frame, same glyphs: the same atlas
  EXPECT_EQ(fresh.atlas_builds(), 1);
  figure::FigureOptions more = o;
  more.show.eigenbasis = true;  // adds c₂ and c₃: a new italic letter
  draw(more);
  EXPECT_EQ(fresh.atlas_builds(), 2);
  EXPECT_TRUE(fresh.has_glyph(U'c', gl::OverlayFont::label));
  for (char32_t cp : italic) EXPECT_TRUE(fresh.has_glyph(cp, gl::OverlayFont::label)) << "kept: U+" << std::hex << unsigned(cp);
  // Back to the first frame: the grown atlas holds its glyphs, and their bitmaps are the same.
  EXPECT_TRUE(draw(o) == first);
  EXPECT_EQ(fresh.atlas_builds(), 2);
  draw(figure(800, 500));  // a new size starts afresh
  EXPECT_EQ(fresh.atlas_builds(), 3);
  EXPECT_FALSE(fresh.has_glyph(U'c', gl::OverlayFont::label));
}

TEST(OverlayFonts, ACharacterNoFileHasIsDrawnAsTheQuestionMark) {
  // U+FDD0 is a noncharacter: no font has it. ImGui draws its fallback for it — '?', as when the
  // atlas held every printable glyph, not whichever glyph the font happened to get last.
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(64, 36);
  bool checked = false;
  renderer().render(a, o, testing::reference_matrix(), [&](const gl::OverlayFrame&) {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGuiContext* context = ImGui::CreateContext();
    {
      gl::ImGuiGlRenderer backend;
      gl::OverlayFonts fonts;
      gl::AtlasGlyphs glyphs;
      glyphs.typeface = figure::kDefaultLabelFont;
      glyphs.label_em = 12.0f;
      glyphs.add(gl::OverlayFont::label, "vx\uFDD0");
      fonts.ensure(glyphs, backend);
      const ImFont* f = fonts.font(gl::OverlayFont::label);
      ASSERT_NE(f, nullptr);
      EXPECT_FALSE(fonts.has_glyph(U'\uFDD0', gl::OverlayFont::label));
      EXPECT_TRUE(fonts.has_glyph(U'?', gl::OverlayFont::label));
      EXPECT_EQ(f->FindGlyph(0xFDD0), f->FindGlyphNoFallback('?'));
      glyphs.cps[static_cast<int>(gl::OverlayFont::label)].erase(U'\uFDD0');
      gl::OverlayFonts plain;  // every character found: no '?' is added
      plain.ensure(glyphs, backend);
      EXPECT_FALSE(plain.has_glyph(U'?', gl::OverlayFont::label));
      checked = true;
    }
    ImGui::DestroyContext(context);
    ImGui::SetCurrentContext(previous);
  });
  EXPECT_TRUE(checked);
}

}  // namespace
}  // namespace rotviz::render

// ---- fonts as untrusted input: a font works or throws, and leaves nothing for the next figure

namespace rotviz::render {
namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A 32-bit big-endian word at `at` (a sub-offset) of table `tag` set to `value`.
struct Patch {
  const char* tag;
  std::size_t at;
  std::uint32_t value;
};

/// DejaVu Sans with `patches`, written to a file outside the system font folders.
std::string corrupt_dejavu(const std::string& name, const std::vector<Patch>& patches) {
  std::string b = file_bytes(gl::font::sans_path());
  const auto be16 = [&](std::size_t i) { return std::uint32_t(std::uint8_t(b[i])) << 8 | std::uint8_t(b[i + 1]); };
  const auto be32 = [&](std::size_t i) { return be16(i) << 16 | be16(i + 2); };
  for (const Patch& p : patches) {
    for (std::size_t t = 0; t < be16(4); ++t) {
      const std::size_t entry = 12 + 16 * t;
      if (b.compare(entry, 4, p.tag) != 0) continue;
      const std::size_t where = be32(entry + 8) + p.at;
      for (int k = 0; k < 4; ++k) b[where + k] = static_cast<char>(p.value >> (24 - 8 * k));
    }
  }
  const std::string path = (std::filesystem::temp_directory_path() / ("rotviz_overlay_" + std::to_string(::getpid()) + name)).string();
  std::ofstream(path, std::ios::binary) << b;
  return path;
}

std::string corrupt_dejavu(const std::string& name, const char* tag, std::size_t at, std::uint32_t value) {
  return corrupt_dejavu(name, std::vector<Patch>{{tag, at, value}});
}

TEST(OverlayFonts, AFailingLabelFontLeavesNothingThatBreaksTheNextFigure) {
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(320, 180);
  const Render before = render(a, o);
  figure::FigureOptions bad = o;
  bad.style.label_typeface = "No Such Family At All";
  EXPECT_THROW(render(a, bad), figure::LabelFontError);
  bad.style.label_typeface = "/nonexistent/x.otf";
  EXPECT_THROW(render(a, bad), figure::LabelFontError);
  const Render after = render(a, o);  // aborted in ImGui ("Font Atlas not built") before
  EXPECT_TRUE(before.image == after.image);
}

TEST(OverlayFonts, FamiliesWithoutTheLabelLettersDrawThemFromTheirFallbacks) {
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(320, 180);
  figure::FigureOptions none = o;
  none.show.labels = false;
  const Render without = render(a, none);
  // fonts-stix's symbol families have none of the label characters: ImGui crashed starting a
  // font from a file without glyphs.
  for (const char* family : {"STIXVariants", "STIXIntegralsD", "STIXNonUnicode", "STIXSizeOneSym"}) {
    figure::FigureOptions f = o;
    f.style.label_typeface = family;
    Render r;
    ASSERT_NO_THROW(r = render(a, f)) << family;
    EXPECT_GT(share_changed(r.image, without.image, 0, 0, 320, 180), 0.001) << family << ": no label drawn";
  }
}

TEST(OverlayFonts, AFontFileOutsideTheSystemFoldersIsDrawnThroughFreeType) {
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(320, 180);
  figure::FigureOptions none = o;
  none.show.labels = false;
  const Render without = render(a, none);
  // A copy of DejaVu Serif (TrueType) in /tmp: untrusted, so its glyphs come through FreeType only.
  const std::string serif = "/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf";
  figure::FigureOptions s = o;
  s.style.label_typeface = serif;
  const Render system = render(a, s);
  const std::string copy = (std::filesystem::temp_directory_path() / ("rotviz_overlay_" + std::to_string(::getpid()) + ".ttf")).string();
  std::ofstream(copy, std::ios::binary) << file_bytes(serif);
  ASSERT_FALSE(gl::font::is_system_font(copy));
  figure::FigureOptions f = o;
  f.style.label_typeface = copy;
  const Render r = render(a, f);
  EXPECT_GT(share_changed(r.image, without.image, 0, 0, 320, 180), 0.001) << "no label drawn";
  EXPECT_LT(share_changed(r.image, system.image, 0, 0, 320, 180), 0.05) << "FreeType's glyphs are not those of the same font";
  std::filesystem::remove(copy);
}

// FreeType's CFF reader frees a wild pointer on a corrupt file the font fuzzer found: an OpenType
// font with CFF outlines is read only from the system font folders (font::refuse_untrusted_cff).
TEST(OverlayFonts, AnUntrustedCffFontIsRefusedInOneLine) {
  const auto a = testing::reference_analysis();
  const std::string copy = (std::filesystem::temp_directory_path() / ("rotviz_overlay_cff_" + std::to_string(::getpid()) + ".otf")).string();
  std::ofstream(copy, std::ios::binary) << file_bytes(figure::LabelFont::find(figure::kDefaultLabelFont).file(figure::LabelFace::italic));
  figure::FigureOptions f = figure(320, 180);
  f.style.label_typeface = copy;
  try {
    render(a, f);
    ADD_FAILURE() << "an untrusted CFF font was drawn";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(copy), std::string::npos) << m;
    EXPECT_NE(m.find("CFF outlines"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  std::filesystem::remove(copy);
}

// ImGui sizes a font by its line (ascender − descender): a line a few units tall made each glyph
// thousands of pixels large, which ImGui's FreeType builder copied past its 256 KiB buffers and
// FreeType took seconds to rasterise (fuzz_font: a SEGV, and units of more than 20 s). Each label
// glyph is measured at its atlas size first: such a font is refused at once, in one line.
TEST(OverlayFonts, AFontWhoseGlyphsAreHugeAtItsSizeIsRefusedInOneLine) {
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(320, 180);
  const Render before = render(a, o);
  // hhea ascender 20, descender −17 (of 2048 units); then no hhea line and an OS/2 line of one
  // unit, which FreeType takes (rotviz's own line_per_em falls back to 1.2 em there).
  const std::string thin = corrupt_dejavu("thin_line.ttf", "hhea", 4, (20u << 16) | 0xFFEFu);
  const std::string zero = corrupt_dejavu("os2_line.ttf", {{"hhea", 4, 0u}, {"OS/2", 68, 1u << 16}, {"OS/2", 74, 1u << 16}});
  for (const std::string& path : {thin, zero}) {
    figure::FigureOptions f = o;
    f.style.label_typeface = path;
    const auto start = std::chrono::steady_clock::now();
    try {
      render(a, f);
      ADD_FAILURE() << path << ": drawn";
    } catch (const figure::LabelFontError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find("its line (ascender − descender) is 0.0"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10)) << path;
    std::filesystem::remove(path);
  }
  EXPECT_TRUE(before.image == render(a, o).image);
}

TEST(OverlayFonts, AGlyphBitmapIsBoundedByItsLineAndByWhatImGuisFreeTypeBuilderHolds) {
  EXPECT_TRUE(gl::font::glyph_bitmap_fits(20, 30, {18.0f, true}));
  EXPECT_TRUE(gl::font::glyph_bitmap_fits(72, 72, {18.0f, true}));    // 4 lines
  EXPECT_FALSE(gl::font::glyph_bitmap_fits(73, 10, {18.0f, false}));  // more than 4 lines, whichever builder
  EXPECT_FALSE(gl::font::glyph_bitmap_fits(10, 73, {18.0f, false}));
  // A large label size: stb_truetype takes a 400 × 400 px glyph, ImGui's FreeType builder does not.
  EXPECT_TRUE(gl::font::glyph_bitmap_fits(400, 400, {600.0f, false}));
  EXPECT_FALSE(gl::font::glyph_bitmap_fits(400, 400, {600.0f, true}));
  EXPECT_FALSE(gl::font::glyph_bitmap_fits(501, 10, {600.0f, true}));
  EXPECT_TRUE(gl::font::glyph_bitmap_fits(240, 240, {600.0f, true}));
  EXPECT_FALSE(gl::font::glyph_bitmap_fits(-1, 10, {18.0f, false}));
  // Measured by FreeType at the atlas size: DejaVu's W at a 600 px line is about 600 × 430 px.
  std::ifstream in(gl::font::sans_path(), std::ios::binary);
  const std::vector<unsigned char> dejavu((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<char32_t> w{U'W'};
  EXPECT_EQ(gl::font::glyphs_through_freetype(dejavu, w, "DejaVuSans.ttf", "label font", gl::font::AtlasSize{600.0f, false}), w);
  EXPECT_EQ(gl::font::glyphs_through_freetype(dejavu, w, "DejaVuSans.ttf", "label font", gl::font::AtlasSize{18.0f, true}), w);
  try {
    gl::font::glyphs_through_freetype(dejavu, w, "DejaVuSans.ttf", "label font", gl::font::AtlasSize{600.0f, true});
    ADD_FAILURE() << "a 600 × 430 px glyph went to ImGui's FreeType builder";
  } catch (const gl::font::FontError& e) {
    EXPECT_NE(std::string(e.what()).find("the glyph of U+0057 would be"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the overlay's atlas holds"), std::string::npos) << e.what();
  }
}

TEST(OverlayFonts, ACorruptFontFileBesideASceneIsAnErrorOrDrawsNeverACrash) {
  const auto a = testing::reference_analysis();
  const figure::FigureOptions o = figure(320, 180);
  const Render before = render(a, o);
  // The cmap subtable offset and the loca entries moved past the end of the file: stb_truetype
  // trusted them and read outside the font.
  for (const auto& path : {corrupt_dejavu("cmap.ttf", "cmap", 8, 0x7FFFFFF0u), corrupt_dejavu("loca.ttf", "loca", 0, 0xFFFFFFFFu),
                           corrupt_dejavu("loca2.ttf", "loca", 200, 0x7FFFFFF0u), corrupt_dejavu("glyf.ttf", "glyf", 0, 0x7FFF7FFFu)}) {
    figure::FigureOptions f = o;
    f.style.label_typeface = path;
    try {
      render(a, f);
    } catch (const figure::LabelFontError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const gl::font::FontError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
  }
  EXPECT_TRUE(before.image == render(a, o).image);
}

}  // namespace
}  // namespace rotviz::render
