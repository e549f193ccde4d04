// SPDX-License-Identifier: MIT
// `rotviz render -o fig.pdf|.svg|.eps`: every scene of assets/scenes rasterised back (pdftoppm,
// rsvg-convert) against its PNG; the files checked by the tools that read them (qpdf, pdffonts,
// pdftotext, pdfinfo, rsvg-convert's XML parser, ghostscript); --latex; bad input.
// The tools are Debian packages that scripts/install-deps.sh installs (poppler-utils, qpdf,
// librsvg2-bin, ghostscript); a missing one fails the test, naming it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/text/utf8.hpp"
#include "run_binary.hpp"
#include "shell_tools.hpp"
#include "test_folder.hpp"

namespace rotviz::test {
namespace {

namespace fs = std::filesystem;

class VectorCli : public TestFolder {
 protected:
  void require(const std::string& tool, const std::string& package) { require_tool(tool, package); }
};

// ---- every scene: the vector figure rasterised matches the PNG ---------------------------------

class VectorScenes : public VectorCli, public ::testing::WithParamInterface<std::string> {};

TEST_P(VectorScenes, RasterisedPdfAndSvgMatchThePng) {
  require("pdftoppm", "poppler-utils");
  require("rsvg-convert", "librsvg2-bin");
  const fs::path scene = fs::path(ROTVIZ_SCENES_DIR) / (GetParam() + ".toml");
  // With the panel: the vector figure draws it as the PNG does (rotviz/render/vector/panel.hpp).
  for (const char* ext : {"png", "pdf", "svg"}) {
    const auto r = run_rotviz({"render", scene.string(), "-q", "-o", (dir_ / ("f." + std::string(ext))).string()});
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
  }
  const render::image::Image png = render::image::load_png(dir_ / "f.png");
  const std::string size = " -scale-to-x " + std::to_string(png.width) + " -scale-to-y " + std::to_string(png.height);
  ASSERT_EQ(sh("pdftoppm -png -singlefile" + size + " " + q(dir_ / "f.pdf") + " " + q(dir_ / "pdf")).status, 0);
  ASSERT_EQ(sh("rsvg-convert -w " + std::to_string(png.width) + " -h " + std::to_string(png.height) + " -b white " +
               q(dir_ / "f.svg") + " -o " + q(dir_ / "svg.png")).status, 0);
  // Tolerance: a pixel counts as different when a channel is off by more than 64 of 255 — the
  // PNG's 4× MSAA and the vector rasterisers' coverage anti-aliasing differ by up to that along
  // edges, and ImGui's glyphs are hinted, cairo's not. At most 0.5 % of the pixels may differ:
  // measured 0.19–0.30 % (PDF) and 0.10–0.19 % (SVG) over the scenes with the panel, mostly its
  // glyph pixels (0.04–0.17 % when both left the panel out). The PNG's panel ink alone is 0.98 %
  // of the reference figure's pixels: a vector figure missing its panel, or with the panel's text
  // collapsed or shifted, fails. The reference
  // figure turned by 0.5° of azimuth differs in 1.10 %, by 1° in 1.68 %: a misplaced element
  // fails. An element painted over what hides it is tested exactly, pixel by pixel, by the
  // hand-made cases of tests/render/vector/hidden_surface_test.cpp.
  const render::image::CompareTolerance tol{64, 0.005};
  for (const char* raster : {"pdf.png", "svg.png"}) {
    render::image::Image img = render::image::load_png(dir_ / raster);
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // both opaque on white
    render::image::Image ref = png;
    for (std::size_t i = 3; i < ref.rgba.size(); i += 4) ref.rgba[i] = 255;
    const auto c = render::image::compare_images(ref, img, tol);
    std::printf("%s %s: %.3f %% of pixels over %d, max %d\n", GetParam().c_str(), raster, 100.0 * c.share,
                tol.max_delta, c.max_delta_seen);
    EXPECT_TRUE(c.within_tolerance) << GetParam() << " " << raster << ": " << 100.0 * c.share << " % of pixels differ by > "
                                    << tol.max_delta;
  }
}

INSTANTIATE_TEST_SUITE_P(AssetScenes, VectorScenes,
                         ::testing::Values("reference", "cayley_rhombus", "derivation", "eigen_plane", "euler_axis",
                                           "path_comparison", "rodrigues", "spherical_displacement"));

// ---- the files, checked by the tools that read them ---------------------------------------------

TEST_F(VectorCli, PdfIsValidWithEmbeddedFontsSearchableLabelsAndMetadata) {
  require("qpdf", "qpdf");
  require("pdffonts", "poppler-utils");
  const fs::path scene = fs::path(ROTVIZ_SCENES_DIR) / "reference.toml";
  const fs::path pdf = dir_ / "fig.pdf";
  const auto r = run_rotviz({"render", scene.string(), "-o", pdf.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");
  EXPECT_EQ(sh("qpdf --check " + q(pdf) + " >/dev/null").status, 0);
  // Every font embedded: pdffonts' "emb" column says yes on each font line.
  const std::string fonts = sh("pdffonts " + q(pdf)).out;
  std::istringstream lines(fonts);
  std::string line;
  int font_lines = 0, label_font_lines = 0;
  for (int i = 0; std::getline(lines, line); ++i) {
    if (i < 2 || line.empty()) continue;
    ++font_lines;
    // The panel in DejaVu, the labels in the math font (STIX General, italic and upright).
    label_font_lines += line.find("STIXGeneral-") != std::string::npos;
    EXPECT_TRUE(line.find("DejaVuSans") != std::string::npos || line.find("+STIXGeneral-Italic ") != std::string::npos ||
                line.find("+STIXGeneral-Regular ") != std::string::npos)
        << line;
    EXPECT_NE(line.find(" yes yes yes "), std::string::npos) << "not embedded (emb sub uni): " << line;
  }
  EXPECT_GE(font_lines, 1) << fonts;
  EXPECT_NE(fonts.find("+STIXGeneral-Italic "), std::string::npos) << "the labels' letters are not in STIX italic: " << fonts;
  EXPECT_NE(fonts.find("+STIXGeneral-Regular "), std::string::npos) << "the labels' scripts are not upright STIX: " << fonts;
  EXPECT_GE(label_font_lines, 2);
  const std::string text = sh("pdftotext " + q(pdf) + " -").out;
  for (const char* label : {"ω", "d⁺", "d⁻", "v₀", "v₁", "D"})
    EXPECT_NE(text.find(label), std::string::npos) << label << " not in the text layer: " << text;
  // In this scene the fixed point C and the arc φ lie inside the body: the PNG leaves their
  // labels out, and so must the PDF (neither drawn nor parked in a corner).
  EXPECT_EQ(text.find("C"), std::string::npos) << "the hidden label C is in the text layer: " << text;
  const std::string info = sh("pdfinfo " + q(pdf)).out;
  EXPECT_NE(info.find("Creator:         rotviz "), std::string::npos) << info;
  EXPECT_NE(info.find("Title:           reference"), std::string::npos) << info;
  EXPECT_NE(info.find("Pages:           1"), std::string::npos) << info;
  // The Subject is the alt text (issue 11); the scene text rides in the document info's own key
  // /RotvizScene: the figure can be remade from itself.
  EXPECT_NE(info.find("Subject:         A rotation by phi = 100°"), std::string::npos) << info;
  const auto remade = run_rotviz({"scene", pdf.string()});
  EXPECT_EQ(remade.exit_code, 0) << remade.err;
  EXPECT_EQ(remade.out, slurp(scene));
  EXPECT_EQ(sh("pdfimages -list " + q(pdf) + " | tail -n +3 | wc -l").out, "0\n") << "a raster image is embedded";
}

// The panel is text: pdftotext finds its numbers as the panel prints them (the reference scene:
// φ = 100°, det A = 1, ω = (0.301, 0.501, 0.812)); --no-overlay leaves the panel out.
// An EPS's %%Title (the scene file's name) is cut to a DSC line's 255 bytes between UTF-8
// characters: "a" + 124 × "φ" puts the cut inside a φ when bytes are cut.
TEST_F(VectorCli, EpsTitleIsCutBetweenCharacters) {
  std::string stem = "a";
  for (int i = 0; i < 124; ++i) stem += "φ";
  const fs::path scene = dir_ / (stem + ".toml");
  fs::copy_file(fs::path(ROTVIZ_SCENES_DIR) / "reference.toml", scene);
  const auto r = run_rotviz({"render", scene.string(), "-q", "-o", (dir_ / "f.eps").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string eps = slurp(dir_ / "f.eps");
  const std::size_t at = eps.find("%%Title: ");
  ASSERT_NE(at, std::string::npos);
  const std::string line = eps.substr(at, eps.find('\n', at) - at);
  EXPECT_LE(line.size(), 255u);
  EXPECT_GE(line.size(), 252u);
  EXPECT_TRUE(text::is_valid_utf8(line)) << "the title was cut inside a character";
}

TEST_F(VectorCli, PanelIsSearchableTextAndNoOverlayLeavesItOut) {
  require("pdftotext", "poppler-utils");
  const fs::path scene = fs::path(ROTVIZ_SCENES_DIR) / "reference.toml";
  const fs::path pdf = dir_ / "fig.pdf", bare = dir_ / "bare.pdf", svg = dir_ / "fig.svg";
  ASSERT_EQ(run_rotviz({"render", scene.string(), "-o", pdf.string(), "-q"}).exit_code, 0);
  ASSERT_EQ(run_rotviz({"render", scene.string(), "--no-overlay", "-o", bare.string(), "-q"}).exit_code, 0);
  ASSERT_EQ(run_rotviz({"render", scene.string(), "-o", svg.string(), "-q"}).exit_code, 0);
  const char* numbers[] = {"100.0000°", "1.745329", "1.000000", "0.301,", "0.812)", "det A", "−0.068"};
  const std::string text = sh("pdftotext " + q(pdf) + " -").out;
  for (const char* n : numbers) EXPECT_NE(text.find(n), std::string::npos) << n << " not in the text layer: " << text;
  const std::string bare_text = sh("pdftotext " + q(bare) + " -").out;
  for (const char* n : numbers) EXPECT_EQ(bare_text.find(n), std::string::npos) << n << " printed with --no-overlay";
  EXPECT_NE(bare_text.find("ω"), std::string::npos) << "the labels stay with --no-overlay";
  // The panel in the label font (STIX), as the PNG sets it, no DejaVu left; no raster image.
  EXPECT_NE(sh("pdffonts " + q(pdf)).out.find("STIXGeneral-Regular"), std::string::npos);
  EXPECT_EQ(sh("pdffonts " + q(pdf)).out.find("DejaVuSansMono"), std::string::npos);
  EXPECT_EQ(sh("pdfimages -list " + q(pdf) + " | tail -n +3 | wc -l").out, "0\n") << "a raster image is embedded";
  const std::string s = slurp(svg);
  EXPECT_NE(s.find(">100.0000°</text>"), std::string::npos) << "the angle is not an SVG <text>";
  EXPECT_EQ(s.find("<image"), std::string::npos);
}

TEST_F(VectorCli, SvgParsesAndItsLabelsAreTextElements) {
  require("rsvg-convert", "librsvg2-bin");
  const fs::path svg = dir_ / "fig.svg";
  const auto r = run_rotviz({"render", (fs::path(ROTVIZ_SCENES_DIR) / "reference.toml").string(), "-o", svg.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // rsvg-convert parses with libxml2 and fails on malformed XML.
  EXPECT_EQ(sh("rsvg-convert " + q(svg) + " -o " + q(dir_ / "x.png")).status, 0);
  const std::string s = slurp(svg);
  EXPECT_EQ(s.substr(0, 5), "<?xml");
  // Set in runs: the letter italic, its script upright and smaller, in the label font.
  for (const char* label : {"font-style=\"italic\">ω</tspan></text>", "font-style=\"italic\">d</tspan><tspan",
                            "font-style=\"italic\">v</tspan><tspan", "font-size=\"15\">0</tspan></text>"})
    EXPECT_NE(s.find(label), std::string::npos) << label;
  EXPECT_NE(s.find("<text font-family=\"'STIXGeneral', "), std::string::npos);
  EXPECT_NE(s.find("font-family=\"'DejaVu Sans',"), std::string::npos);
  EXPECT_NE(s.find("<metadata>"), std::string::npos);
  EXPECT_NE(s.find("creator=\"rotviz "), std::string::npos);
  EXPECT_EQ(s.find("<image"), std::string::npos) << "a raster image is embedded";
  EXPECT_NE(s.find("fill-opacity="), std::string::npos) << "D's transparency is not real transparency";
}

TEST_F(VectorCli, EpsPassesGhostscript) {
  require("gs", "ghostscript");
  const fs::path eps = dir_ / "fig.eps";
  const auto r = run_rotviz({"render", (fs::path(ROTVIZ_SCENES_DIR) / "reference.toml").string(), "-o", eps.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(eps).substr(0, 23), "%!PS-Adobe-3.0 EPSF-3.0");
  EXPECT_EQ(sh("gs -q -dSAFER -dNOPAUSE -dBATCH -sDEVICE=nullpage " + q(eps) + " 2>&1").out, "");
  EXPECT_EQ(sh("gs -q -dSAFER -dNOPAUSE -dBATCH -sDEVICE=nullpage " + q(eps) + " >/dev/null 2>&1").status, 0);
}

TEST_F(VectorCli, FormatFlagOverridesTheExtensionAndSvgIsNoLongerAPng) {
  ASSERT_EQ(run_rotviz({"render", "--width", "64", "--height", "36", "-q", "-o", (dir_ / "x.svg").string()}).exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "x.svg").substr(0, 5), "<?xml");
  ASSERT_EQ(run_rotviz({"render", "--width", "64", "--height", "36", "-q", "--format", "pdf", "-o",
                        (dir_ / "y.png").string()}).exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "y.png").substr(0, 5), "%PDF-");
  ASSERT_EQ(run_rotviz({"render", "--width", "64", "--height", "36", "-q", "-o", (dir_ / "UPPER.PDF").string()}).exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "UPPER.PDF").substr(0, 5), "%PDF-");
}

TEST_F(VectorCli, LatexWritesThePdfWithoutTextAndTheLabelsAsMath) {
  require("pdftotext", "poppler-utils");
  const fs::path pdf = dir_ / "fig.pdf";
  // --no-overlay: the panel, when drawn, stays text in the PDF (it is laid out in the PNG's font).
  // The built-in figure: every one of its labels is in view (in reference.toml C and φ are inside the body).
  const auto r = run_rotviz({"render", "--latex", "--no-overlay", "-o", pdf.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(sh("pdftotext " + q(pdf) + " - | tr -d ' \\n\\f'").out, "") << "the PDF still has label text";
  EXPECT_EQ(sh("pdffonts " + q(pdf) + " | tail -n +3 | wc -l").out, "0\n");
  const std::string tex = slurp(dir_ / "fig.tex");
  for (const char* math : {"{$\\omega$}", "{$d^{+}$}", "{$v_{0}$}", "{$\\varphi$}", "{$d^{-}$}", "{$C$}", "{$v_{1}^{*}$}"})
    EXPECT_NE(tex.find(math), std::string::npos) << math << " not in:\n" << tex;
  EXPECT_NE(tex.find("\\includegraphics[width=\\unitlength]{fig.pdf}"), std::string::npos);
  EXPECT_EQ(run_rotviz({"render", "--latex", "-q", "-o", (dir_ / "f.svg").string()}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "f.svg"));
}

// Issue 22, vector parity: --latex keeps the labels' halos and leaders as graphics (only the
// text goes to the .tex); a transparent SVG/PDF gets the PNG's rim; EPS carries its alt text.
TEST_F(VectorCli, LatexKeepsHalosTransparentFilesGetTheRimEpsHasItsAltText) {
  require("pdftoppm", "poppler-utils");
  const std::string scene = (fs::path(ROTVIZ_SCENES_DIR) / "euler_axis.toml").string();
  const auto draw = [&](const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", scene, "-q", "-o", out.string(), "--width", "640", "--height", "360"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  // --latex with and without labels: the PDF differs where the halos (and leaders) are drawn.
  draw(dir_ / "with.pdf", {"--latex", "--no-overlay"});
  draw(dir_ / "without.pdf", {"--latex", "--no-overlay", "--no-labels"});
  for (const char* f : {"with", "without"})
    ASSERT_EQ(sh("pdftoppm -singlefile -r 72 " + q(dir_ / (std::string(f) + ".pdf")) + " " + q(dir_ / f)).status, 0);
  EXPECT_NE(slurp(dir_ / "with.ppm"), slurp(dir_ / "without.ppm")) << "--latex lost the labels' halos";
  EXPECT_EQ(sh("pdftotext " + q(dir_ / "with.pdf") + " - | tr -d ' \\n\\f'").out, "") << "label text in the PDF";

  // The rim: the background colour's strokes under the picture, only when transparent.
  draw(dir_ / "opaque.svg", {});
  draw(dir_ / "clear.svg", {"--transparent"});
  const auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const std::string opaque = slurp(dir_ / "opaque.svg"), clear = slurp(dir_ / "clear.svg");
  EXPECT_GT(count(clear, "stroke=\"#ffffff\""), count(opaque, "stroke=\"#ffffff\"") + 50);
  EXPECT_GT(count(clear, "<path"), count(opaque, "<path") + 50);

  // EPS: %%Description and its %%+ lines are the alt text (the SVG's <desc>), each line ≤ 255 bytes.
  draw(dir_ / "fig.eps", {});
  const std::string eps = slurp(dir_ / "fig.eps");
  std::string alt;
  std::size_t lines = 0;
  for (std::size_t at = eps.find("%%Description: "); at != std::string::npos;) {
    const std::size_t end = eps.find('\n', at);
    const std::string line = eps.substr(at, end - at);
    EXPECT_LE(line.size(), 255u);
    alt += line.substr(line.rfind("%%+ ", 0) == 0 ? 4 : 15);
    ++lines;
    at = eps.compare(end + 1, 4, "%%+ ") == 0 ? end + 1 : std::string::npos;
  }
  ASSERT_GT(lines, 1u);
  const std::size_t d0 = opaque.find("<desc id=\"desc\">") + 16, d1 = opaque.find("</desc>");
  EXPECT_EQ(alt, opaque.substr(d0, d1 - d0));
}

// Issue 26: -o fig.tikz. Colours named at the top, the scale and the restyling hook, D's
// translucency as fill opacity, a comment per element, the labels as math (the compile test is
// in vector_latex_test.cpp), repeated pens as styles, smooth runs as curves. Size of the
// reference figure without its panel at 1280×720: 16.5 KB before the curves and styles, 13.7 KB
// with them, 10.0 KB without what the opaque body covers (D behind it, hidden strokes), 7.4 KB
// with corners in whole pixels (from 1000 px up; curves stay in tenths; the raster match at
// that size is vector_latex_test.cpp's), the picture's default cap and no discs at covered cut
// ends. Sketch's .tex is 7.2 KB: curves in whole pixels too would make 7.0 KB, but their
// tangents no longer meet at a joint (a kink on D's rim at 3×). The bound catches a writer that
// stops leaving out what is covered, joining a face's pieces into one outline, its smooth runs
// into curves or a pen's pieces into one path.
TEST_F(VectorCli, TikzNamesItsColoursAndStaysSmall) {
  const fs::path tikz = dir_ / "reference.tikz";
  // Without the panel, as Sketch's figure (with it: 8.9 KB).
  const auto r = run_rotviz(
      {"render", (fs::path(ROTVIZ_SCENES_DIR) / "reference.toml").string(), "--no-overlay", "-o", tikz.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string t = slurp(tikz);
  std::printf("reference.tikz: %zu bytes\n", t.size());
  EXPECT_LT(t.size(), 7600u);
  for (const char* want : {"\\tikzset{", "rotviz axis/.style={rotvizaxis,line width=", "..controls(","\\definecolor{rotvizaxis}{RGB}{", "\\definecolor{rotvizplane}{RGB}{", "\\definecolor{rotvizbody}{RGB}{",
                           "\\csname rotvizcolors\\endcsname", "\\providecommand\\rotvizscale{1}", "\\begin{tikzpicture}",
                           "fill opacity=", "% plane\n", "% body\n", "% axis\n", "}{\\omega}\n", "}{d^{+}}\n", "}{v_{0}}\n"})
    EXPECT_NE(t.find(want), std::string::npos) << want;
  // Every colour used is defined before the picture.
  EXPECT_LT(t.rfind("\\definecolor"), t.find("\\begin{tikzpicture}"));
  EXPECT_EQ(t.find("\\definecolor", t.find("\\begin{tikzpicture}")), std::string::npos);
  // --format tikz overrides the extension; animate refuses TikZ frames and says why, writing nothing.
  ASSERT_EQ(run_rotviz({"render", "--width", "64", "--height", "36", "-q", "--format", "tikz", "-o", (dir_ / "x.tex").string()})
                .exit_code, 0);
  EXPECT_NE(slurp(dir_ / "x.tex").find("\\begin{tikzpicture}"), std::string::npos);
  const auto a = run_rotviz({"animate", "--frames-count", "2", "--format", "tikz", "-o", (dir_ / "frames").string()});
  EXPECT_EQ(a.exit_code, 2) << a.err;
  EXPECT_NE(a.err.find("\\animategraphics"), std::string::npos) << a.err;
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
}

// The TikZ panel is the PNG's (render/figure/panel_columns): at the gallery's 480×270 the compact
// form (A, φ, ω), at 1280×720 every row; --no-overlay leaves it out.
TEST_F(VectorCli, TikzPanelFollowsThePanelLayout) {
  const std::string scene = (fs::path(ROTVIZ_SCENES_DIR) / "reference.toml").string();
  auto tikz = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {"render", scene, "-q", "-o", (dir_ / "p.tikz").string()});
    EXPECT_EQ(run_rotviz(args).exit_code, 0);
    const std::string t = slurp(dir_ / "p.tikz");
    const std::size_t at = t.find("% panel\n");
    return at == std::string::npos ? std::string() : t.substr(at);
  };
  const std::string small = tikz({"--width", "480", "--height", "270"}), large = tikz({});
  for (const std::string& p : {small, large})
    for (const char* row : {"\\node{A =}", "\\node{$\\varphi$}", "\\node{$\\omega$}"}) EXPECT_NE(p.find(row), std::string::npos) << row << p;
  EXPECT_EQ(small.find("det"), std::string::npos) << "compact form: " << small;
  EXPECT_EQ(small.find("rad"), std::string::npos) << "compact form: the value up to its first number: " << small;
  EXPECT_NE(large.find("\\node{det A}"), std::string::npos) << large;
  EXPECT_NE(large.find("rad"), std::string::npos) << large;
  EXPECT_TRUE(tikz({"--no-overlay"}).empty());
}

// ---- bad input -----------------------------------------------------------------------------------

TEST_F(VectorCli, UnknownExtensionIsAUsageErrorAndWritesNothing) {
  for (const char* name : {"fig.jpg", "fig", "fig.pdf.bak"}) {
    const auto r = run_rotviz({"render", "--width", "64", "--height", "36", "-o", (dir_ / name).string()});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find((dir_ / name).string()), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  const auto bad_format = run_rotviz({"render", "--format", "tiff", "-o", (dir_ / "x.pdf").string()});
  EXPECT_EQ(bad_format.exit_code, 2) << bad_format.err;
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VectorCli, OutputNamingAFolderIsAUsageError) {
  fs::create_directories(dir_ / "sub.pdf");
  const auto r = run_rotviz({"render", "--width", "64", "--height", "36", "-o", (dir_ / "sub.pdf").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
}

TEST_F(VectorCli, UnwritableTargetIsAnEnvironmentFailureAndLeavesNoFile) {
  fs::path target = "/proc/rotviz.pdf";  // root writes anywhere but /proc
  if (::geteuid() != 0) {
    fs::create_directories(dir_ / "ro");
    fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    target = dir_ / "ro" / "x.pdf";
  }
  for (const char* ext : {".pdf", ".svg", ".eps"}) {
    fs::path t = target;
    t.replace_extension(ext);
    const auto r = run_rotviz({"render", "--width", "64", "--height", "36", "-o", t.string()});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write " + t.string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(t));
  }
  if (::geteuid() != 0) {
    EXPECT_TRUE(fs::is_empty(dir_ / "ro"));
    fs::permissions(dir_ / "ro", fs::perms::owner_all);
  }
}

}  // namespace
}  // namespace rotviz::test

namespace rotviz::test {
namespace {

TEST_F(VectorCli, AnimateWritesVectorFramesAndAMultiPagePdf) {
  require("pdfinfo", "poppler-utils");
  const fs::path frames = dir_ / "frames", video = dir_ / "anim.pdf";
  // 640×360: the smallest 16:9 size whose frames keep their panel (at 320×180 it does not fit
  // beside the figure with 11 px text and is left out).
  const auto r = run_rotviz({"animate", "--width", "640", "--height", "360", "--frames-count", "5", "--format", "svg",
                             "-o", frames.string(), "--video", video.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 0; k < 5; ++k) {
    const fs::path f = frames / ("frame_000" + std::to_string(k) + ".svg");
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(slurp(f).substr(0, 5), "<?xml");
  }
  EXPECT_FALSE(fs::exists(frames / "frame_0000.png"));
  EXPECT_NE(slurp(frames / "manifest.json").find("\"frame_0004.svg\""), std::string::npos);
  const std::string info = sh("pdfinfo " + q(video)).out;
  EXPECT_NE(info.find("Pages:           5\n"), std::string::npos) << info;
  EXPECT_EQ(sh("qpdf --check " + q(video) + " >/dev/null").status, 0);
  // The pages differ: the body turns from I to A.
  ASSERT_EQ(sh("pdftoppm -png -f 1 -l 1 -singlefile " + q(video) + " " + q(dir_ / "p1")).status, 0);
  ASSERT_EQ(sh("pdftoppm -png -f 5 -l 5 -singlefile " + q(video) + " " + q(dir_ / "p5")).status, 0);
  const auto c = render::image::compare_images(render::image::load_png(dir_ / "p1.png"), render::image::load_png(dir_ / "p5.png"), {64, 0.0});
  EXPECT_GT(c.share, 0.02) << "first and last page alike";
  // Each page has its frame's panel: "frame k/4" and t = k/4 as the panel prints them.
  const std::string page3 = sh("pdftotext -f 3 -l 3 " + q(video) + " -").out;
  EXPECT_NE(page3.find("frame 2/4"), std::string::npos) << page3;
  EXPECT_NE(page3.find("0.500"), std::string::npos) << page3;
  EXPECT_EQ(page3.find("frame 1/4"), std::string::npos) << page3;
  EXPECT_NE(slurp(frames / "frame_0004.svg").find(">4/4</text>"), std::string::npos) << "frame 4's panel in its SVG";

  const auto pdf_frames = run_rotviz({"animate", "--width", "320", "--height", "180", "--frames-count", "2", "--format",
                                      "pdf", "-o", (dir_ / "pf").string(), "-q"});
  ASSERT_EQ(pdf_frames.exit_code, 0) << pdf_frames.err;
  EXPECT_EQ(slurp(dir_ / "pf" / "frame_0001.pdf").substr(0, 5), "%PDF-");
  EXPECT_EQ(run_rotviz({"animate", "--frames-count", "2", "--format", "eps", "-o", (dir_ / "e").string()}).exit_code, 2);
  EXPECT_EQ(run_rotviz({"animate", "--frames-count", "2", "-o", (dir_ / "v").string(), "--video", (dir_ / "v.svg").string()})
                .exit_code, 2);
}

}  // namespace
}  // namespace rotviz::test
