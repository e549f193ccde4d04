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

#include "rotviz/render/vector/curve_fit.hpp"
#include "rotviz/render/vector/latex.hpp"

namespace rotviz::render::vector {
namespace {

using Rgb = std::array<int, 3>;

Rgb rgb8(glm::vec4 c) {
  auto b = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  return {b(c.r), b(c.g), b(c.b)};
}

/// A number as short as 0.1 px allows: "12.3", "12", "-0.5"; with `whole`, to the pixel.
std::string num(double v, bool whole = false) {
  char buf[32];
  std::snprintf(buf, sizeof buf, whole ? "%.0f" : "%.1f", v);
  std::string s = buf;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  if (s == "-0") s = "0";
  return s;
}

/// An element's name as a colour name: "d_plus" → "dplus" (TeX names stay letters).
std::string letters(figure::Element e) {
  std::string s;
  for (char c : figure::element_name(e))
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

std::string color_name(figure::Element e) { return "rotviz" + letters(e); }
std::string label_name(figure::Element e) { return "rotviz" + letters(e) + "label"; }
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
  /// Corners in whole pixels from a picture of 1000 px up (a step ≤ 0.1 % of its longer side,
  /// as 0.1 px is below): a third fewer digits, rasterised as close to the PDF (the tests).
  Body(double scale, double width, double height, const Colors& colors)
      : s_(scale), h_(height), whole_(std::max(width, height) >= 1000.0), colors_(colors) {}

  /// A point; `fine`: in tenths always (a curve's points: with its ends and control points
  /// rounded to the pixel, the tangents at a smooth joint no longer line up, a kink seen at 3×).
  std::string pt(glm::dvec2 p, bool fine = false) const {  // appended piece by piece: GCC 12 warns (-Wrestrict) on "(" + …
    std::string s(1, '(');
    s += num(p.x * s_, whole_ && !fine);
    s += ',';
    s += num(h_ - p.y * s_, whole_ && !fine);
    s += ')';
    return s;
  }
  std::string width(double px) const { return num(px * s_) + "\\rotvizpx"; }

  void items(const std::vector<DrawItem>& list, std::string& out) {
    for (std::size_t i = 0; i < list.size();) {
      const figure::Element e = std::visit([](const auto& x) { return x.element; }, list[i]);
      const auto name = [&] {  // at its first item
        if (named_.insert(e).second) out += "% " + std::string(figure::element_name(e)) + "\n";
      };
      if (const Fill* f = std::get_if<Fill>(&list[i])) {
        if (const std::string text = fill(*f); !text.empty()) name(), out += text;
        ++i;
        continue;
      }
      name();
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
  /// A polyline (closed: without its closing step) with its smooth runs as curves, within
  /// 0.1 output px, the precision of the numbers (half a pixel where corners are whole).
  /// A straight step to a point written as the last one is left out; a ring of fewer than
  /// three distinct points as written is left out whole (false): both are below the numbers'
  /// precision.
  bool path(const std::vector<glm::dvec2>& pts, bool closed, std::string& out) const {
    const CurvePath c = fit_curves(pts, closed, (whole_ ? 0.5 : 0.1) / s_);
    auto curve_at = [&](std::size_t k) { return k < c.steps.size() && c.steps[k].curve; };
    const std::string start = pt(c.start, curve_at(0) || (closed && curve_at(c.steps.size() - 1)));
    std::string text = start, last = start;
    std::set<std::string> corners{start};
    bool curved = false;
    for (std::size_t k = 0; k < c.steps.size(); ++k) {
      const PathStep& st = c.steps[k];
      const std::string to = pt(st.to, st.curve || curve_at(k + 1) || (closed && k + 1 == c.steps.size() && curve_at(0)));
      if (closed && k + 1 == c.steps.size() && !st.curve) break;  // --cycle draws it
      if (st.curve) {
        text += "..controls";
        text += pt(st.c1, true);
        text += "and";
        text += pt(st.c2, true);
        text += "..";
        curved = true;
      } else if (to == last || (closed && to == start && k + 1 == c.steps.size())) {
        continue;
      } else {
        text += "--";
      }
      text += to;
      last = to;
      corners.insert(to);
    }
    if (closed && !curved && corners.size() < 3) return false;
    out += text;
    return true;
  }

  /// A fill, or nothing when none of its rings is left at the numbers' precision.
  std::string fill(const Fill& f) {
    std::string rings;
    for (const auto& ring : f.rings) {
      glm::dvec2 c;
      double r;
      if (as_circle(ring, c, r)) {
        rings += pt(c) + "circle[radius=" + num(r * s_) + "]";
        continue;
      }
      if (path(ring, true, rings)) rings += "--cycle";
    }
    if (rings.empty()) return rings;
    const std::string c = colors_(color_name(f.element), rgb8(f.color));
    const bool seam = f.seam_px > 0.0f;
    std::string out = seam ? "\\filldraw[" : "\\fill[";
    out += pen(f.element, c + (seam ? ",line width=" + width(f.seam_px) : "") + opacity("fill opacity", f.color.a));
    out += "]";
    out += rings;
    out += ";\n";
    return out;
  }

  void line(const std::vector<DrawItem>& list, std::size_t i, std::size_t j, std::string& out) {
    const Line& first = std::get<Line>(list[i]);
    const Line& last = std::get<Line>(list[j - 1]);
    const std::string c = colors_(color_name(first.element), rgb8(first.color));
    // A covered end (Line::covered_a) is drawn round or butt as the other end is.
    const bool round_a = first.round_a || (first.covered_a && (last.round_b || last.covered_b));
    const bool round_b = last.round_b || (last.covered_b && first.round_a);
    const bool round = round_a && round_b;
    const std::string p = pen(first.element, c + ",line width=" + width(first.width_px) + opacity("opacity", first.color.a));
    out += "\\draw[" + p + cap(round) + "]";
    std::vector<glm::dvec2> run{first.a};
    for (std::size_t k = i; k < j; ++k) run.push_back(std::get<Line>(list[k]).b);
    path(run, false, out);
    out += ";\n";
    if (!round && (round_a || round_b))  // one round end: a disc there, as the PDF's
      out += "\\fill[" + p + "]" + pt(round_a ? first.a : last.b) + "circle[radius=" + width(0.5 * first.width_px) + "];\n";
  }

  /// A pen (colour, width, opacity) as a numbered token in the text, which resolve_pens
  /// replaces once every pen's use count is known.
  std::string pen(figure::Element e, const std::string& options) {
    auto [it, fresh] = pen_index_.emplace(options, pens_.size());
    if (fresh) pens_.push_back({e, options, 0, {}});
    ++pens_[it->second].uses;
    return "\x01" + std::to_string(it->second) + "\x02";
  }

  struct Pen {
    figure::Element element;
    std::string options;
    int uses;
    std::string name;  ///< its style's name, when it has one
  };
  double s_, h_;
  bool whole_;
  const Colors& colors_;
  std::set<figure::Element> named_;
  std::vector<Pen> pens_;
  std::map<std::string, std::size_t> pen_index_;
  int rounds_ = 0, butts_ = 0;

 public:
  /// A line's cap as a token that resolve_caps replaces: the picture's default cap is the one
  /// most lines have, and only the others say theirs.
  std::string cap(bool round) {
    ++(round ? rounds_ : butts_);
    return round ? "\x03" "r" : "\x03" "b";  // (not "\x03b": b is a hex digit)
  }
  /// The picture's default cap (an option of the tikzpicture), `text` with its tokens replaced.
  std::string resolve_caps(std::string& text) const {
    const bool round = rounds_ > butts_;
    std::string out;
    out.reserve(text.size());
    for (std::size_t k = 0; k < text.size(); ++k) {
      if (text[k] != '\x03') {
        out += text[k];
        continue;
      }
      const bool r = text[++k] == 'r';
      if (r != round) out += r ? ",line cap=round" : ",line cap=butt";
    }
    text = std::move(out);
    return round ? ",line cap=round" : "";
  }

  /// The styles of the pens used more than once (`rotviz axis`, `rotviz body 2`, …): one
  /// \\tikzset, a line each, so a document can restyle them; `text` with every pen token
  /// replaced by its style or, for a pen used once, its options.
  std::string resolve_pens(std::string& text) {
    std::map<figure::Element, int> per_element;
    std::string styles;
    for (Pen& p : pens_) {
      if (p.uses < 2 || p.options.find(',') == std::string::npos) continue;  // a colour alone is its own name
      const int n = ++per_element[p.element];
      std::string name = "rotviz " + std::string(figure::element_name(p.element));
      std::replace(name.begin(), name.end(), '_', ' ');
      if (n > 1) name += " " + std::to_string(n);
      p.name = name;
      styles += (styles.empty() ? "\\tikzset{" : ",%\n") + name + "/.style={" + p.options + "}";
    }
    if (!styles.empty()) styles += "}%\n";
    std::string out;
    out.reserve(text.size());
    for (std::size_t k = 0; k < text.size(); ++k) {
      if (text[k] != '\x01') {
        out += text[k];
        continue;
      }
      const std::size_t end = text.find('\x02', k);
      const Pen& p = pens_[std::stoul(text.substr(k + 1, end - k - 1))];
      out += p.name.empty() ? p.options : p.name;
      k = end;
    }
    text = std::move(out);
    return styles;
  }
};

/// A panel row as the cells of a TikZ matrix row, its name and its value (a group: one row per
/// member; a timeline: its caption; a gap or rule: none). Text in the document's font, numbers
/// and symbols as math; a matrix's entries an array inside its cell.
void panel_cells(const figure::PanelRow& row, std::vector<std::pair<std::string, std::string>>& out) {
  auto text = [](const std::vector<figure::Span>& spans) {
    std::string s;
    for (const figure::Span& sp : spans) {
      if (sp.spaced && !s.empty()) s += "\\ ";
      const std::string t = latex_text(sp.text);
      if (sp.style == figure::SpanStyle::superscript) s += "\\textsuperscript{";
      s += t;
      if (sp.style == figure::SpanStyle::superscript) s += "}";
    }
    return s;
  };
  switch (row.kind) {
    case figure::PanelRow::Kind::field: out.emplace_back(text(row.lead), text(row.value)); break;
    case figure::PanelRow::Kind::matrix: {
      std::string m = "$\\left[\\begin{array}{@{}r@{\\hspace{0.6em}}r@{\\hspace{0.6em}}r@{}}";
      for (std::size_t k = 0; k < 3; ++k) {
        std::string line = row.matrix[k];  // in the array's math: U+2212 as '-'
        for (std::size_t p; (p = line.find("\u2212")) != std::string::npos;) line.replace(p, 3, 1, '-');
        std::istringstream cells(line);
        std::string cell;
        for (int c = 0; cells >> cell; ++c) {
          if (c) m += '&';
          m += cell;
        }
        if (k < 2) m += "\\\\";
      }
      m += "\\end{array}\\right]$";
      if (!row.note.empty()) m += " " + latex_text(row.note);
      out.emplace_back(text(row.lead) + " =", m);
      break;
    }
    case figure::PanelRow::Kind::timeline:
      if (row.timeline && !row.timeline->caption.empty()) out.emplace_back(latex_text(row.timeline->caption), "");
      break;
    case figure::PanelRow::Kind::group:
      for (const figure::PanelRow& g : row.group) panel_cells(g, out);
      break;
    case figure::PanelRow::Kind::gap:
    case figure::PanelRow::Kind::separator: break;
  }
}

/// The panel as the PNG draws it (panel_columns: the same columns and compact form), as one
/// TikZ matrix: a name and a value column per panel column, a wider gap between its blocks.
void panel_matrix(const std::vector<std::vector<std::vector<figure::PanelRow>>>& columns, std::string& out) {
  std::vector<std::vector<std::pair<std::string, std::string>>> cells(columns.size());  // per column, its rows
  std::vector<std::vector<bool>> block_end(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (const auto& block : columns[c]) {
      for (const figure::PanelRow& r : block) panel_cells(r, cells[c]);
      block_end[c].resize(cells[c].size(), false);
      if (!block_end[c].empty()) block_end[c].back() = true;
    }
  std::size_t rows = 0;
  for (const auto& col : cells) rows = std::max(rows, col.size());
  for (std::size_t r = 0; r < rows; ++r) {
    bool gap = false;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c) out += "\\&";
      if (r < cells[c].size()) {
        const auto& [name, value] = cells[c][r];
        if (!name.empty()) out += "\\node{" + name + "};";
        out += "\\&";
        if (!value.empty()) out += "\\node{" + value + "};";
        gap = gap || (block_end[c][r] && r + 1 < cells[c].size());
      } else {
        out += "\\&";
      }
    }
    out += gap ? "\\\\[0.4em]\n" : "\\\\\n";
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
    // The halo's colour where it is drawn: under a leader, and \\rotvizlabel's (the background's).
    const bool leader = std::any_of(t.strokes.begin(), t.strokes.end(), [](const TextStroke& k) { return k.leader; });
    if (leader || (list.transparent_background && &t == &list.labels.front())) colors.use(kBackground, rgb8(t.halo_color));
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
  out += "% " + title + ", by " + doc.info.creator + ": \\input it where TikZ is loaded. \\def\\rotvizscale{0.4} scales it\n"
         "% (1: 0.75 bp a pixel), \\def\\rotvizcolors{\\definecolor{...}...} restyles it. Coordinates: pixels from the bottom left.\n";
  // Up to the picture every line ends in %: the file may be \input in horizontal mode (a
  // centred figure), where a line's end is a space.
  out += "\\begingroup%\n" + colors.definitions();
  out += "\\csname rotvizcolors\\endcsname%\n"
         "\\providecommand\\rotvizscale{1}%\n"
         "\\ifdefined\\rotvizpx\\else\\newdimen\\rotvizpx\\fi\n"
         "\\rotvizpx=\\rotvizscale\\dimexpr0.75bp\\relax\n";
  if (!list.labels.empty())
    out += "% \\rotvizlabel{ink}{at}{math}: the math on a halo\n"
           "\\def\\rotvizlabel#1#2#3{\\foreach\\a in{0,22.5,...,359}\\node[" + kBackground +
           ",shift={(\\a:1.4pt)}]at#2{$#3$};\\node[#1]at#2{$#3$};}%\n";
  std::string body;
  Body writer(s, W, H, colors);
  writer.items(list.items, body);
  out += writer.resolve_pens(body);
  std::string picture = list.transparent_background
                            ? "\\useasboundingbox"
                            : "\\path[use as bounding box,fill=" + colors(kBackground, rgb8(glm::vec4(list.background, 1))) + "]";
  picture += "(0,0)rectangle(" + num(W) + "," + num(H) + ");\n";
  picture += body;
  if (panel_box) {  // before the labels, as the PNG draws it
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec2& q : panel_box->rings[0]) lo = glm::min(lo, q), hi = glm::max(hi, q);
    const glm::dvec2 corner(list.panel_pivot.x > 0.5f ? hi.x : lo.x, list.panel_pivot.y > 0.5f ? hi.y : lo.y);
    const std::string anchor = std::string(list.panel_pivot.y > 0.5f ? "south" : "north") +
                               (list.panel_pivot.x > 0.5f ? " east" : " west");
    // The PNG's text size in the drawing's unit, so that the box is the PNG's and keeps off the
    // labels the layout placed beside it (CM is a little wider than STIX).
    const double em = list.panel_layout->style.em_px * s;
    const std::string panel_font = "\\fontsize{" + num(em) + "\\rotvizpx}{" + num(1.2 * em) + "\\rotvizpx}\\selectfont";
    picture += "% panel\n\\matrix[anchor=" + anchor + ",fill=" + colors("rotvizpanel", rgb8(panel_box->color)) +
           ",draw=" + colors("rotvizpanelborder", rgb8(panel_border->color)) +
           ",rounded corners=0.3em,inner sep=0.5em,column sep=0.5em,row sep=0.1em,ampersand replacement=\\&,"
           "nodes={anchor=base west,inner sep=0pt,text=" + colors("rotvizpaneltext", rgb8(list.panel_layout->colors.text)) +
           ",font=" + panel_font + "}]at" + writer.pt(corner) + "{\n";
    panel_matrix(figure::panel_columns(*list.panel, list.panel_layout->style), picture);
    picture += "};\n";
  }
  for (const Label& t : list.labels) {
    picture += "% label " + t.text + "\n";
    const std::string ink = colors(label_name(t.element), rgb8(t.color));
    for (const TextStroke& k : t.strokes) {
      if (!k.leader) continue;
      const double halo_px = k.halo_px < 0.0f ? t.halo_px : k.halo_px;
      const std::string path = writer.pt(k.a) + "--" + writer.pt(k.b);
      if (halo_px > 0.0)
        picture += "\\draw[" + colors(kBackground, rgb8(t.halo_color)) + ",line width=" + writer.width(k.width_px + 2.0 * halo_px) +
                writer.cap(false) + "]" + path + ";\n";
      const std::string pen = k.color ? colors("rotvizleader", rgb8(*k.color)) : ink;
      picture += "\\draw[" + pen + ",line width=" + writer.width(k.width_px) + writer.cap(false) + "]" + path + ";\n";
    }
    const bool arrow = std::any_of(t.strokes.begin(), t.strokes.end(), [](const TextStroke& k) { return !k.leader; });
    std::string math = latex_math(t.text);
    if (arrow && !math.empty() && std::isalpha(static_cast<unsigned char>(math[0])))  // v₀ drawn with →: \vec v_{0}
      math = "\\vec{" + math.substr(0, 1) + "}" + math.substr(1);
    const glm::dvec2 c = 0.5 * (glm::dvec2(t.box_min) + glm::dvec2(t.box_max));
    picture += "\\rotvizlabel{" + ink + opacity("text opacity", t.color.a) + "}{" + writer.pt(c) + "}{" + math + "}\n";
  }
  out += "\\begin{tikzpicture}[x=\\rotvizpx,y=\\rotvizpx,line join=round" + writer.resolve_caps(picture) + "]\n";
  out += picture;
  out += "\\end{tikzpicture}%\n\\endgroup\n";
  return out;
}

}  // namespace rotviz::render::vector
