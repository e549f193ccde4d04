// SPDX-License-Identifier: MIT
#pragma once
/// SVG 1.1 written directly (it is XML text): fills as <path>, lines as stroked <path>, labels
/// as <text> elements with a font fallback list (so they stay text, selectable and restyleable
/// in Inkscape or a browser), the scene in <metadata>. The viewBox is in framebuffer pixels,
/// the width and height in pt as the PDF's page.

#include <string>

#include "rotviz/render/vector/document.hpp"

namespace rotviz::render::vector {

/// The first page of `doc` as an SVG document.
std::string write_svg(const VectorDocument& doc);

/// `text` with &, <, >, " and ' escaped, and bytes that XML 1.0 forbids (C0 controls other than
/// tab, newline, return) dropped.
std::string xml_escaped(std::string_view text);

}  // namespace rotviz::render::vector
