// SPDX-License-Identifier: MIT
// The LaTeX companion writer (latex.hpp).
#include "rotviz/render/vector/latex.hpp"

#include <cstdio>
#include <utility>

namespace rotviz::render::vector {
namespace {

/// UTF-8 decoding of one code point at s[i] (advances i); U+FFFD for a bad byte.
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const int len = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
  if (len == 0 || i + static_cast<std::size_t>(len) > s.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t c = len == 1 ? b : b & (0x7F >> len);
  for (int k = 1; k < len; ++k) c = (c << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
  i += static_cast<std::size_t>(len);
  return c;
}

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
  const DrawList& list = doc.pages.at(0);
  const double w_bp = list.width * doc.output_px_per_px * kPtPerOutputPx;
  char buf[256];
  std::string s;
  s += "%% " + doc.info.title + " — written by " + doc.info.creator + " (rotviz render --latex).\n";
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
