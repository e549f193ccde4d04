// SPDX-License-Identifier: MIT
// The SVG writer (svg_writer.hpp).
#include "rotviz/render/vector/svg_writer.hpp"
#include "rotviz/render/vector/rim.hpp"

#include "rotviz/render/figure/label_font.hpp"

#include "rotviz/text/xml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotviz::render::vector {
namespace {

/// Two decimals of a framebuffer pixel: below anything a viewer shows, and half the bytes of %g.
void num(std::string& s, double v) {
  char buf[32];
  const double r = std::round(v * 100.0) / 100.0;
  std::snprintf(buf, sizeof buf, "%.2f", r == 0.0 ? 0.0 : r);
  std::string_view t(buf);
  while (t.back() == '0') t.remove_suffix(1);  // "12.50" → "12.5", "3.00" → "3."
  if (t.back() == '.') t.remove_suffix(1);
  s += t;
}

std::string hex(glm::vec4 c) {
  auto b = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b(c.r), b(c.g), b(c.b));
  return buf;
}

/// A path's "Ma…Lb" for the segment ab, its coordinates separated by `sep`.
void segment(std::string& s, glm::vec2 a, glm::vec2 b, char sep) {
  s += 'M';
  num(s, a.x);
  s += sep;
  num(s, a.y);
  s += 'L';
  num(s, b.x);
  s += sep;
  num(s, b.y);
}

void opacity(std::string& s, const char* attr, float a) {
  if (a >= 1.0f) return;
  s += ' ';
  s += attr;
  s += "=\"";
  num(s, std::round(a * 1000.0) / 1000.0 + 0.0);
  s += '"';
}

}  // namespace

std::string xml_escaped(std::string_view text) { return rotviz::text::xml_escape(text); }

namespace {
void items(std::string& s, const std::vector<DrawItem>& list) {
  for (const DrawItem& item : list) {
    if (const Fill* f = std::get_if<Fill>(&item)) {
      s += "<path d=\"";
      for (const auto& ring : f->rings) {
        s += 'M';
        for (std::size_t i = 0; i < ring.size(); ++i) {
          if (i) s += ' ';
          num(s, ring[i].x);
          s += ',';
          num(s, ring[i].y);
        }
        s += 'Z';
      }
      const std::string c = hex(f->color);
      s += "\" fill=\"" + c + '"';
      opacity(s, "fill-opacity", f->color.a);
      if (f->seam_px > 0.0f) {
        s += " stroke=\"" + c + "\" stroke-width=\"";
        num(s, f->seam_px);
        s += '"';
      }
      s += "/>\n";
      continue;
    }
    const Line& l = std::get<Line>(item);
    const bool both = l.round_a && l.round_b;
    const std::string c = hex(l.color);
    s += "<path d=\"";
    segment(s, l.a, l.b, ',');
    s += "\" fill=\"none\" stroke=\"" + c + "\" stroke-width=\"";
    num(s, l.width_px);
    s += '"';
    opacity(s, "stroke-opacity", l.color.a);
    if (both) s += " stroke-linecap=\"round\"";
    s += "/>\n";
    if (!both && (l.round_a || l.round_b)) {
      const glm::dvec2 p = l.round_a ? l.a : l.b;
      s += "<circle cx=\"";
      num(s, p.x);
      s += "\" cy=\"";
      num(s, p.y);
      s += "\" r=\"";
      num(s, 0.5 * l.width_px);
      s += "\" fill=\"" + c + '"';
      opacity(s, "fill-opacity", l.color.a);
      s += "/>\n";
    }
  }
}

/// A glyph run of the panel layout: one <text>, each glyph at its x.
void panel_run(std::string& s, const figure::GlyphRun& r) {
  s += "<text x=\"";
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    if (i) s += ' ';
    num(s, r.origin.x + r.x[i]);
  }
  s += "\" y=\"";
  num(s, r.origin.y);
  s += "\" font-size=\"";
  num(s, r.size_px);
  s += "\" fill=\"" + hex(r.color) + '"';
  opacity(s, "fill-opacity", r.color.a);
  if (r.face == figure::LabelFace::italic || r.face == figure::LabelFace::bold_italic) s += " font-style=\"italic\"";
  if (r.face == figure::LabelFace::bold_italic) s += " font-weight=\"bold\"";
  s += '>' + xml_escaped(r.text) + "</text>\n";
}

/// The root element with its size and what names and describes it, and the scene as metadata.
void svg_header(std::string& s, const VectorDocument& doc, const DrawList& list, double pt) {
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
  num(s, list.width * pt);
  s += "pt\" height=\"";
  num(s, list.height * pt);
  s += "pt\" viewBox=\"0 0 " + std::to_string(list.width) + ' ' + std::to_string(list.height) + "\"";
  // An image to assistive technology, named by <title> and described by <desc> (SVG 1.1 §5.4, WAI-ARIA).
  s += doc.info.description.empty() ? " role=\"img\" aria-labelledby=\"title\">\n"
                                    : " role=\"img\" aria-labelledby=\"title\" aria-describedby=\"desc\">\n";
  s += "<title id=\"title\">" + xml_escaped(doc.info.title) + "</title>\n";
  if (!doc.info.description.empty()) s += "<desc id=\"desc\">" + xml_escaped(doc.info.description) + "</desc>\n";
  s += "<metadata><rotviz xmlns=\"https://github.com/rotviz/rotviz\" creator=\"" + xml_escaped(doc.info.creator) +
       "\" flags=\"" + xml_escaped(doc.info.flags) + "\"><scene>" + xml_escaped(doc.info.scene_text) +
       "</scene></rotviz></metadata>\n";
}

/// A label set in runs: every halo (its strokes', then its text's) before any ink, as the PNG
/// draws it — one <text> with a stroke per <tspan> would let a subscript's halo cover the letter
/// before it. The halo's copy of the text is hidden from assistive technology.
void label_in_runs(std::string& s, const Label& t) {
  for (const bool halo : {true, false}) {
    if (halo && t.halo_px <= 0.0f) continue;
    const glm::vec4 c = halo ? t.halo_color : t.color;
    for (const TextStroke& k : t.strokes) {
      if (halo && k.halo_px == 0.0f) continue;
      const glm::vec4 kc = halo ? t.halo_color : k.color.value_or(t.color);
      s += "<path fill=\"none\" stroke-linecap=\"round\" stroke=\"" + hex(kc) + "\" stroke-width=\"";
      num(s, k.width_px + (halo ? 2.0 * (k.halo_px < 0.0f ? t.halo_px : k.halo_px) : 0.0));
      s += '"';
      opacity(s, "stroke-opacity", kc.a);
      s += " d=\"";
      segment(s, k.a, k.b, ' ');
      s += "\"/>\n";
    }
    s += "<text font-family=\"'" + xml_escaped(t.pieces.front().family) +
         "', 'STIX Two Text', STIXGeneral, 'Latin Modern Roman', 'Times New Roman', serif\"";
    if (halo) {
      s += " fill=\"none\" stroke=\"" + hex(c) + "\" stroke-width=\"";
      num(s, 2.0 * t.halo_px);
      s += "\" stroke-linejoin=\"round\" aria-hidden=\"true\"";
      opacity(s, "stroke-opacity", c.a);
    } else {
      s += " fill=\"" + hex(c) + '"';
      opacity(s, "fill-opacity", c.a);
    }
    s += '>';
    for (const TextPiece& p : t.pieces) {
      s += "<tspan x=\"";
      num(s, p.origin.x);
      s += "\" y=\"";
      num(s, p.origin.y);
      s += "\" font-size=\"";
      num(s, p.size_px);
      s += '"';
      if (p.italic) s += " font-style=\"italic\"";
      if (p.bold) s += " font-weight=\"bold\"";
      s += '>' + xml_escaped(p.text) + "</tspan>";
    }
    s += "</text>\n";
  }
}

/// A label of one run: its text, with the halo as the text's own outline under its fill.
void plain_label(std::string& s, const Label& t) {
  s += "<text x=\"";
  num(s, t.origin.x);
  s += "\" y=\"";
  num(s, t.origin.y);
  s += "\" font-size=\"";
  num(s, t.size_px);
  s += "\" fill=\"" + hex(t.color) + '"';
  opacity(s, "fill-opacity", t.color.a);
  if (t.halo_px > 0.0f) {  // the halo: the text's own outline in the background colour, under its fill
    s += " stroke=\"" + hex(t.halo_color) + "\" stroke-width=\"";
    num(s, 2.0 * t.halo_px);
    s += "\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
    opacity(s, "stroke-opacity", t.halo_color.a);
  }
  s += '>' + xml_escaped(t.text) + "</text>\n";
}

/// The panel: its box and rules, then its glyph runs in the label font.
void svg_panel(std::string& s, const DrawList& list) {
  s += "<g id=\"panel\">\n";
  items(s, list.panel_items);
  // xml:space="preserve": a run's figure spaces are glyphs of their own x; the label font's family.
  s += "<g xml:space=\"preserve\" font-family=\"'" + xml_escaped(figure::LabelFont::find(list.panel_layout->style.typeface).family()) +
       "', 'STIX Two Text', STIXGeneral, 'Latin Modern Roman', 'Times New Roman', serif\">\n";
  for (const figure::GlyphRun& r : list.panel_layout->runs) panel_run(s, r);
  s += "</g>\n</g>\n";
}

}  // namespace

std::string write_svg(const VectorDocument& doc) {
  const DrawList& list = doc.pages.at(0);
  const double pt = doc.output_px_per_px * kPtPerOutputPx;
  std::string s;
  s.reserve(1 << 20);
  svg_header(s, doc, list, pt);
  if (!list.transparent_background)
    s += "<rect width=\"100%\" height=\"100%\" fill=\"" + hex(glm::vec4(list.background, 1)) + "\"/>\n";
  s += "<g stroke-linejoin=\"round\">\n";
  if (list.transparent_background) items(s, rim_items(list.items, list.background, kRimOutputPx / doc.output_px_per_px));
  items(s, list.items);
  s += "</g>\n";
  if (doc.with_text && !list.labels.empty()) {
    s += "<g font-family=\"'DejaVu Sans', 'Bitstream Vera Sans', Verdana, 'Segoe UI', Arial, sans-serif\">\n";
    for (const Label& t : list.labels) t.pieces.empty() ? plain_label(s, t) : label_in_runs(s, t);
    s += "</g>\n";
  }
  if (list.panel_layout) svg_panel(s, list);
  s += "</svg>\n";
  return s;
}

}  // namespace rotviz::render::vector
