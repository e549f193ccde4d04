// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz explore --export DIR`: the explorer as a static page for a course web site.
///
/// DIR/index.html is the explorer's page (rotviz/app/explore/page.html) with every frame's data in
/// a <script id="rotviz-export" type="application/json"> block, so it works from file:// (where a
/// page may not fetch files) and from any static host, with no server and no external URL.
/// DIR/frames/ holds the frames: t = k/(steps − 1) along the scene's path ([animation] path),
/// k = 0 … steps − 1, times the scene's variations ([explore] angles: φ about the scene's own
/// axis; none: the scene's A), each as fV_tK.png and fV_tK.json (the analysis, as /analysis.json).
/// The frames leave out the ImGui panel (the page's HTML analysis says the same); the block gives
/// each frame's alt text. The page reads t= and angle= from its URL query to open at a frame.
///
/// Size: returned, for the command to state (and to warn about above kExportBudgetBytes) unless
/// -q; at most kExportMaxFrames frames.
/// Atomic: written into a hidden temporary folder beside DIR, then renamed to DIR (an earlier
/// export at DIR is swapped out in one step and removed); a failure leaves DIR as it was.

#include <cstdint>
#include <filesystem>

#include "rotviz/app/scene/scene.hpp"

namespace rotviz::app {

struct ExportSummary {
  int frames = 0;
  std::uint64_t bytes = 0;
};

inline constexpr std::uint64_t kExportBudgetBytes = 50ull << 20;
inline constexpr int kExportMaxFrames = 2000;

/// Throws UsageError (bad scene/DIR) or EnvironmentError (I/O).
ExportSummary export_explorer(const Scene& scene, const std::filesystem::path& dir);

}  // namespace rotviz::app
