// SPDX-License-Identifier: MIT
// The LaTeX companion writer (latex.hpp).
#include "rotviz/render/vector/latex.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "rotviz/text/utf8.hpp"

namespace rotviz::render::vector {
namespace {

using rotviz::text::next_code_point;

const char* greek(char32_t c) {
  static const std::pair<char32_t, const char*> table[] = {
      {U'α', "\\alpha"}, {U'β', "\\beta"},   {U'γ', "\\gamma"}, {U'δ', "\\delta"}, {U'ε', "\\varepsilon"},
      {U'θ', "\\theta"}, {U'λ', "\\lambda"}, {U'μ', "\\mu"},    {U'π', "\\pi"},    {U'ρ', "\\rho"},
      {U'σ', "\\sigma"}, {U'τ', "\\tau"},    {U'φ', "\\varphi"}, {U'ψ', "\\psi"},  {U'ω', "\\omega"},
      {U'Ω', "\\Omega"}, {U'Φ', "\\Phi"},    {U'Δ', "\\Delta"}};
  for (const auto& [k, v] : table)
    if (k == c) return v;
  return nullptr;
}

}  // namespace

std::string latex_math(std::string_view label) {
  std::string out, sub, sup;
  // Several ASCII letters make a name (a compared path's), set upright.
  std::size_t letters = 0;
  for (char c : label) letters += (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
  const bool plain_word = letters > 1;
  auto flush_scripts = [&] {
    if (!sub.empty()) out += "_{" + sub + "}";
    if (!sup.empty()) out += "^{" + sup + "}";
    sub.clear();
    sup.clear();
  };
  for (std::size_t i = 0; i < label.size();) {
    const char32_t c = next_code_point(label, i);
    if (c >= U'₀' && c <= U'₉') { sub += static_cast<char>('0' + (c - U'₀')); continue; }
    if (c == U'⁺') { sup += '+'; continue; }
    if (c == U'⁻') { sup += '-'; continue; }
    if (c == U'*') { sup += '*'; continue; }
    flush_scripts();
    if (const char* g = greek(c)) { out += g; out += ' '; continue; }
    if (c < 0x80) {
      const char a = static_cast<char>(c);
      if (std::string_view("#$%&_{}").find(a) != std::string_view::npos) { out += '\\'; out += a; }
      else if (a == '\\') out += "\\backslash ";
      else if (a == '^' || a == '~') out += "\\string" + std::string(1, a);
      else out += a;
      continue;
    }
    out += "?";  // a character TeX's default fonts have no name for
  }
  flush_scripts();
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return plain_word ? "\\mathrm{" + out + "}" : out;
}

bool is_tex_safe_file_name(std::string_view name) {
  if (name.empty() || name.front() == '-' || name.front() == '.') return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
                    c == '_' || c == '+';
    if (!ok) return false;
  }
  return true;
}

std::string tex_comment(std::string_view text) {
  std::string out = rotviz::text::printable(text);  // no line break can end the comment
  return out;
}

std::string latex_text(std::string_view text) {
  static const std::pair<char32_t, const char*> symbols[] = {
      {U'−', "-"},        {U'±', "\\pm"},     {U'×', "\\times"}, {U'·', "\\cdot"}, {U'°', "^\\circ"},
      {U'‖', "\\|"},     {U'⊥', "\\perp"},   {U'∞', "\\infty"}, {U'≈', "\\approx"}, {U'→', "\\to"},
      {U'ᵀ', "^{T}"},     {U'⁺', "^{+}"},      {U'⁻', "^{-}"},     {U'¹', "^{1}"},     {U'²', "^{2}"},
      {U'ⱼ', "_{j}"},     {U'∠', "\\angle"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const char32_t c = next_code_point(text, i);
    if (c >= U'₀' && c <= U'₉') {
      out += "$_{" + std::string(1, static_cast<char>('0' + (c - U'₀'))) + "}$";
      continue;
    }
    if (const char* g = greek(c)) {
      out += "$" + std::string(g) + "$";
      continue;
    }
    const char* sym = nullptr;
    for (const auto& [k, v] : symbols)
      if (k == c) sym = v;
    if (sym) {
      out += "$" + std::string(sym) + "$";
      continue;
    }
    if (c < 0x80) {
      const char a = static_cast<char>(c);
      if (std::string_view("#$%&_{}").find(a) != std::string_view::npos) out += std::string("\\") + a;
      else if (a == '\\') out += "$\\backslash$";
      else if (a == '^' || a == '~') out += "\\string" + std::string(1, a);
      else if (a == '|') out += "$|$";
      else if (a == '<' || a == '>') out += "$" + std::string(1, a) + "$";
      else out += a;
      continue;
    }
    out += "?";
  }
  return out;
}

std::string write_latex(const VectorDocument& doc, std::string_view pdf_name) {
  if (!is_tex_safe_file_name(pdf_name)) {
    throw std::invalid_argument("the PDF's name \"" + rotviz::text::printable(pdf_name) +
                                "\" cannot be given to \\includegraphics: TeX reads some of its characters as commands");
  }
  const DrawList& list = doc.pages.at(0);
  const double w_bp = list.width * doc.output_px_per_px * kPtPerOutputPx;
  char buf[256];
  std::string s;
  s += "%% " + tex_comment(doc.info.title) + " — written by " + tex_comment(doc.info.creator) + " (rotviz render --latex).\n";
  s += "%% Use: \\input{this file} where graphicx and xcolor are loaded; \\def\\rotvizwidth{0.8\\linewidth}\n";
  s += "%% before it scales the figure (the labels keep the document's font size).\n";
  s += "\\begingroup\n";
  std::snprintf(buf, sizeof buf, "\\providecommand\\rotvizwidth{%.2fbp}\n", w_bp);
  s += buf;
  s += "\\setlength{\\unitlength}{\\rotvizwidth}\n";
  const double aspect = static_cast<double>(list.height) / list.width;
  std::snprintf(buf, sizeof buf, "\\begin{picture}(1,%.5f)\n", aspect);
  s += buf;
  s += "\\put(0,0){\\includegraphics[width=\\unitlength]{" + std::string(pdf_name) + "}}\n";
  for (const Label& t : list.labels) {
    // At the centre of the box the PNG's layout gave the label: it stays clear of what the
    // layout kept it clear of, whatever the document's font size.
    const double cx = 0.5 * (t.box_min.x + t.box_max.x) / list.width;
    const double cy = (list.height - 0.5 * (t.box_min.y + t.box_max.y)) / list.width;
    std::snprintf(buf, sizeof buf, "\\put(%.5f,%.5f){\\makebox(0,0){\\textcolor[rgb]{%.3f,%.3f,%.3f}{$", cx, cy,
                  t.color.r, t.color.g, t.color.b);
    s += buf;
    s += latex_math(t.text) + "$}}}\n";
  }
  s += "\\end{picture}\n\\endgroup\n";
  return s;
}

}  // namespace rotviz::render::vector
