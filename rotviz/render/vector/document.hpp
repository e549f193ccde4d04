// SPDX-License-Identifier: MIT
#pragma once
/// A vector document: pages of painted items plus what the file says about itself.

#include <string>
#include <vector>

#include "rotviz/render/vector/draw_list.hpp"

namespace rotviz::render::vector {

enum class VectorFormat { pdf, svg, eps };

struct DocumentInfo {
  std::string title;       ///< e.g. the scene's name
  std::string creator;     ///< "rotviz VERSION"
  std::string scene_text;  ///< the scene file's text, so that the figure can be remade from itself
  std::string flags;       ///< the command-line flags, as the PNG records them
  /// The alt text (rotviz/render/figure/alt_text.hpp): the SVG's <desc>, the PDF's Subject.
  std::string description;
};

struct VectorDocument {
  std::vector<DrawList> pages;  ///< one for a still, one per frame for a multi-page PDF
  /// Output pixels (page size = output px × 0.75 pt, 96 px per inch) per framebuffer pixel
  /// of the draw lists: 1 / supersample.
  double output_px_per_px = 1.0;
  bool with_text = true;  ///< false for --latex: the labels go into the .tex instead
  DocumentInfo info;
};

constexpr double kPtPerOutputPx = 0.75;  ///< 72 pt per inch at 96 px per inch (CSS, pdftoppm -r 96)

}  // namespace rotviz::render::vector
