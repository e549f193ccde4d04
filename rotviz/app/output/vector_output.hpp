// SPDX-License-Identifier: MIT
#pragma once
/// Writing a figure as PDF, SVG or EPS (the vector backend, rotviz/render/vector), atomically:
/// hidden-surface removal of the figure, then the writer for the format; with `latex`, the PDF
/// without label text plus PATH.tex beside it.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "rotviz/app/output/format.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/vector/document.hpp"

namespace rotviz::app {

struct VectorOutputStats {
  std::size_t bytes = 0;
  double hsr_ms = 0, write_ms = 0;
};

/// A page's analysis panel, drawn as the PNG's overlay draws it (rotviz/render/vector/panel.hpp).
struct VectorPanel {
  render::figure::PanelContent content;
  render::figure::OverlayOptions overlay;
  render::figure::Theme theme = render::figure::Theme::light;
};

/// One figure per page (several only for a PDF: a multi-page animation); `panels[i]`, when
/// there, is page i's panel. Throws
/// EnvironmentError when the file cannot be written (nothing is left at `path` then).
VectorOutputStats write_vector(const std::filesystem::path& path, OutputFormat format,
                               const std::vector<render::figure::Figure>& pages, const render::vector::DocumentInfo& info,
                               bool latex, render::image::Durability durability = render::image::Durability::flush_to_disk,
                               const std::vector<VectorPanel>& panels = {});

/// The same document as write_vector writes (without --latex), as bytes: for callers that serve
/// the file rather than write it (the explorer's /render.pdf, through write_figure.hpp).
std::vector<std::uint8_t> vector_bytes(OutputFormat format, const std::vector<render::figure::Figure>& pages,
                                       const render::vector::DocumentInfo& info, const std::vector<VectorPanel>& panels = {});

/// The painted pages of one figure (hidden-surface removal), for callers that gather frames.
render::vector::DrawList vector_page(const render::figure::Figure& figure);

}  // namespace rotviz::app
