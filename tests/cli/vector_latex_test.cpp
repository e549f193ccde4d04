// SPDX-License-Identifier: MIT
// `rotviz render --latex`: the companion fig.tex compiles with pdflatex, using only graphicx and
// xcolor, and sets the labels in the document's font. Its own executable, labelled latex: it
// needs TeX (texlive-latex-base, texlive-latex-recommended for xcolor).
#include <gtest/gtest.h>

#include "run_binary.hpp"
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
