// SPDX-License-Identifier: MIT
// `rotviz render --latex`: the companion fig.tex compiles with pdflatex, using only graphicx and
// xcolor, and sets the labels in the document's font; `-o fig.tikz` compiles with TikZ alone
// (issue 26). Its own executable, labelled latex: it needs TeX (texlive-latex-base,
// texlive-latex-recommended for xcolor, texlive-pictures for TikZ).
#include <gtest/gtest.h>

#include <fstream>

#include "run_binary.hpp"
#include "seam_pixels.hpp"
#include "shell_tools.hpp"
#include "test_folder.hpp"

namespace rotviz::test {
namespace {

using VectorLatex = TestFolder;

// The compile test: pdflatex with only graphicx and xcolor (Debian 12: texlive-latex-base has
// pdflatex and graphicx, texlive-latex-recommended xcolor). Labelled "latex" (CMakeLists.txt).
TEST_F(VectorLatex, CompanionCompilesWithPdflatex) {
  require_tool("pdflatex", "texlive-latex-base");
  const fs::path pdf = dir_ / "fig.pdf";
  ASSERT_EQ(run_rotviz({"render", (fs::path(ROTVIZ_SCENES_DIR) / "reference.toml").string(), "--latex", "-o",
                        pdf.string(), "-q"}).exit_code, 0);
  write("doc.tex",
        "\\documentclass{article}\n\\usepackage{graphicx}\n\\usepackage{xcolor}\n\\begin{document}\n"
        "\\begin{figure}\\centering\\def\\rotvizwidth{0.9\\linewidth}\\input{fig.tex}\\end{figure}\n\\end{document}\n");
  const Shell c = sh("cd " + q(dir_) + " && pdflatex -interaction=nonstopmode -halt-on-error doc.tex 2>&1");
  ASSERT_EQ(c.status, 0) << c.out;
  const std::string text = sh("pdftotext " + q(dir_ / "doc.pdf") + " -").out;
  // Computer Modern math (CMMI): omega and varphi extract as ω and φ, d^{+} as d and +.
  for (const char* label : {"ω", "φ", "d", "v"}) EXPECT_NE(text.find(label), std::string::npos) << label << ": " << text;
  EXPECT_NE(sh("pdffonts " + q(dir_ / "doc.pdf")).out.find("CMMI"), std::string::npos) << "labels not in the document's font";
}

}  // namespace
}  // namespace rotviz::test

namespace rotviz::test {
namespace {

// ---- issue 26: -o fig.tikz, a tikzpicture that pdflatex compiles with TikZ alone ---------------

class VectorTikz : public TestFolder, public ::testing::WithParamInterface<std::string> {};

/// The PPM (pdftoppm's) of `pdf`'s first page at `w` × `h`.
Rgb8 raster(const fs::path& pdf, const fs::path& prefix, int w, int h) {
  const Shell s = sh("pdftoppm -singlefile -scale-to-x " + std::to_string(w) + " -scale-to-y " + std::to_string(h) + " " +
                     q(pdf) + " " + q(prefix));
  return s.status == 0 ? read_ppm(prefix.string() + ".ppm") : Rgb8{};
}

/// The share of pixels of `scene`'s .tikz, compiled by pdflatex (the article class and tikz,
/// nothing else; the page as big as the picture), whose channel is off by > 64 from its PDF's,
/// both rasterised at the picture's size without the panel; -1 when it does not compile.
double tikz_off_pdf(const fs::path& dir, const std::string& scene, int w, int h) {
  for (const char* ext : {"pdf", "tikz"}) {
    const auto r = run_rotviz({"render", (fs::path(ROTVIZ_SCENES_DIR) / (scene + ".toml")).string(), "--width",
                               std::to_string(w), "--height", std::to_string(h), "--no-overlay", "-q", "-o",
                               (dir / (std::string("f.") + ext)).string()});
    if (r.exit_code != 0) return -1;
  }
  // The page is the picture: w × h px = 0.75 w × 0.75 h bp, the box shipped at the origin.
  std::ofstream(dir / "doc.tex") << "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n\\pdfpagewidth="
                                 << 0.75 * w << "bp \\pdfpageheight=" << 0.75 * h
                                 << "bp \\pdfhorigin=0pt \\pdfvorigin=0pt\n\\shipout\\hbox{\\input{f.tikz}}\n\\end{document}\n";
  const Shell c = sh("cd " + q(dir) + " && pdflatex -interaction=nonstopmode -halt-on-error doc.tex 2>&1");
  if (c.status != 0) return -1;
  const Rgb8 tex = raster(dir / "doc.pdf", dir / "tex", w, h), pdf = raster(dir / "f.pdf", dir / "pdf", w, h);
  if (tex.width != w || pdf.width != w) return -1;
  std::size_t off = 0;
  for (std::size_t i = 0; i < tex.rgb.size(); i += 3) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(tex.rgb[i + k] - pdf.rgb[i + k]));
    off += d > 64;
  }
  return static_cast<double>(off) / (static_cast<double>(w) * h);
}

// Every shipped scene: its .tikz compiles with pdflatex; rasterised, it matches the PDF within
// the tolerance of the PDF test (vector_cli_test.cpp: a channel off by > 64 in at most 0.5 % of
// the pixels; both without the panel, which the .tikz leaves out); the labels are text in
// Computer Modern.
TEST_P(VectorTikz, CompilesWithPdflatexAndMatchesThePdf) {
  require_tool("pdflatex", "texlive-latex-base");
  require_tool("pdftoppm", "poppler-utils");
  const fs::path scene = fs::path(ROTVIZ_SCENES_DIR) / (GetParam() + ".toml");
  const double share = tikz_off_pdf(dir_, GetParam(), 480, 270);
  ASSERT_GE(share, 0.0) << "did not compile or rasterise";
  std::printf("%s: %.3f %% of pixels over 64 levels from the PDF's\n", GetParam().c_str(), 100.0 * share);
  EXPECT_LE(share, 0.005) << GetParam();

  const std::string fonts = sh("pdffonts " + q(dir_ / "doc.pdf")).out;
  EXPECT_EQ(fonts.find("STIX"), std::string::npos) << fonts;

  // With the panel (1280 × 720: it fits), set as a TikZ matrix of its rows: it compiles too.
  ASSERT_EQ(run_rotviz({"render", scene.string(), "-q", "-o", (dir_ / "p.tikz").string()}).exit_code, 0);
  EXPECT_NE(slurp(dir_ / "p.tikz").find("% panel\n\\matrix["), std::string::npos) << "no panel matrix";
  write("panel.tex", "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n"
                     "\\begin{figure}\\centering\\def\\rotvizscale{0.35}\\input{p.tikz}\\end{figure}\n\\end{document}\n");
  const Shell p = sh("cd " + q(dir_) + " && pdflatex -interaction=nonstopmode -halt-on-error panel.tex 2>&1");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(sh("pdftotext " + q(dir_ / "panel.pdf") + " -").out.find("="), std::string::npos)
      << "the panel's rows are not text";  // every panel has an equation: "A =", "φ … = … rad", "B ="
  if (slurp(dir_ / "f.tikz").find("\\rotvizlabel{") != std::string::npos) {
    EXPECT_NE(fonts.find("CMMI"), std::string::npos) << "labels not in the document's font: " << fonts;
    EXPECT_FALSE(sh("pdftotext " + q(dir_ / "doc.pdf") + " -").out.empty()) << "labels not text";
  }
}

// From 1000 px up the .tikz's corners are whole pixels (tikz_writer.cpp): at 1280 × 720 the
// reference figure and the derivation, the scene with the most thin lines, still match their
// PDFs within the same tolerance (measured 0.29 % and 0.44 %; 0.06 % and 0.11 % in tenths).
TEST_F(VectorLatex, TikzInWholePixelsMatchesThePdf) {
  require_tool("pdflatex", "texlive-latex-base");
  require_tool("pdftoppm", "poppler-utils");
  for (const char* scene : {"reference", "derivation"}) {
    const double share = tikz_off_pdf(dir_, scene, 1280, 720);
    ASSERT_GE(share, 0.0) << scene << ": did not compile or rasterise";
    std::printf("%s at 1280x720: %.3f %% of pixels over 64 levels from the PDF's\n", scene, 100.0 * share);
    EXPECT_LE(share, 0.005) << scene;
  }
}

INSTANTIATE_TEST_SUITE_P(AssetScenes, VectorTikz,
                         ::testing::Values("reference", "cayley_rhombus", "derivation", "eigen_plane", "euler_axis",
                                           "euler_steps", "path_comparison", "rodrigues", "spherical_displacement"));

// The reference figure's labels: extractable as the math they are (ω, φ, d, v in CMMI).
TEST_F(VectorLatex, TikzLabelsAreTextInTheDocumentsFont) {
  require_tool("pdflatex", "texlive-latex-base");
  ASSERT_EQ(run_rotviz({"render", (fs::path(ROTVIZ_SCENES_DIR) / "reference.toml").string(), "-o",
                        (dir_ / "fig.tikz").string(), "-q"}).exit_code, 0);
  write("doc.tex",
        "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n"
        "\\begin{figure}\\centering\\def\\rotvizscale{0.35}\\input{fig.tikz}\\end{figure}\n\\end{document}\n");
  const Shell c = sh("cd " + q(dir_) + " && pdflatex -interaction=nonstopmode -halt-on-error doc.tex 2>&1");
  ASSERT_EQ(c.status, 0) << c.out;
  const std::string text = sh("pdftotext " + q(dir_ / "doc.pdf") + " -").out;
  for (const char* label : {"ω", "d", "v", "D"}) EXPECT_NE(text.find(label), std::string::npos) << label << ": " << text;
  const std::string fonts = sh("pdffonts " + q(dir_ / "doc.pdf")).out;
  EXPECT_NE(fonts.find("CMMI"), std::string::npos) << fonts;
  EXPECT_EQ(fonts.find("STIX"), std::string::npos) << fonts;
  // \rotvizscale scales the picture: 0.35 × 960 bp = 336 bp fits the article's 345 pt text width
  // (at 1 it is 960 bp wide, and TeX reports an overfull box).
  EXPECT_EQ(c.out.find("Overfull \\hbox"), std::string::npos) << c.out;
}

}  // namespace
}  // namespace rotviz::test
