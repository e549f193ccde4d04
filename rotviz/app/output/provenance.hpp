// SPDX-License-Identifier: MIT
// Provenance: what every figure says about how it was made, under one set of keys for writing
// (PNG text chunks; the Creator/Producer of vector documents) and for reading back (`rotviz scene`,
// `animate --resume`). A key spelled once cannot drift between writer and reader, and the PNG's
// chunks are assembled only here (png_text).
#pragma once

#include <string>
#include <vector>

#include "rotviz/render/image/png.hpp"

namespace rotviz::app::provenance {

inline constexpr char kSoftware[] = "Software";        ///< PNG: software() (the PNG standard's keyword)
inline constexpr char kDescription[] = "Description";  ///< PNG: the alt text (the PNG standard's keyword)
inline constexpr char kScene[] = "rotviz:scene";       ///< PNG: the scene TOML the figure was drawn from
inline constexpr char kFlags[] = "rotviz:flags";       ///< PNG: the flags as given (--name=value)
inline constexpr char kInputs[] = "rotviz:inputs";     ///< PNG frame: animate's inputs digest (--resume)
inline constexpr char kFrame[] = "rotviz:frame";       ///< PNG frame: "k of N"

/// "rotviz VERSION": the PNG's Software text and the vector documents' creator.
std::string software();

/// What one figure's file records, so that it can be described and remade.
struct Record {
  std::string scene_text;  ///< the scene TOML
  std::string flags;       ///< a still's flags line (rotviz/app/flags/recorded.hpp), written even when empty
  std::string alt_text;    ///< the PNG's Description, the SVG's <desc>, the PDF's Subject; empty: none
  /// A frame of `rotviz animate` (both set, or neither): its inputs digest and "k of N".
  std::string inputs_digest, frame_text;
  bool frame() const { return !frame_text.empty(); }
};

/// The PNG's text chunks, in the order rotviz writes them:
///   a still:  Software, Description, rotviz:scene, rotviz:flags;
///   a frame:  Software, rotviz:scene, rotviz:inputs, Description, rotviz:frame
/// (a frame keeps the order animate has always written). Description only when set.
std::vector<render::image::PngText> png_text(const Record& record);

}  // namespace rotviz::app::provenance
