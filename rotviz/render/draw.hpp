// SPDX-License-Identifier: MIT
#pragma once
/// The library's one call for a figure: the figure of a rotation with its labels and its
/// analysis panel, as `rotviz render` draws it, off-screen (no GPU, no display). The raster
/// backend's Renderer and its Overlay pass (rotviz/render/gl/) and the vector backend
/// (rotviz/render/vector/) are details behind it.
///
///   const auto analysis = rotviz::core::analyze(a, v0);
///   rotviz::render::FigureOptions options;            // 1280×720, light theme, panel on
///   const rotviz::render::Image image = rotviz::render::draw(analysis, options);
///   rotviz::render::save_png("figure.png", image);
///   const auto pdf = rotviz::render::draw_vector(analysis, options, rotviz::render::vector::VectorFormat::pdf);

#include <cstdint>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/image/image.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/render/vector/document.hpp"

namespace rotviz::render {

// Short names for users of draw() (rotviz::render::FigureOptions, …):
using figure::FigureOptions;
using image::Image;
using image::save_png;

/// The pixels of the figure of `analysis` (a rotation: analysis.classification == rotation),
/// the body in pose analysis.matrix. RGBA, straight alpha; opaque unless
/// options.style.transparent_background. The first call makes the process's GL context (OSMesa);
/// calls from several threads take turns. Throws std::invalid_argument for a non-rotation,
/// std::runtime_error when no context can be made or a font is unusable.
image::Image draw(const core::RotationAnalysis& analysis, const figure::FigureOptions& options);

/// The same figure as the bytes of a PDF, SVG or EPS file (hidden-surface removal on the CPU,
/// no GL context); `info` is what the file says about itself (title, alt text, …). Thread-safe.
std::vector<std::uint8_t> draw_vector(const core::RotationAnalysis& analysis, const figure::FigureOptions& options,
                                      vector::VectorFormat format, const vector::DocumentInfo& info = {});

}  // namespace rotviz::render
