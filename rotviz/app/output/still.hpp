// SPDX-License-Identifier: MIT
#pragma once
/// A still figure as `rotviz render` makes it — the scene with the flags applied and checked, its
/// pixels, and the PNG text chunks that let it be remade (`rotviz scene FIG.png`). Shared by the
/// render command and the Python module (python/module.cpp), so both give the same pixels.

#include <string>
#include <vector>

#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/image/image.hpp"
#include "rotviz/render/image/png.hpp"

namespace rotviz::render {
class Renderer;
class Overlay;
}  // namespace rotviz::render

namespace rotviz::app {

/// Draws the prepared `scene` (prepare_still) with the run's one renderer and overlay.
render::Image draw_still(render::Renderer& renderer, render::Overlay& overlay, const Scene& scene);

/// The PNG of `scene`: RGBA when its background is transparent, else RGB; text chunks Software,
/// Description (still_alt_text, an iTXt chunk: it is UTF-8), rotviz:scene (the scene text) and
/// rotviz:flags (`flags_text`, see rotviz/app/flags/recorded_flags.hpp).
render::PngEncodeOptions still_png_options(const Scene& scene, const std::string& flags_text);

/// The alt text of the prepared `scene` as a still (rotviz/render/figure/alt_text.hpp).
std::string still_alt_text(const Scene& scene);

}  // namespace rotviz::app
