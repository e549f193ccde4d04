// SPDX-License-Identifier: MIT
// Provenance: what every figure says about how it was made, under one set of keys for writing
// (PNG text chunks; the Creator/Producer of vector documents) and for reading back (`rotviz scene`,
// `animate --resume`). A key spelled once cannot drift between writer and reader.
#pragma once

#include <string>

namespace rotviz::app::provenance {

inline constexpr char kSoftware[] = "Software";        ///< PNG: software() (the PNG standard's keyword)
inline constexpr char kDescription[] = "Description";  ///< PNG: the alt text (the PNG standard's keyword)
inline constexpr char kScene[] = "rotviz:scene";       ///< PNG: the scene TOML the figure was drawn from
inline constexpr char kFlags[] = "rotviz:flags";       ///< PNG: the flags as given (--name=value)
inline constexpr char kInputs[] = "rotviz:inputs";     ///< PNG frame: animate's inputs digest (--resume)
inline constexpr char kFrame[] = "rotviz:frame";       ///< PNG frame: "k of N"

/// "rotviz VERSION": the PNG's Software text and the vector documents' creator.
std::string software();

}  // namespace rotviz::app::provenance
