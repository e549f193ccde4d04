// SPDX-License-Identifier: MIT
// The TikZ writer (tikz_writer.hpp).
#include "rotviz/render/vector/tikz_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "rotviz/render/vector/fill_outline.hpp"
#include "rotviz/render/vector/latex.hpp"

namespace rotviz::render::vector {
namespace {

using Rgb = std::array<int, 3>;

Rgb rgb8(glm::vec4 c) {
  auto b = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  return {b(c.r), b(c.g), b(c.b)};
}

/// A number as short as 0.1 px allows: "12.3", "12", "-0.5".
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  if (s == "-0") s = "0";
  return s;
}

/// An element's name as a colour name: "d_plus" → "dplus" (TeX names stay letters).
std::string letters(Element e) {
  std::string s;
  for (char c : element_name(e))
    if (c != '_') s += c;
  return s;
}

/// The colours of the picture by name. Each element's brightest colour is rotviz<element>;
/// its other colours that are that one darkened (a lit face's shades) are `name!p!black`, so
/// that redefining the one name restyles them all; the rest get names of their own.
class Colors {
 public:
  void use(const std::string& name, Rgb c) {
    auto& list = used_[name];
    if (std::find(list.begin(), list.end(), c) == list.end()) list.push_back(c);
  }

  /// The \definecolor lines, and the expression of every colour used.
  std::string definitions() {
    std::string s;
    for (auto& [name, list] : used_) {
      const Rgb base = *std::max_element(list.begin(), list.end(), [](const Rgb& a, const Rgb& b) {
        return a[0] + a[1] + a[2] < b[0] + b[1] + b[2];
      });
      s += define(name, base);
      int extra = 1;
      for (const Rgb& c : list) {
        if (c == base) {
          expr_[{name, c}] = name;
          continue;
        }
        // c = k · base (within rounding): base!100k!black.
        const int i = base[0] >= base[1] && base[0] >= base[2] ? 0 : base[1] >= base[2] ? 1 : 2;
        const double k = base[i] > 0 ? static_cast<double>(c[i]) / base[i] : 0.0;
        bool darker = k > 0.0 && k < 1.0;
        for (int j = 0; j < 3 && darker; ++j) darker = std::abs(k * base[j] - c[j]) <= 1.0;
        if (darker) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "%s!%.1f!black", name.c_str(), 100.0 * k);
          expr_[{name, c}] = buf;
        } else {
          const std::string own = name + roman(++extra);
          s += define(own, c);
          expr_[{name, c}] = own;
        }
      }
    }
    return s;
  }

  const std::string& operator()(const std::string& name, Rgb c) const { return expr_.at({name, c}); }

 private:
  static std::string define(const std::string& name, Rgb c) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "\\definecolor{%s}{RGB}{%d,%d,%d}%%\n", name.c_str(), c[0], c[1], c[2]);
    return buf;
  }
  static std::string roman(int n) {  // TeX-friendly suffixes: rotvizbodyii, rotvizbodyiii, …
    static const char* r[] = {"", "i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x"};
    return n <= 10 ? r[n] : "x" + roman(n - 10);
  }
  std::map<std::string, std::vector<Rgb>> used_;  // by name, colours in order of first use
  std::map<std::pair<std::string, Rgb>, std::string> expr_;
};

std::string color_name(Element e) { return "rotviz" + letters(e); }
std::string label_name(Element e) { return "rotviz" + letters(e) + "label"; }
const std::string kBackground = "rotvizbackground";

std::string opacity(const char* key, float a) {
  if (a >= 1.0f) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, ",%s=%.3g", key, static_cast<double>(a));
  return buf;
}

/// A ring that is a circle (a dot: a regular polygon of ≥ 24 corners about its centroid).
bool as_circle(const std::vector<glm::dvec2>& ring, glm::dvec2& centre, double& radius) {
  if (ring.size() < 24) return false;
  centre = glm::dvec2(0);
  for (const glm::dvec2& p : ring) centre += p;
  centre /= static_cast<double>(ring.size());
  radius = glm::length(ring[0] - centre);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (std::abs(glm::length(ring[i] - centre) - radius) > 0.02 * radius) return false;
    if (std::abs(glm::length(ring[(i + 1) % ring.size()] - ring[i]) - 2.0 * radius * std::sin(M_PI / ring.size())) > 0.05 * radius)
      return false;  // evenly spaced: not a rounded polygon
  }
  return radius > 0;
}

/// Writes the picture's body: items in painting order, consecutive line pieces of one pen that
/// meet joined into one path.
class Body {
 public:
  Body(double scale, double height, const Colors& colors) : s_(scale), h_(height), colors_(colors) {}

  std::string pt(glm::dvec2 p) const {  // appended piece by piece: GCC 12 warns (-Wrestrict) on "(" + …
    std::string s(1, '(');
    s += num(p.x * s_);
    s += ',';
    s += num(h_ - p.y * s_);
    s += ')';
    return s;
  }
  std::string width(double px) const { return num(px * s_) + "\\rotvizpx"; }

  void items(const std::vector<DrawItem>& list, std::string& out) {
    for (std::size_t i = 0; i < list.size();) {
      const Element e = std::visit([](const auto& x) { return x.element; }, list[i]);
      if (named_.insert(e).second) out += "% " + std::string(element_name(e)) + "\n";  // at its first item
      if (const Fill* f = std::get_if<Fill>(&list[i])) {
        fill(*f, out);
        ++i;
        continue;
      }
      std::size_t j = i + 1;  // a run of pieces of one pen, each starting where the last ended
      const Line& a = std::get<Line>(list[i]);
      while (j < list.size()) {
        const Line* b = std::get_if<Line>(&list[j]);
        const Line& prev = std::get<Line>(list[j - 1]);
        if (!b || b->color != a.color || b->width_px != a.width_px || b->element != a.element || b->a != prev.b) break;
        ++j;
      }
      line(list, i, j, out);
      i = j;
    }
  }

 private:
  void fill(const Fill& f, std::string& out) const {
    const std::string c = colors_(color_name(f.element), rgb8(f.color));
    out += f.seam_px > 0.0f ? "\\filldraw[" + c + ",line width=" + width(f.seam_px) : "\\fill[" + c;
    out += opacity("fill opacity", f.color.a) + "]";
    for (const auto& ring : f.rings) {
      glm::dvec2 c;
      double r;
      if (as_circle(ring, c, r)) {
        out += pt(c) + "circle[radius=" + num(r * s_) + "]";
        continue;
      }
      for (const glm::dvec2& p : ring) {
        out += pt(p);
        out += "--";
      }
      out += "cycle";
    }
    out += ";\n";
  }

  void line(const std::vector<DrawItem>& list, std::size_t i, std::size_t j, std::string& out) const {
    const Line& first = std::get<Line>(list[i]);
    const Line& last = std::get<Line>(list[j - 1]);
    const std::string c = colors_(color_name(first.element), rgb8(first.color));
    const bool round = first.round_a && last.round_b;
    out += "\\draw[" + c + ",line width=" + width(first.width_px) + (round ? "" : ",line cap=butt") +
           opacity("draw opacity", first.color.a) + "]" + pt(first.a);
    for (std::size_t k = i; k < j; ++k) out += "--" + pt(std::get<Line>(list[k]).b);
    out += ";\n";
    if (!round && (first.round_a || last.round_b))  // one round end: a disc there, as the PDF's
      out += "\\fill[" + c + opacity("fill opacity", first.color.a) + "]" + pt(first.round_a ? first.a : last.b) +
             "circle[radius=" + width(0.5 * first.width_px) + "];\n";
  }

  double s_, h_;
  const Colors& colors_;
  std::set<Element> named_;
};

/// The panel's rows as the rows of a TikZ matrix (ampersand replacement \&: a matrix's own
/// numbers are an array inside its cell): a name, then its value; the eigenvalue circle, the
/// gaps and rules of the PNG's panel are left to the matrix's spacing.
void panel_rows(const std::vector<PanelRow>& rows, std::string& out) {
  auto text = [](const std::vector<Span>& spans) {
    std::string s;
    for (const Span& sp : spans) {
      if (sp.spaced && !s.empty()) s += "\\ ";
      const std::string t = latex_text(sp.text);
      s += sp.style == SpanStyle::superscript ? "\\textsuperscript{" + t + "}" : t;
    }
    return s;
  };
  auto number = [](std::string n) {  // in the array's math: U+2212 as '-'
    for (std::size_t p; (p = n.find("\u2212")) != std::string::npos;) n.replace(p, 3, "-");
    return n;
  };
  for (const PanelRow& row : rows) {
    switch (row.kind) {
      case PanelRow::Kind::field:
        out += "\\node{" + text(row.lead) + "};";
        if (!row.value.empty()) out += "\\&\\node{" + text(row.value) + "};";
        out += "\\\\\n";
        break;
      case PanelRow::Kind::matrix: {
        out += "\\node{" + text(row.lead) + " =};\\&\\node{$\\left[\\begin{array}{@{}rrr@{}}";
        for (std::size_t k = 0; k < 3; ++k) {
          std::istringstream cells(number(row.matrix[k]));
          std::string cell;
          for (int c = 0; cells >> cell; ++c) out += (c ? "&" : "") + cell;
          out += k < 2 ? "\\\\" : "";
        }
        out += "\\end{array}\\right]$";
        if (!row.note.empty()) out += " " + latex_text(row.note);
        out += "};\\\\\n";
        break;
      }
      case PanelRow::Kind::timeline:
        if (row.timeline && !row.timeline->caption.empty()) out += "\\node{" + latex_text(row.timeline->caption) + "};\\\\\n";
        break;
      case PanelRow::Kind::group: panel_rows(row.group, out); break;
      case PanelRow::Kind::gap:
      case PanelRow::Kind::separator: break;
    }
  }
}

}  // namespace

std::string write_tikz(const VectorDocument& doc, std::size_t page) {
  const DrawList& list = doc.pages.at(page);
  const double s = doc.output_px_per_px, W = list.width * s, H = list.height * s;

  Colors colors;
  if (!list.transparent_background) colors.use(kBackground, rgb8(glm::vec4(list.background, 1)));
  for (const DrawItem& item : list.items)
    std::visit([&](const auto& x) { colors.use(color_name(x.element), rgb8(x.color)); }, item);
  for (const Label& t : list.labels) {
    colors.use(label_name(t.element), rgb8(t.color));
    colors.use(kBackground, rgb8(t.halo_color));
    for (const TextStroke& k : t.strokes)
      if (k.color) colors.use("rotvizleader", rgb8(*k.color));  // a leader's neutral grey
  }
  // The panel: its box's fill and border, its text's colour.
  const Fill* panel_box = list.panel && !list.panel_items.empty() ? std::get_if<Fill>(&list.panel_items[0]) : nullptr;
  const Line* panel_border = list.panel_items.size() > 1 ? std::get_if<Line>(&list.panel_items[1]) : nullptr;
  if (panel_box && !panel_box->rings.empty() && panel_border && list.panel_layout) {
    colors.use("rotvizpanel", rgb8(panel_box->color));
    colors.use("rotvizpanelborder", rgb8(panel_border->color));
    colors.use("rotvizpaneltext", rgb8(list.panel_layout->colors.text));
  } else {
    panel_box = nullptr;
  }

  std::string title = doc.info.title;  // a comment line: no line breaks
  std::replace(title.begin(), title.end(), '\n', ' ');
  std::replace(title.begin(), title.end(), '\r', ' ');
  std::string out;
  out += "% " + title + "\n% Written by " + doc.info.creator +
         " (rotviz render -o FILE.tikz). \\input it where TikZ is loaded; \\def\\rotvizscale{0.4}\n"
         "% before it scales the drawing (1: 0.75 bp per pixel), \\def\\rotvizcolors{\\definecolor{...}...}\n"
         "% restyles it. Coordinates: pixels from the bottom left. The labels are in the document's font.\n";
  // Up to the picture every line ends in %: the file may be \input in horizontal mode (a
  // centred figure), where a line's end is a space.
  out += "\\begingroup%\n" + colors.definitions();
  out += "\\csname rotvizcolors\\endcsname%\n"
         "\\providecommand\\rotvizscale{1}%\n"
         "\\ifdefined\\rotvizpx\\else\\newdimen\\rotvizpx\\fi\n"
         "\\rotvizpx=\\rotvizscale\\dimexpr0.75bp\\relax\n";
  if (!list.labels.empty())
    out += "% \\rotvizlabel{ink}{at}{math}: the math on a halo of the background colour\n"
           "\\def\\rotvizlabel#1#2#3{\\foreach\\a in{0,22.5,...,359}\\node[" + kBackground +
           ",shift={(\\a:1.4pt)}]at#2{$#3$};\\node[#1]at#2{$#3$};}%\n";
  out += "\\begin{tikzpicture}[x=\\rotvizpx,y=\\rotvizpx,line cap=round,line join=round]\n";
  out += "\\useasboundingbox(0,0)rectangle(" + num(W) + "," + num(H) + ");\n";
  if (!list.transparent_background)
    out += "\\fill[" + colors(kBackground, rgb8(glm::vec4(list.background, 1))) + "](0,0)rectangle(" + num(W) + "," +
           num(H) + ");\n";
  std::string body;
  Body writer(s, H, colors);
  writer.items(list.items, body);
  out += body;
  for (const Label& t : list.labels) {
    out += "% label " + t.text + "\n";
    const std::string ink = colors(label_name(t.element), rgb8(t.color));
    const std::string halo = colors(kBackground, rgb8(t.halo_color));
    for (const TextStroke& k : t.strokes) {
      if (!k.leader) continue;
      const double halo_px = k.halo_px < 0.0f ? t.halo_px : k.halo_px;
      const std::string path = writer.pt(k.a) + "--" + writer.pt(k.b);
      if (halo_px > 0.0)
        out += "\\draw[" + halo + ",line width=" + writer.width(k.width_px + 2.0 * halo_px) + "]" + path + ";\n";
      const std::string pen = k.color ? colors("rotvizleader", rgb8(*k.color)) : ink;
      out += "\\draw[" + pen + ",line width=" + writer.width(k.width_px) + "]" + path + ";\n";
    }
    const bool arrow = std::any_of(t.strokes.begin(), t.strokes.end(), [](const TextStroke& k) { return !k.leader; });
    std::string math = latex_math(t.text);
    if (arrow && !math.empty() && std::isalpha(static_cast<unsigned char>(math[0])))  // v₀ drawn with →: \vec v_{0}
      math = "\\vec{" + math.substr(0, 1) + "}" + math.substr(1);
    const glm::dvec2 c = 0.5 * (glm::dvec2(t.box_min) + glm::dvec2(t.box_max));
    out += "\\rotvizlabel{" + ink + opacity("text opacity", t.color.a) + "}{" + writer.pt(c) + "}{" + math + "}\n";
  }
  if (panel_box) {
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec2& q : panel_box->rings[0]) lo = glm::min(lo, q), hi = glm::max(hi, q);
    const glm::dvec2 corner(list.panel_pivot.x > 0.5f ? hi.x : lo.x, list.panel_pivot.y > 0.5f ? hi.y : lo.y);
    const std::string anchor = std::string(list.panel_pivot.y > 0.5f ? "south" : "north") +
                               (list.panel_pivot.x > 0.5f ? " east" : " west");
    out += "% panel\n\\matrix[anchor=" + anchor + ",fill=" + colors("rotvizpanel", rgb8(panel_box->color)) +
           ",draw=" + colors("rotvizpanelborder", rgb8(panel_border->color)) +
           ",rounded corners=2pt,inner sep=4pt,column sep=0.5em,row sep=1pt,ampersand replacement=\\&,"
           "nodes={anchor=base west,inner sep=0pt,text=" + colors("rotvizpaneltext", rgb8(list.panel_layout->colors.text)) +
           ",font=\\small}]at" + writer.pt(corner) + "{\n";
    panel_rows(list.panel->rows, out);
    out += "};\n";
  }
  out += "\\end{tikzpicture}%\n\\endgroup\n";
  return out;
}

}  // namespace rotviz::render::vector
