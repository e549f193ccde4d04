// SPDX-License-Identifier: MIT
// A figure as a file (write_figure.hpp): the GL backend behind PNG, the vector backend behind
// PDF / SVG / EPS / TikZ.
#include "rotviz/app/output/write_figure.hpp"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/standard_output.hpp"
#include "rotviz/app/output/gl_session.hpp"
#include "rotviz/app/output/layout_json.hpp"
#include "rotviz/app/output/vector_output.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/render/vector/latex.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

/// How long start_gl() waited for the session (--times): less than the context's time when
/// EarlyGlSession made it beside the caller's own work.
double g_gl_wait_ms = 0;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

std::string format_line(const char* format, auto... values) {
  char line[256];
  std::snprintf(line, sizeof line, format, values...);
  return line;
}

render::vector::DocumentInfo document_info(const std::string& title, const provenance::Record& record) {
  return {title, provenance::software(), record.scene_text, record.flags, record.alt_text};
}

/// The record `r`'s file carries: its own, with the alt text of what was drawn.
provenance::Record drawn_record(const FigureRequest& r, const std::string& alt_text) {
  provenance::Record record = r.record;
  record.alt_text = alt_text;
  return record;
}

/// The vector backend's input for one request: its figure and, when the panel is on, the panel.
/// Returns the alt text of what the page draws (its labels laid out as the backend lays them
/// out), or nothing when `describe` is false (a page of a document that has its own).
std::string vector_page(const FigureRequest& r, std::vector<render::figure::Figure>& pages, std::vector<VectorPanel>& panels,
                        const render::figure::BodyGeometry* body = nullptr, bool describe = true) {
  pages.push_back(render::figure::build_figure(r.input, r.options, body ? *body : render::figure::make_body(r.options.body)));
  if (r.options.overlay.enabled)
    panels.push_back({render::figure::build_panel(r.analysis, r.extras, r.options), r.options.overlay, r.options.style.theme});
  if (!describe) return "";
  return request_alt_text(r, render::figure::drawn_figure(pages.back(), render::figure::lay_out_labels(pages.back())));
}

/// The request's pixels with the session held; `written` gets the alt text of what was drawn,
/// the layout report and the times.
render::image::Image draw_png(const FigureRequest& r, const WriteOptions& o, WrittenFigure* written) {
  std::lock_guard lock(gl_mutex());
  GlSession& gl = gl_session();
  gl.renderer.set_stage_timing(o.times);  // --times: wait for the GL after each stage to time it
  gl.overlay.set_layout_report(o.layout);
  render::image::Image image = gl.renderer.render(r.input, r.options, gl.overlay.pass(r.analysis, r.options, r.extras));
  if (written) written->alt_text = request_alt_text(r, gl.overlay.last_report().drawn);
  if (written && o.layout)
    written->layout_json = layout_json(render::figure::scaled(gl.overlay.last_report().layout, r.options.output.supersample));
  if (written && o.times) {
    const auto& c = gl.renderer.context_info();  // which GL drew (--gl, ROTVIZ_GL)
    written->times.push_back("GL context: " + c.api + ", " + c.renderer + ", " + c.version);
    const auto& t = gl.renderer.last_times();
    written->times.push_back(format_line("times (ms): context %.1f (waited %.1f)  build %.1f  draw %.1f  overlay %.1f  "
                                         "resolve %.1f  readback %.1f  downsample %.1f",
                                         t.context_ms, g_gl_wait_ms, t.build_ms, t.draw_ms, t.overlay_ms, t.resolve_ms,
                                         t.readback_ms, t.downsample_ms));
  }
  return image;
}

WrittenFigure write_png(const FigureRequest& r, const fs::path& path, const WriteOptions& o) {
  WrittenFigure w;
  const render::image::Image image = draw_png(r, o, &w);
  w.width = image.width;
  w.height = image.height;
  const auto start = Clock::now();
  const auto bytes = render::image::encode_png(image, png_options(r, w.alt_text));
  w.bytes = bytes.size();
  if (path.empty()) {
    write_standard_output(bytes);
  } else {
    try {
      render::image::write_file_atomically(path, bytes, o.durability);
    } catch (const render::image::FileWriteError& e) {
      throw EnvironmentError(e.what());
    }
  }
  if (o.times) w.times.back() += format_line("  encode+write %.1f", ms_since(start));
  return w;
}

WrittenFigure write_vector_figure(const FigureRequest& r, const fs::path& path, const WriteOptions& o) {
  WrittenFigure w;
  w.width = r.options.output.width;
  w.height = r.options.output.height;
  const auto start = Clock::now();
  std::vector<render::figure::Figure> page;
  std::vector<VectorPanel> panel;
  w.alt_text = vector_page(r, page, panel, o.body);
  const double build_ms = ms_since(start);
  const auto info = document_info(r.title, drawn_record(r, w.alt_text));
  VectorOutputStats st;
  if (path.empty()) {  // standard output: the whole document, made in memory, then written
    const auto write_start = Clock::now();
    const auto bytes = vector_bytes(r.format, page, info, panel);
    write_standard_output(bytes);
    st.bytes = bytes.size();
    st.write_ms = ms_since(write_start);
  } else {
    st = write_vector(path, r.format, page, info, o.latex, o.durability, panel);
  }
  w.bytes = st.bytes;
  if (o.times) w.times.push_back(format_line("times (ms): build %.1f  hidden-surface %.1f  write %.1f", build_ms, st.hsr_ms, st.write_ms));
  return w;
}

}  // namespace

render::image::PngEncodeOptions png_options(const FigureRequest& r, const std::string& alt_text) {
  render::image::PngEncodeOptions png;
  png.channels = r.options.style.transparent_background ? render::image::PngChannels::rgba : render::image::PngChannels::rgb;
  png.text = provenance::png_text(drawn_record(r, alt_text));
  return png;
}

WrittenFigure write_figure(const FigureRequest& r, const fs::path& path, const WriteOptions& o) {
  return r.format == OutputFormat::png ? write_png(r, path, o) : write_vector_figure(r, path, o);
}

std::vector<std::uint8_t> figure_bytes(const FigureRequest& r, std::string* alt_text) {
  std::string alt;
  std::vector<std::uint8_t> bytes;
  if (r.format == OutputFormat::png) {
    WrittenFigure w;
    const render::image::Image image = draw_png(r, {}, &w);
    alt = w.alt_text;
    bytes = render::image::encode_png(image, png_options(r, alt));
  } else {
    std::vector<render::figure::Figure> page;
    std::vector<VectorPanel> panel;
    alt = vector_page(r, page, panel);
    bytes = vector_bytes(r.format, page, document_info(r.title, drawn_record(r, alt)), panel);
  }
  if (alt_text) *alt_text = std::move(alt);
  return bytes;
}

bool latex_can_name(const std::string& file_name) { return render::vector::is_tex_safe_file_name(file_name); }

render::image::Image draw_figure(const FigureRequest& r, std::string* alt_text) {
  WrittenFigure w;
  render::image::Image image = draw_png(r, {}, &w);
  if (alt_text) *alt_text = std::move(w.alt_text);
  return image;
}

void start_gl() {
  const Clock::time_point t0 = Clock::now();
  std::lock_guard lock(gl_mutex());
  (void)gl_session();
  g_gl_wait_ms = ms_since(t0);
}

EarlyGlSession::EarlyGlSession(bool wanted) {
  if (!wanted) return;
  thread_ = std::thread([] {
    try {
      const std::lock_guard lock(gl_mutex());
      (void)gl_session();
    } catch (...) {  // reported by the caller's own start_gl()
    }
  });
}

EarlyGlSession::~EarlyGlSession() {
  if (thread_.joinable()) thread_.join();
}

std::size_t write_pdf_pages(const fs::path& path, const std::vector<FigureRequest>& pages,
                            const provenance::Record& document) {
  if (pages.empty()) throw std::invalid_argument("write_pdf_pages: no pages");
  std::vector<render::figure::Figure> figures;
  figures.reserve(pages.size());
  std::vector<VectorPanel> panels;
  const render::figure::BodyGeometry body = render::figure::make_body(pages[0].options.body);
  for (const FigureRequest& r : pages) vector_page(r, figures, panels, &body, false);
  return write_vector(path, OutputFormat::pdf, figures, document_info(pages[0].title, document), false,
                      render::image::Durability::flush_to_disk, panels)
      .bytes;
}

}  // namespace rotviz::app
