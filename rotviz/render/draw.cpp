// SPDX-License-Identifier: MIT
// The library's figure call (draw.hpp): the raster backend with its overlay pass, or the vector
// backend with its panel, as rotviz/app/output/write_figure.cpp drives them for the program.
#include "rotviz/render/draw.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>

#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/vector/cairo_writer.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"
#include "rotviz/render/vector/panel.hpp"
#include "rotviz/render/vector/svg_writer.hpp"

namespace rotviz::render {

namespace {

void require_rotation(const core::RotationAnalysis& analysis) {
  if (analysis.classification != core::Classification::rotation) {
    throw std::invalid_argument(std::string("rotviz::render::draw: ") +
                                (analysis.not_rotation_reason ? analysis.not_rotation_reason : "not a rotation"));
  }
}

/// The process's one context and what lives in it, made on first use (a failure is retried).
struct Raster {
  gl::Renderer renderer;
  gl::Overlay overlay;  // after the renderer: its GL objects go before the context
};

}  // namespace

image::Image draw(const core::RotationAnalysis& analysis, const figure::FigureOptions& options) {
  require_rotation(analysis);
  static std::mutex mutex;
  // Reachable until exit and never destroyed, on purpose: at exit Mesa tears itself down, and a
  // context made current from an exit handler after that crashes.
  static Raster* raster = nullptr;
  std::lock_guard lock(mutex);
  if (!raster) raster = new Raster();
  return raster->renderer.render(figure::figure_input(analysis, analysis.matrix), options,
                                 raster->overlay.pass(analysis, options));
}

std::vector<std::uint8_t> draw_vector(const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                                      vector::VectorFormat format, const vector::DocumentInfo& info) {
  require_rotation(analysis);
  const figure::Figure figure = figure::build_figure(figure::figure_input(analysis, analysis.matrix), options, figure::make_body(options.body));
  vector::VectorDocument doc;
  doc.info = info;
  doc.pages.push_back(vector::hidden_surface_removal(vector::vector_scene(figure)));
  if (options.overlay.enabled && figure.panel_reserve) {
    vector::add_panel(doc.pages.back(), figure, figure::build_panel(analysis, {}, options));
  }
  doc.output_px_per_px = 1.0 / std::max(1, figure.supersample);
  switch (format) {
    case vector::VectorFormat::svg: {
      const std::string svg = vector::write_svg(doc);
      return {svg.begin(), svg.end()};
    }
    case vector::VectorFormat::eps: return vector::write_eps(doc);
    case vector::VectorFormat::pdf: break;
  }
  return vector::write_pdf(doc);
}

}  // namespace rotviz::render
