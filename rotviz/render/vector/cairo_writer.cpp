// SPDX-License-Identifier: MIT
// Painting a DrawList with cairo onto its PDF and PostScript surfaces (cairo_writer.hpp).
#include "rotviz/render/vector/cairo_writer.hpp"
#include "rotviz/render/vector/rim.hpp"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "rotviz/render/vector/pdf_info.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::render::vector {
namespace {

/// DejaVu Sans through FreeType (the file the PNG's overlay uses, found at build time), loaded
/// once and kept for the process: cairo holds on to the face while fonts live in its caches.
cairo_font_face_t* load_face(const char* path) {
  FT_Library lib = nullptr;
  FT_Face ft = nullptr;
  if (FT_Init_FreeType(&lib) != 0 || FT_New_Face(lib, path, 0, &ft) != 0)
    throw std::runtime_error(std::string("cannot load the font ") + path + " (FreeType cannot read it)");
  return cairo_ft_font_face_create_for_ft_face(ft, 0);
}
cairo_font_face_t* label_face() {
  static cairo_font_face_t* face = load_face(ROTVIZ_FONT_SANS);
  return face;
}
cairo_font_face_t* mono_face() {  // the panel's numbers
  static cairo_font_face_t* face = load_face(ROTVIZ_FONT_MONO);
  return face;
}
cairo_font_face_t* face_of(TextFont f) { return f == TextFont::mono ? mono_face() : label_face(); }
/// The label font's files (rotviz/render/figure/label_font.hpp checked them), each loaded once.
cairo_font_face_t* file_face(const std::string& file) {
  static std::mutex m;
  static std::map<std::string, cairo_font_face_t*> faces;
  const std::lock_guard lock(m);
  auto& f = faces[file];
  if (f == nullptr) f = load_face(file.c_str());
  return f;
}

void set_color(cairo_t* cr, glm::vec4 c) {
  if (c.a >= 1.0f) cairo_set_source_rgb(cr, c.r, c.g, c.b);
  else cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

/// `t` at its origin; with its own advances when it has them (glyphs placed one by one, the
/// text kept as one run with its clusters: it stays searchable).
void show_text(cairo_t* cr, const Label& t) {
  cairo_set_font_face(cr, face_of(t.font));
  cairo_set_font_size(cr, t.size_px);
  set_color(cr, t.color);
  if (t.advances.empty()) {
    cairo_move_to(cr, t.origin.x, t.origin.y);
    cairo_show_text(cr, t.text.c_str());
    return;
  }
  cairo_glyph_t* glyphs = nullptr;
  cairo_text_cluster_t* clusters = nullptr;
  int ng = 0, nc = 0;
  cairo_text_cluster_flags_t flags{};
  cairo_scaled_font_t* sf = cairo_get_scaled_font(cr);
  if (cairo_scaled_font_text_to_glyphs(sf, t.origin.x, t.origin.y, t.text.data(), static_cast<int>(t.text.size()), &glyphs,
                                       &ng, &clusters, &nc, &flags) != CAIRO_STATUS_SUCCESS)
    return;
  if (static_cast<std::size_t>(ng) == t.advances.size()) {
    double x = t.origin.x;
    for (int i = 0; i < ng; ++i) {
      glyphs[i].x = x;
      x += t.advances[static_cast<std::size_t>(i)];
    }
  }
  cairo_show_text_glyphs(cr, t.text.data(), static_cast<int>(t.text.size()), glyphs, ng, clusters, nc, flags);
  cairo_glyph_free(glyphs);
  cairo_text_cluster_free(clusters);
}

/// A glyph run of the panel layout: each glyph at the x the layout gave it; the run's source as
/// its text (one cluster), so that a script "0" is found as "₁".
void show_run(cairo_t* cr, const figure::GlyphRun& r) {
  cairo_set_font_face(cr, file_face(r.file));
  cairo_set_font_size(cr, r.size_px);
  set_color(cr, r.color);
  cairo_glyph_t* glyphs = nullptr;
  int ng = 0;
  if (cairo_scaled_font_text_to_glyphs(cairo_get_scaled_font(cr), r.origin.x, r.origin.y, r.text.data(), static_cast<int>(r.text.size()),
                                       &glyphs, &ng, nullptr, nullptr, nullptr) != CAIRO_STATUS_SUCCESS)
    return;
  if (static_cast<std::size_t>(ng) == r.x.size())
    for (int i = 0; i < ng; ++i) glyphs[i].x = r.origin.x + r.x[static_cast<std::size_t>(i)];
  cairo_text_cluster_t cluster{static_cast<int>(r.source.size()), ng};
  if (ng > 0) cairo_show_text_glyphs(cr, r.source.data(), static_cast<int>(r.source.size()), glyphs, ng, &cluster, 1, cairo_text_cluster_flags_t{});
  cairo_glyph_free(glyphs);
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}


void paint_items(cairo_t* cr, const std::vector<DrawItem>& items) {
  for (const DrawItem& item : items) {
    if (const Fill* f = std::get_if<Fill>(&item)) {
      for (const auto& ring : f->rings) {
        cairo_move_to(cr, ring[0].x, ring[0].y);
        for (std::size_t i = 1; i < ring.size(); ++i) cairo_line_to(cr, ring[i].x, ring[i].y);
        cairo_close_path(cr);
      }
      set_color(cr, f->color);
      if (f->seam_px > 0.0f) {
        cairo_fill_preserve(cr);
        cairo_set_line_width(cr, f->seam_px);
        cairo_stroke(cr);
      } else {
        cairo_fill(cr);
      }
      continue;
    }
    const Line& l = std::get<Line>(item);
    set_color(cr, l.color);
    cairo_set_line_width(cr, l.width_px);
    const bool both = l.round_a && l.round_b;
    cairo_set_line_cap(cr, both ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    cairo_move_to(cr, l.a.x, l.a.y);
    cairo_line_to(cr, l.b.x, l.b.y);
    cairo_stroke(cr);
    if (!both && (l.round_a || l.round_b)) {  // one round end: a disc there
      const glm::dvec2 c = l.round_a ? l.a : l.b;
      cairo_arc(cr, c.x, c.y, 0.5 * l.width_px, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

void paint_page(cairo_t* cr, const DrawList& list, const VectorDocument& doc) {
  cairo_save(cr);
  const double s = doc.output_px_per_px * kPtPerOutputPx;
  cairo_scale(cr, s, s);
  if (!list.transparent_background) {
    cairo_set_source_rgb(cr, list.background.r, list.background.g, list.background.b);
    cairo_rectangle(cr, 0, 0, list.width, list.height);
    cairo_fill(cr);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (list.transparent_background) paint_items(cr, rim_items(list.items, list.background, kRimOutputPx / doc.output_px_per_px));
  paint_items(cr, list.items);
  // With --latex (with_text false) the text goes to the .tex, but the labels' halos and leaders
  // stay graphics here, where the PNG has them.
  const bool text = doc.with_text;
  if (!list.labels.empty()) {
    cairo_set_font_face(cr, label_face());
    for (const Label& t : list.labels) {
      if (!t.pieces.empty()) {  // a label set in runs: halos of every piece and stroke, then the ink
        for (const bool halo : {true, false}) {
          if (halo && t.halo_px <= 0.0f) continue;
          set_color(cr, halo ? t.halo_color : t.color);
          cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
          for (const TextStroke& k : t.strokes) {
            if (halo && k.halo_px == 0.0f) continue;
            if (!text && !halo && !k.leader) continue;  // an arrow over a letter: LaTeX's \vec
            set_color(cr, halo ? t.halo_color : k.color.value_or(t.color));
            cairo_move_to(cr, k.a.x, k.a.y);
            cairo_line_to(cr, k.b.x, k.b.y);
            cairo_set_line_width(cr, k.width_px + (halo ? 2.0 * (k.halo_px < 0.0f ? t.halo_px : k.halo_px) : 0.0));
            cairo_stroke(cr);
          }
          set_color(cr, halo ? t.halo_color : t.color);
          for (const TextPiece& p : t.pieces) {
            cairo_set_font_face(cr, file_face(p.file));
            cairo_set_font_size(cr, p.size_px);
            if (halo) {  // an outline path (not text: pdftotext finds each label once)
              cairo_move_to(cr, p.origin.x, p.origin.y);
              cairo_text_path(cr, p.text.c_str());
              cairo_set_line_width(cr, 2.0 * t.halo_px);
              cairo_stroke(cr);
              continue;
            }
            if (!text) continue;
            // The glyphs of `text`, the text of `source`: one cluster, so "0" reads as "₀".
            cairo_glyph_t* glyphs = nullptr;
            int ng = 0;
            if (cairo_scaled_font_text_to_glyphs(cairo_get_scaled_font(cr), p.origin.x, p.origin.y, p.text.data(),
                                                 static_cast<int>(p.text.size()), &glyphs, &ng, nullptr, nullptr,
                                                 nullptr) != CAIRO_STATUS_SUCCESS)
              continue;
            cairo_text_cluster_t cluster{static_cast<int>(p.source.size()), ng};
            if (ng > 0) {
              cairo_show_text_glyphs(cr, p.source.data(), static_cast<int>(p.source.size()), glyphs, ng, &cluster, 1,
                                     cairo_text_cluster_flags_t{});
            }
            cairo_glyph_free(glyphs);
          }
        }
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
        cairo_set_font_face(cr, label_face());
        continue;
      }
      if (!text) continue;
      cairo_set_font_size(cr, t.size_px);
      if (t.halo_px > 0.0f) {  // the halo as an outline path (not text: pdftotext finds each label once)
        cairo_move_to(cr, t.origin.x, t.origin.y);
        cairo_text_path(cr, t.text.c_str());
        set_color(cr, t.halo_color);
        cairo_set_line_width(cr, 2.0 * t.halo_px);
        cairo_stroke(cr);
      }
      show_text(cr, t);
    }
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);  // the brackets' corners are square, as ImGui draws them
  paint_items(cr, list.panel_items);
  if (list.panel_layout)
    for (const figure::GlyphRun& r : list.panel_layout->runs) show_run(cr, r);
  cairo_restore(cr);
  check(cairo_status(cr), "drawing");
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

glm::dvec2 page_pt(const VectorDocument& doc) {
  const DrawList& first = doc.pages.at(0);
  const double s = doc.output_px_per_px * kPtPerOutputPx;
  return {first.width * s, first.height * s};
}

}  // namespace

std::vector<std::uint8_t> write_pdf(const VectorDocument& doc) {
  std::vector<std::uint8_t> bytes;
  const glm::dvec2 pt = page_pt(doc);
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(append, &bytes, pt.x, pt.y);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, doc.info.title.c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, doc.info.creator.c_str());
  // The alt text in the Subject, where PDF readers show a document's description; the flags in
  // Keywords, as the PNG's text chunks carry them. The scene goes into a key of its own,
  // /RotvizScene, added after cairo is done (WORKAROUND(cairo 1.16): no custom keys; pdf_info.hpp).
  if (!doc.info.description.empty())
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT, doc.info.description.c_str());
  if (!doc.info.flags.empty()) cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_KEYWORDS, doc.info.flags.c_str());
  cairo_t* cr = cairo_create(surface);
  for (const DrawList& page : doc.pages) {
    paint_page(cr, page, doc);
    cairo_show_page(cr);
  }
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finish = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(status, "PDF");
  check(finish, "PDF");
  if (!doc.info.scene_text.empty()) add_info_keys(bytes, {{"RotvizScene", doc.info.scene_text}});
  return bytes;
}

std::vector<std::uint8_t> write_eps(const VectorDocument& doc) {
  std::vector<std::uint8_t> bytes;
  const glm::dvec2 pt = page_pt(doc);
  cairo_surface_t* surface = cairo_ps_surface_create_for_stream(append, &bytes, pt.x, pt.y);
  cairo_ps_surface_set_eps(surface, 1);
  // PostScript has no transparency: cairo draws translucent parts (D) as an image at this
  // resolution, the rest stays vector. 300 dpi is print quality.
  cairo_surface_set_fallback_resolution(surface, 300, 300);
  std::string title = "%%Title: " + doc.info.title;
  for (char& c : title)
    if (c == '\n' || c == '\r') c = ' ';
  cairo_ps_surface_dsc_comment(surface, std::string(text::cut_utf8(title, 255)).c_str());  // DSC lines hold 255 bytes
  // The alt text, as the PDF's Subject and the SVG's <desc>: a %%Description comment, continued
  // on %%+ lines (DSC lines hold 255 bytes), cut between UTF-8 characters.
  std::string alt = doc.info.description;
  for (char& c : alt)
    if (c == '\n' || c == '\r') c = ' ';
  for (std::string lead = "%%Description: "; !alt.empty(); lead = "%%+ ") {
    const std::size_t n = text::cut_utf8(alt, 255 - lead.size()).size();
    cairo_ps_surface_dsc_comment(surface, (lead + alt.substr(0, n)).c_str());
    alt.erase(0, n);
  }
  cairo_t* cr = cairo_create(surface);
  paint_page(cr, doc.pages.at(0), doc);
  cairo_show_page(cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t finish = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(status, "EPS");
  check(finish, "EPS");
  return bytes;
}

image::Image rasterize(const VectorDocument& doc, std::size_t page, double scale) {
  const DrawList& list = doc.pages.at(page);
  const double s = doc.output_px_per_px * scale;
  const int w = static_cast<int>(std::lround(list.width * s)), h = static_cast<int>(std::lround(list.height * s));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale / kPtPerOutputPx, scale / kPtPerOutputPx);  // paint_page draws in pt
  paint_page(cr, list, doc);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  check(cairo_surface_status(surface), "rasterising");
  image::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t px;
      std::memcpy(&px, data + y * stride + 4 * x, 4);  // premultiplied ARGB, native endian
      const std::uint32_t a = px >> 24;
      auto un = [&](std::uint32_t c) { return static_cast<std::uint8_t>(a ? (c * 255 + a / 2) / a : 0); };
      std::uint8_t* o = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4];
      o[0] = un((px >> 16) & 0xFF);
      o[1] = un((px >> 8) & 0xFF);
      o[2] = un(px & 0xFF);
      o[3] = static_cast<std::uint8_t>(a);
    }
  cairo_surface_destroy(surface);
  return img;
}

namespace {
cairo_t* make_measuring_context(cairo_font_face_t* face) {
  cairo_t* c = cairo_create(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  cairo_set_font_face(c, face);
  // Unhinted metrics: hinted ones are rounded to whole device pixels (at size 1, to 1 px).
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(c, fo);
  cairo_font_options_destroy(fo);
  return c;
}
cairo_t* measuring_context(TextFont font = TextFont::sans) {
  static cairo_t* sans = make_measuring_context(label_face());
  static cairo_t* mono = make_measuring_context(mono_face());
  return font == TextFont::mono ? mono : sans;
}
}  // namespace

FileTextExtents file_text_extents(const std::string& file, std::string_view text, float em_px) {
  static std::map<std::string, cairo_t*> contexts;
  cairo_t*& cr = contexts[file];
  if (cr == nullptr) cr = make_measuring_context(file_face(file));
  cairo_set_font_size(cr, em_px);
  cairo_text_extents_t te;
  const std::string s(text);
  cairo_text_extents(cr, s.c_str(), &te);
  return {static_cast<float>(te.x_advance), static_cast<float>(-te.y_bearing)};
}

LabelFontMetrics label_font_metrics(float line_px, TextFont font) {
  cairo_t* cr = measuring_context(font);
  cairo_set_font_size(cr, 1000.0);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  fe.ascent /= 1000.0;
  fe.descent /= 1000.0;
  const double line_per_em = fe.ascent + fe.descent;
  const float em = static_cast<float>(line_px / line_per_em);
  return {em, static_cast<float>(fe.ascent / line_per_em * line_px)};
}

float label_text_width(std::string_view text, float em_px, TextFont font) {
  cairo_t* cr = measuring_context(font);
  cairo_set_font_size(cr, em_px);
  cairo_text_extents_t te;
  const std::string s(text);
  cairo_text_extents(cr, s.c_str(), &te);
  return static_cast<float>(te.x_advance);
}

std::vector<float> snapped_advances(std::string_view text, float em_px, TextFont font) {
  cairo_t* cr = measuring_context(font);
  cairo_set_font_size(cr, em_px);
  std::vector<float> out;
  for (std::size_t i = 0; i < text.size();) {  // one UTF-8 sequence at a time
    std::size_t n = 1;
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0xF0) n = 4;
    else if (c >= 0xE0) n = 3;
    else if (c >= 0xC0) n = 2;
    const std::string one(text.substr(i, n));
    cairo_text_extents_t te;
    cairo_text_extents(cr, one.c_str(), &te);
    out.push_back(std::round(static_cast<float>(te.x_advance)));
    i += n;
  }
  return out;
}

}  // namespace rotviz::render::vector
