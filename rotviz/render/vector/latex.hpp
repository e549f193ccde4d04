// SPDX-License-Identifier: MIT
#pragma once
/// The LaTeX companion of a figure written with --latex (as Inkscape's PDF+LaTeX export and
/// matplotlib's PGF backend do): fig.pdf holds the drawing without label text, fig.tex a
/// picture environment that includes it and sets every label at its anchor as LaTeX math, in the
/// document's own font. Needs only graphicx and xcolor:
///
///   \begin{figure} \centering \def\rotvizwidth{0.8\linewidth} \input{fig.tex} \end{figure}
///
/// (\rotvizwidth is optional; by default the figure keeps its own width in bp.)

#include <string>
#include <string_view>

#include "rotviz/render/vector/document.hpp"

namespace rotviz::render::vector {

/// A label as LaTeX math: "ω" → "\omega", "φ(t)" → "\varphi(t)", "v₀" → "v_{0}", "d⁺" → "d^{+}",
/// "v₀*" → "v_{0}^{*}"; other text becomes \mathrm{…} with TeX's special characters escaped.
std::string latex_math(std::string_view label);

/// True when `name` can be given to \includegraphics as it is: ASCII letters, digits, '.', '-',
/// '_' and '+' only (no TeX special, space, line break or non-ASCII byte), not starting with '-'
/// or '.'. A name with anything else is refused, not escaped: graphicx reads file names raw.
bool is_tex_safe_file_name(std::string_view name);

/// `text` for a TeX comment line: control characters (a line break would end the comment and
/// start live TeX) shown escaped, bad UTF-8 as U+FFFD.
std::string tex_comment(std::string_view text);

/// A line of the panel as LaTeX text: words as they are (TeX's special characters escaped), the
/// symbols as inline math ("φ" → "$\varphi$", "−" → "$-$", "‖" → "$\|$", "₀" → "$_{0}$"); "?"
/// for a character without a TeX name.
std::string latex_text(std::string_view text);

/// fig.tex for the first page of `doc`, including `pdf_name` (the PDF's file name, as
/// \includegraphics will find it: beside the .tex, or on \graphicspath). Throws
/// std::invalid_argument when `pdf_name` is not is_tex_safe_file_name().
std::string write_latex(const VectorDocument& doc, std::string_view pdf_name);

}  // namespace rotviz::render::vector
