// SPDX-License-Identifier: MIT
// `rotviz animate`'s peak memory is flat in the number of frames (issue 19): the frames drawn
// while earlier ones are encoded and written wait in a bounded queue (FramePipeline), so four
// times the frames take no more memory than a few frame buffers more. Whole processes, their
// peak resident memory from wait4.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

using rotviz::test::run_rotviz;

class AnimateMemory : public rotviz::test::TestFolder {};

TEST_F(AnimateMemory, PeakMemoryIsFlatInTheFrameCount) {
  // The built-in default (translucent body, panel, labels) at 1280×720: a frame's image is
  // 3.5 MB, so keeping every frame of the longer run would add over 100 MB.
  const auto peak_kb = [&](int frames) {
    const auto r = run_rotviz({"animate", "--frames-count", std::to_string(frames), "--width", "1280", "--height",
                               "720", "-q", "-o", (dir_ / ("f" + std::to_string(frames))).string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.max_rss_kb;
  };
  const long few = peak_kb(10), many = peak_kb(40);
  ASSERT_GT(few, 0);
  const long frame_kb = 1280L * 720 * 4 / 1024;
  EXPECT_LE(many, few + 4 * frame_kb) << "peak RSS: " << few << " kB for 10 frames, " << many << " kB for 40";
}

}  // namespace
