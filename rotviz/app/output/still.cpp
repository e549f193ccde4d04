// SPDX-License-Identifier: MIT
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/output/still.hpp"

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/alt_text.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"

namespace rotviz::app {

render::Image draw_still(render::Renderer& renderer, render::Overlay& overlay, const Scene& scene) {
  const auto analysis = core::analyze(scene.rotation, scene.point);
  return renderer.render(analysis, scene.figure, scene.rotation, overlay.pass(analysis, scene.figure));
}

std::string still_alt_text(const Scene& scene) {
  return render::figure_alt_text(core::analyze(scene.rotation, scene.point), scene.figure);
}

render::PngEncodeOptions still_png_options(const Scene& scene, const std::string& flags_text) {
  render::PngEncodeOptions png;
  png.channels = scene.figure.style.transparent_background ? render::PngChannels::rgba : render::PngChannels::rgb;
  png.text = {{provenance::kSoftware, provenance::software()}, {provenance::kDescription, still_alt_text(scene)},
              {provenance::kScene, scene.source_text}, {provenance::kFlags, flags_text}};
  return png;
}

}  // namespace rotviz::app
