// SPDX-License-Identifier: MIT
#pragma once
/// What a figure recorded about itself, read back for `rotviz scene`: the scene text and the
/// flags. A PNG keeps them in text chunks (rotviz:scene, rotviz:flags; a frame of `animate` also
/// rotviz:frame); an SVG in <metadata><rotviz flags="…"><scene>…</scene></rotviz></metadata>;
/// a PDF in its document information, RotvizScene (the scene; Subject in PDFs of older rotviz
/// versions, whose Subject is now the alt text) and Keywords (the flags), as
/// rotviz/render/vector writes them (rotviz/render/vector/pdf_info.hpp).

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace rotviz::app {

struct RecordedScene {
  std::string format;  ///< "PNG", "SVG" or "PDF"
  std::string scene;
  std::optional<std::string> flags;
  bool frame = false;  ///< a frame of `rotviz animate`
};

/// The scene `bytes` recorded; `name` is the file for messages. UsageError when the file is none
/// of the three formats, is damaged, or holds no scene.
RecordedScene read_recorded_scene(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace rotviz::app
