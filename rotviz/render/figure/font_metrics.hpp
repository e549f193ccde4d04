// SPDX-License-Identifier: MIT
#pragma once
/// Glyph advances of a font file, read through FreeType (unhinted: the font's own widths, as a
/// PDF viewer uses them), for the layouts of rotviz/render/figure. Faces are opened once per
/// file and kept for the process; thread-safe (the explorer draws on several threads).

#include <string>

namespace rotviz::render {

/// The advance of `cp` in `file` at `em_px`, in pixels; 0 when the file has no glyph for it.
/// Throws std::runtime_error naming the file when FreeType cannot open it.
float glyph_advance(const std::string& file, char32_t cp, float em_px);

/// True when `file` has a glyph for `cp`.
bool has_glyph(const std::string& file, char32_t cp);

}  // namespace rotviz::render
