// SPDX-License-Identifier: MIT
#include "rotviz/app/output/figure_request.hpp"

#include "rotviz/render/figure/alt_text.hpp"

namespace rotviz::app {

FigureRequest still_request(const Scene& scene, const std::string& flags, OutputFormat format) {
  FigureRequest r;
  r.analysis = core::analyze(scene.rotation, scene.point);
  r.input = render::figure_input(r.analysis, scene.rotation);
  r.options = scene.figure;
  r.format = format;
  r.title = scene.name;
  r.record.scene_text = scene.source_text;
  r.record.flags = flags;
  r.record.alt_text = render::figure_alt_text(r.analysis, scene.figure);
  return r;
}

}  // namespace rotviz::app
