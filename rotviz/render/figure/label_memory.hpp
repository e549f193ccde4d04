// SPDX-License-Identifier: MIT
#pragma once
/// What an animation's label layout carries from one frame to the next: where each label sat,
/// as its box centre's offset from its anchor (pixels), by LabelId. A frame laid out with the
/// previous frame's memory keeps each label's side while it stays free (labels.hpp), so labels
/// move continuously. The app replays the frames before the one it draws (label_layout.hpp
/// replay), so a frame drawn alone (--frames, --shard, --resume) equals the frame drawn in turn.

#include <array>
#include <optional>

#include <glm/glm.hpp>

namespace rotviz::render::figure {

inline constexpr int kLabelIdCount = 17;  ///< LabelId's values (figure.hpp checks it)

struct LabelMemory {
  std::array<std::optional<glm::vec2>, kLabelIdCount> offset{};
};

}  // namespace rotviz::render::figure
