// SPDX-License-Identifier: MIT
#pragma once
/// fig.tikz: the figure as a tikzpicture that pdflatex compiles with TikZ alone (Debian 12:
/// pgf, in texlive-pictures), for a LaTeX author to \input, restyle and annotate:
///
///   \begin{figure}\centering \def\rotvizscale{0.35} \input{fig.tikz} \end{figure}
///
/// - the DrawList as the PDF paints it: the same fills and strokes in the same BSP order, a
///   translucent face with `fill opacity`;
/// - the labels as TeX math (latex.hpp's latex_math) at the centres of their boxes, in the
///   document's font and size, each with the PNG's halo (the math set 16 times around it in the
///   background colour, as the contour package does) and its leader line;
/// - every colour named at the top, \definecolor{rotviz<element>}{RGB}{…} (a lit face's shades
///   as `rotvizbody!80!black`), then \rotvizcolors, which a document may define to restyle them;
/// - coordinates in the figure's output pixels, origin at the bottom left, 1 px =
///   0.75 bp × \rotvizscale (default 1); line widths scale with them, the labels do not;
/// - one comment per element, at its first item, and nothing else.
/// - the panel (when the figure has one) as a TikZ matrix of its rows in the document's font,
///   at the PNG's corner: names, values, the matrices as arrays; the eigenvalue circle, the
///   timeline bar and the rules are left out. Its text keeps the document's size, so at a small
///   \rotvizscale it covers more of the drawing: --no-overlay leaves it out.

#include <string>

#include "rotviz/render/vector/document.hpp"

namespace rotviz::render::vector {

/// The tikzpicture of page `page` of `doc`.
std::string write_tikz(const VectorDocument& doc, std::size_t page = 0);

}  // namespace rotviz::render::vector
