// SPDX-License-Identifier: MIT
#pragma once
/// Drawing one explorer view (rotviz/app/explore_state.hpp) as a PNG: a still as `rotviz render`
/// draws it, or, with t set, the frame at A(t) as `rotviz animate` draws it (the panel adds t
/// and φ(t)). One GL context for the whole life of the object: construct and use it on one
/// thread only (the server's render thread, the export's loop).

#include <cstdint>
#include <memory>
#include <vector>

#include "rotviz/app/explore_state.hpp"
#include "rotviz/render/image/image.hpp"

namespace rotviz::app {

class ExploreFrameRenderer {
 public:
  ExploreFrameRenderer();
  ~ExploreFrameRenderer();
  ExploreFrameRenderer(const ExploreFrameRenderer&) = delete;
  ExploreFrameRenderer& operator=(const ExploreFrameRenderer&) = delete;

  render::Image draw(const ExploreState& state);
  /// draw() encoded as the PNG `rotviz render` writes (its text chunks record the scene TOML).
  std::vector<std::uint8_t> png(const ExploreState& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotviz::app
