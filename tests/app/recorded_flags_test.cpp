// SPDX-License-Identifier: MIT
// The flags a figure records (rotviz/app/flags/recorded.hpp) split back exactly, and the typo
// suggestions (rotviz/app/cli/suggest.hpp) find the near names and only those.
#include <gtest/gtest.h>

#include "rotviz/app/flags/recorded.hpp"
#include "rotviz/app/cli/suggest.hpp"

namespace {

using rotviz::app::edit_distance;
using rotviz::app::nearest_name;
using rotviz::app::record_flags;
using rotviz::app::split_recorded_flags;

TEST(RecordedFlags, ValuesWithSpacesAndQuotesSplitBackExactly) {
  const std::vector<std::string> args{"--width=640", "--matrix=0,-1,0; 1,0,0; 0,0,1", "--output=it's here.png",
                                      "--theme=dark", "--point=a\\b \"c\""};
  const std::string line = record_flags(args);
  EXPECT_EQ(line, "--width=640 --matrix='0,-1,0; 1,0,0; 0,0,1' --output='it'\\''s here.png' --theme=dark "
                  "--point='a\\b \"c\"'");
  EXPECT_EQ(split_recorded_flags(line), args);
}

TEST(RecordedFlags, NonAsciiBecomesAQuestionMarkAndOldLinesStillSplit) {
  EXPECT_EQ(record_flags({"--angle=30°"}), "--angle=30??");
  // Before quoting, the line was the arguments joined by spaces.
  EXPECT_EQ(split_recorded_flags("scenes=a.toml --output=a.png --width=3"),
            (std::vector<std::string>{"scenes=a.toml", "--output=a.png", "--width=3"}));
  EXPECT_TRUE(split_recorded_flags("").empty());
}

TEST(Suggest, EditDistanceCountsASwapOfNeighboursAsOne) {
  EXPECT_EQ(edit_distance("--widht", "--width"), 1u);
  EXPECT_EQ(edit_distance("rendr", "render"), 1u);
  EXPECT_EQ(edit_distance("animate", "animate"), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(Suggest, OnlyANearNameIsSuggested) {
  const std::vector<std::string> commands{"analyze", "render", "diff", "animate", "scene", "help"};
  EXPECT_EQ(nearest_name("rendr", commands), "render");
  EXPECT_EQ(nearest_name("anlyze", commands), "analyze");
  EXPECT_EQ(nearest_name("scnee", commands), "scene");
  EXPECT_EQ(nearest_name("xyzzy", commands), std::nullopt);
  EXPECT_EQ(nearest_name("dif", commands), "diff");
  EXPECT_EQ(nearest_name("hi", commands), std::nullopt);  // 2 edits of 2 letters is no typo
  EXPECT_EQ(nearest_name("--x", {"--y", "--width"}), std::nullopt);
  EXPECT_EQ(nearest_name("--heigth", {"--width", "--height"}), "--height");
}

}  // namespace
