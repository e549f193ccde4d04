// SPDX-License-Identifier: MIT
// Labels across an animation's frames (issue 22): `rotviz animate --layout DIR` writes one layout
// report per drawn frame, DIR/frame_NNNN.json named like the frames, and the labels move
// continuously — a label keeps its place beside its anchor from one frame to the next and, when
// it must change it, moves 0.3 em a frame (rotviz/render/figure/labels.hpp). Checked over the
// three animations the issue watched frame by frame: the default one, euler_steps and
// path_comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using rotviz::test::run_rotviz;

class AnimationLabels : public rotviz::test::TestFolder, public ::testing::WithParamInterface<const char*> {};

struct Seen {
  double cx, cy, ax, ay, height;
};

TEST_P(AnimationLabels, MoveContinuouslyFromFrameToFrame) {
  const std::string scene = GetParam();
  const fs::path frames = dir_ / "frames", layouts = dir_ / "layouts";
  fs::create_directories(layouts);
  std::vector<std::string> args = {"animate", "-q", "-o", frames.string(), "--layout", layouts.string(),
                                   "--width", "640", "--height", "360"};
  if (scene != "default") args.push_back(std::string(ROTVIZ_SCENES_DIR) + "/" + scene + ".toml");
  const auto r = run_rotviz(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  std::vector<fs::path> reports;
  for (const auto& e : fs::directory_iterator(layouts)) reports.push_back(e.path());
  std::sort(reports.begin(), reports.end());
  ASSERT_GE(reports.size(), 30u);
  // Named like the frames: frame_NNNN.json beside frame_NNNN.png.
  for (const fs::path& p : reports) {
    EXPECT_EQ(p.extension(), ".json");
    EXPECT_TRUE(fs::exists(frames / p.filename().replace_extension(".png"))) << p;
  }

  std::map<std::string, Seen> before;
  int transitions = 0, jumps = 0;
  std::string worst;
  for (const fs::path& p : reports) {
    std::ifstream in(p);
    const json j = json::parse(in);
    ASSERT_EQ(j["width"], 640);
    std::map<std::string, Seen> now;
    for (const json& l : j["labels"]) {
      if (!l["drawn"].get<bool>()) continue;
      const json& b = l["box"];
      now[l["text"]] = {0.5 * (b[0].get<double>() + b[2].get<double>()), 0.5 * (b[1].get<double>() + b[3].get<double>()),
                        l["anchor"][0], l["anchor"][1], b[3].get<double>() - b[1].get<double>()};
    }
    for (const auto& [text, s] : now) {
      const auto it = before.find(text);
      if (it == before.end()) continue;
      const Seen& w = it->second;
      // The label may follow its anchor, and move 0.3 em (a third of its height) more.
      const double jump = std::hypot(s.cx - w.cx, s.cy - w.cy);
      const double anchor = std::hypot(s.ax - w.ax, s.ay - w.ay);
      ++transitions;
      if (jump > anchor + 0.3 * s.height + 2.0) {
        ++jumps;
        worst += " " + text + "@" + p.stem().string();
      }
    }
    before = std::move(now);
  }
  ASSERT_GT(transitions, 100);
  // Two labels whose anchors close in on each other cannot both keep their places: one must
  // leave at once (labels never overlap). That stays rare.
  EXPECT_LE(jumps, transitions * 3 / 100) << jumps << " of " << transitions << " jumps:" << worst;

  // A frame drawn alone (the label places of the frames before it are replayed) is the frame
  // drawn in turn.
  const fs::path alone = dir_ / "alone";
  fs::create_directories(alone);
  std::vector<std::string> one = {"animate", "-q", "-o", (dir_ / "one").string(), "--layout", alone.string(),
                                  "--width", "640", "--height", "360", "--frames", "25:26"};
  if (scene != "default") one.push_back(std::string(ROTVIZ_SCENES_DIR) + "/" + scene + ".toml");
  const auto r1 = run_rotviz(one);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const fs::path name = reports.at(25).filename();
  std::ifstream a(alone / name), b(layouts / name);
  ASSERT_TRUE(a && b) << name;
  EXPECT_EQ(json::parse(a)["labels"], json::parse(b)["labels"]) << name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, AnimationLabels, ::testing::Values("default", "euler_steps", "path_comparison"));

}  // namespace
