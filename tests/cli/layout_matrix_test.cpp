// SPDX-License-Identifier: MIT
// The layout test matrix of issue 11: every scene of assets/scenes at six sizes and in both
// themes, one `rotviz render` run per size and theme (all scenes in one process, the reports
// written to a folder), each report checked for
//   - the panel and every drawn label inside the image;
//   - no drawn label overlapping another drawn label or the panel;
//   - no drawn label with a hidden anchor;
//   - every drawn label's contrast ≥ 4.5 (WCAG AA), measured against the pixels under its halo;
//   - label text ≥ 11 px (box height less the halo: the font's line height);
//   - the figure beside the panel, never under it;
//   - every drawn line-like element (`elements`) at ≥ 3:1 against the pixels beside it (WCAG 2.1
//     non-text contrast; issue 22), and at least the scene's vectors among them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using rotviz::test::run_rotviz;

struct Case {
  int width, height;
  const char* theme;
};

std::string name_of(const Case& c) { return std::to_string(c.width) + "x" + std::to_string(c.height) + "_" + c.theme; }
void PrintTo(const Case& c, std::ostream* os) { *os << name_of(c); }

class LayoutMatrix : public rotviz::test::TestFolder, public ::testing::WithParamInterface<Case> {};

struct Box {
  int x0, y0, x1, y1;
  explicit Box(const json& j) : x0(j[0]), y0(j[1]), x1(j[2]), y1(j[3]) {}
  bool inside(int w, int h) const { return x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h && x0 < x1 && y0 < y1; }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

TEST_P(LayoutMatrix, EveryScene) {
  const Case c = GetParam();
  std::vector<std::string> args = {"render", "-q"};
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(ROTVIZ_SCENES_DIR))
    if (e.path().extension() == ".toml") scenes.push_back(e.path());
  ASSERT_GE(scenes.size(), 9u);
  for (const fs::path& s : scenes) args.push_back(s.string());
  for (const std::string& a : std::vector<std::string>{"-o", dir_.string(), "--layout", dir_.string(), "--width", std::to_string(c.width),
                              "--height", std::to_string(c.height), "--theme", c.theme})
    args.push_back(a);
  const auto r = run_rotviz(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  for (const fs::path& s : scenes) {
    const std::string scene = s.stem().string();
    SCOPED_TRACE(scene + " at " + name_of(c));
    std::ifstream in(dir_ / (scene + ".json"));
    ASSERT_TRUE(in) << "no layout report";
    const json j = json::parse(in);
    ASSERT_EQ(j["width"], c.width);
    ASSERT_EQ(j["height"], c.height);
    std::vector<Box> drawn;
    std::vector<std::string> texts;
    std::optional<Box> panel;
    if (!j["panel"].is_null()) {
      panel = Box(j["panel"]["box"]);
      EXPECT_TRUE(panel->inside(c.width, c.height)) << "panel " << j["panel"];
      EXPECT_FALSE(Box(j["content_box"]).overlaps(*panel)) << "the figure reaches under the panel";
    }
    ASSERT_TRUE(j["elements"].is_array());
    bool has_v0 = false;
    for (const json& e : j["elements"]) {
      has_v0 = has_v0 || e["element"] == "v0";
      if (!e["drawn"].get<bool>()) continue;
      ASSERT_TRUE(e["contrast"].is_number()) << e;
      EXPECT_GE(e["contrast"].get<double>(), 3.0) << e;
    }
    EXPECT_TRUE(has_v0) << "no v0 among the elements";
    for (const json& l : j["labels"]) {
      if (!l["drawn"].get<bool>()) continue;
      const Box b(l["box"]);
      EXPECT_TRUE(b.inside(c.width, c.height)) << l;
      if (panel) EXPECT_FALSE(b.overlaps(*panel)) << l << " is on the panel";
      EXPECT_TRUE(l["anchor_visible"].get<bool>()) << l << " is drawn for a hidden anchor";
      ASSERT_TRUE(l["contrast"].is_number()) << l;
      EXPECT_GE(l["contrast"].get<double>(), 4.5) << l;
      // The box is the text's line height plus a halo of ≥ 1 px on each side.
      EXPECT_GE(b.y1 - b.y0, 11 + 2) << l << ": text under 11 px";
      for (std::size_t k = 0; k < drawn.size(); ++k)
        EXPECT_FALSE(b.overlaps(drawn[k])) << l << " overlaps " << texts[k];
      drawn.push_back(b);
      texts.push_back(l["text"]);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, LayoutMatrix,
    ::testing::Values(Case{1280, 720, "light"}, Case{1280, 720, "dark"}, Case{1920, 1080, "light"},
                      Case{1920, 1080, "dark"}, Case{1024, 1024, "light"}, Case{1024, 1024, "dark"},
                      Case{400, 1200, "light"}, Case{400, 1200, "dark"}, Case{2000, 300, "light"},
                      Case{2000, 300, "dark"}, Case{320, 180, "light"}, Case{320, 180, "dark"}),
    [](const ::testing::TestParamInfo<Case>& i) { return name_of(i.param); });

}  // namespace
