// SPDX-License-Identifier: MIT
// Figures as PDF / SVG / EPS files (vector_output.hpp).
#include "rotviz/app/output/vector_output.hpp"

#include <chrono>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/vector/cairo_writer.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"
#include "rotviz/render/vector/latex.hpp"
#include "rotviz/text/utf8.hpp"
#include "rotviz/render/vector/panel.hpp"
#include "rotviz/render/vector/svg_writer.hpp"
#include "rotviz/render/vector/tikz_writer.hpp"

namespace rotviz::app {

namespace fs = std::filesystem;
namespace vec = render::vector;

vec::DrawList vector_page(const render::figure::Figure& figure) {
  return vec::hidden_surface_removal(vec::vector_scene(figure));
}

namespace {

vec::VectorDocument make_document(const std::vector<render::figure::Figure>& pages, const vec::DocumentInfo& info, bool latex,
                                  const std::vector<VectorPanel>& panels) {
  vec::VectorDocument doc;
  doc.info = info;
  doc.with_text = !latex;
  for (std::size_t i = 0; i < pages.size(); ++i) {
    doc.pages.push_back(vector_page(pages[i]));
    if (i < panels.size() && panels[i].overlay.enabled && pages[i].panel_reserve)
      vec::add_panel(doc.pages.back(), pages[i], panels[i].content);
  }
  doc.output_px_per_px = 1.0 / std::max(1, pages.at(0).supersample);
  return doc;
}

std::vector<std::uint8_t> encode(const vec::VectorDocument& doc, OutputFormat format) {
  if (format == OutputFormat::svg || format == OutputFormat::tikz) {
    const std::string text = format == OutputFormat::svg ? vec::write_svg(doc) : vec::write_tikz(doc);
    return {text.begin(), text.end()};
  }
  return format == OutputFormat::eps ? vec::write_eps(doc) : vec::write_pdf(doc);
}

}  // namespace

std::vector<std::uint8_t> vector_bytes(OutputFormat format, const std::vector<render::figure::Figure>& pages,
                                       const vec::DocumentInfo& info, const std::vector<VectorPanel>& panels) {
  return encode(make_document(pages, info, false, panels), format);
}

VectorOutputStats write_vector(const fs::path& path, OutputFormat format, const std::vector<render::figure::Figure>& pages,
                               const vec::DocumentInfo& info, bool latex, render::image::Durability durability,
                               const std::vector<VectorPanel>& panels) {
  using clock = std::chrono::steady_clock;
  VectorOutputStats stats;
  if (latex && !vec::is_tex_safe_file_name(path.filename().string())) {  // before any file is written
    throw UsageError("--latex: " + rotviz::text::printable(path.filename().string()) +
                     ": the PDF's name holds characters TeX would read as commands; name it with ASCII letters, "
                     "digits, '.', '-', '_' or '+' only");
  }
  const auto t0 = clock::now();
  const vec::VectorDocument doc = make_document(pages, info, latex, panels);
  const auto t1 = clock::now();
  try {
    const auto bytes = encode(doc, format);
    stats.bytes = bytes.size();
    render::image::write_file_atomically(path, bytes, durability);
    if (latex) {
      fs::path tex = path;
      tex.replace_extension(".tex");
      render::image::write_file_atomically(tex, vec::write_latex(doc, path.filename().string()), durability);
    }
  } catch (const render::image::FileWriteError& e) {
    throw EnvironmentError(e.what());
  }
  stats.hsr_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  stats.write_ms = std::chrono::duration<double, std::milli>(clock::now() - t1).count();
  return stats;
}

}  // namespace rotviz::app
