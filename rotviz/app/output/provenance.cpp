// SPDX-License-Identifier: MIT
#include "rotviz/app/output/provenance.hpp"

#include "rotviz/version.hpp"

namespace rotviz::app::provenance {

std::string software() { return std::string("rotviz ") + kVersion; }

std::vector<render::image::PngText> png_text(const Record& r) {
  std::vector<render::image::PngText> text{{kSoftware, software()}};
  if (r.frame()) {
    text.push_back({kScene, r.scene_text});
    text.push_back({kInputs, r.inputs_digest});
    if (!r.alt_text.empty()) text.push_back({kDescription, r.alt_text});
    text.push_back({kFrame, r.frame_text});
    return text;
  }
  if (!r.alt_text.empty()) text.push_back({kDescription, r.alt_text});
  text.push_back({kScene, r.scene_text});
  text.push_back({kFlags, r.flags});
  return text;
}

}  // namespace rotviz::app::provenance
