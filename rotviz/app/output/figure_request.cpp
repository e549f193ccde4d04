// SPDX-License-Identifier: MIT
#include "rotviz/app/output/figure_request.hpp"

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"

namespace rotviz::app {

FigureRequest still_request(const Scene& scene, const std::string& flags, OutputFormat format) {
  FigureRequest r;
  r.analysis = core::analyze(scene.rotation, scene.point);
  r.input = render::figure::figure_input(r.analysis, scene.rotation);
  r.options = scene.figure;
  r.format = format;
  r.title = scene.name;
  r.record.scene_text = scene.source_text;
  r.record.flags = flags;
  return r;
}

std::string request_alt_text(const FigureRequest& r, const render::figure::DrawnFigure& drawn) {
  if (r.animation) return render::figure::frame_alt_text(r.analysis, r.options, *r.animation, r.extras, drawn);
  return render::figure::figure_alt_text(r.analysis, r.options, drawn);
}

render::figure::DrawnFigure drawn_figure(const FigureRequest& r) {
  const render::figure::Figure figure = render::figure::build_figure(r.input, r.options, render::figure::make_body(r.options.body));
  return render::figure::drawn_figure(figure, render::figure::lay_out_labels(figure));
}

std::string request_alt_text(const FigureRequest& r) { return request_alt_text(r, drawn_figure(r)); }

}  // namespace rotviz::app
