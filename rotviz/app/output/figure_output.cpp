// SPDX-License-Identifier: MIT
// A figure as a file's bytes (figure_output.hpp): the GL backend behind PNG, the vector backend
// behind PDF / SVG / EPS.
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/output/figure_output.hpp"

#include <optional>
#include <stdexcept>

#include "rotviz/app/output/vector_output.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/image/png.hpp"

namespace rotviz::app {

std::vector<std::uint8_t> vector_figure_bytes(const FigureRequest& r, OutputFormat format) {
  if (format == OutputFormat::png) throw std::invalid_argument("vector_figure_bytes: PNG is not a vector format");
  std::vector<render::Figure> page;
  page.push_back(render::build_figure(r.input, r.options, render::make_body(r.options.body)));
  std::vector<VectorPanel> panel;
  if (r.options.overlay.enabled) panel.push_back({render::build_panel(r.analysis, r.extras, r.options), r.options.overlay, r.options.style.theme});
  const render::vector::DocumentInfo info{r.title, provenance::software(), r.scene_text, r.flags,
                                          r.alt_text};
  return vector_bytes(format, page, info, panel);
}

struct FigureRenderer::Raster {
  render::Renderer renderer;
  render::Overlay overlay;  // after the renderer: its GL objects go before the context
};

FigureRenderer::FigureRenderer() = default;
FigureRenderer::~FigureRenderer() = default;

void FigureRenderer::start_raster() {
  if (!raster_) raster_ = std::make_unique<Raster>();
}

render::Image FigureRenderer::draw(const FigureRequest& r) {
  start_raster();
  return raster_->renderer.render(r.input, r.options, raster_->overlay.pass(r.analysis, r.options, r.extras));
}

std::vector<std::uint8_t> FigureRenderer::bytes(const FigureRequest& r, OutputFormat format) {
  if (format != OutputFormat::png) return vector_figure_bytes(r, format);
  const render::Image image = draw(r);
  render::PngEncodeOptions png;
  png.channels = r.options.style.transparent_background ? render::PngChannels::rgba : render::PngChannels::rgb;
  png.text = {{provenance::kSoftware, provenance::software()}};
  if (!r.alt_text.empty()) png.text.push_back({provenance::kDescription, r.alt_text});
  png.text.push_back({provenance::kScene, r.scene_text});
  if (!r.flags.empty()) png.text.push_back({provenance::kFlags, r.flags});
  return render::encode_png(image, png);
}

}  // namespace rotviz::app
