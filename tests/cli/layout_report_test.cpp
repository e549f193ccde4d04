// SPDX-License-Identifier: MIT
// `rotviz render --layout FILE.json` (issue 11): exactly the keys the issue names, boxes inside
// the picture in output pixels, anchors that a body hides reported as hidden, the contrast of
// each label, and bad paths as usage errors that write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using rotviz::test::run_rotviz;

class LayoutReport : public rotviz::test::TestFolder {
 protected:
  json render(std::vector<std::string> args) {
    const fs::path png = dir_ / "fig.png", layout = dir_ / "fig.json";
    args.insert(args.begin(), "render");
    for (const char* a : {"-q", "-o"}) args.emplace_back(a);
    args.push_back(png.string());
    args.push_back("--layout");
    args.push_back(layout.string());
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(layout);
    return json::parse(in);
  }
  static std::set<std::string> keys(const json& j) {
    std::set<std::string> k;
    for (const auto& [key, value] : j.items()) k.insert(key);
    return k;
  }
  static bool inside(const json& box, int w, int h) {
    return box[0].get<int>() >= 0 && box[1].get<int>() >= 0 && box[2].get<int>() <= w && box[3].get<int>() <= h &&
           box[0].get<int>() < box[2].get<int>() && box[1].get<int>() < box[3].get<int>();
  }
};

TEST_F(LayoutReport, ReferenceFigureHasExactlyTheNamedKeys) {
  const json j = render({ROTVIZ_SCENES_DIR "/reference.toml", "--width", "640", "--height", "360"});
  EXPECT_EQ(keys(j), (std::set<std::string>{"width", "height", "content_box", "panel", "labels", "elements"}));
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["height"], 360);
  ASSERT_TRUE(j["panel"].is_object());
  EXPECT_EQ(keys(j["panel"]), std::set<std::string>{"box"});
  EXPECT_TRUE(inside(j["panel"]["box"], 640, 360));
  EXPECT_TRUE(inside(j["content_box"], 640, 360));
  // Auto-fit frames the figure beside the panel: its geometry does not reach under it.
  EXPECT_GE(j["content_box"][0].get<int>(), j["panel"]["box"][2].get<int>());
  ASSERT_GE(j["labels"].size(), 6u);
  std::set<std::string> texts;
  for (const json& l : j["labels"]) {
    EXPECT_EQ(keys(l), (std::set<std::string>{"text", "element", "box", "anchor", "anchor_visible", "drawn", "contrast",
                                              "reason", "leader"}));
    if (!l["leader"].is_null()) EXPECT_EQ(keys(l["leader"]), (std::set<std::string>{"from", "to", "length"})) << l;
    texts.insert(l["text"].get<std::string>());
    if (l["drawn"].get<bool>()) {
      EXPECT_TRUE(inside(l["box"], 640, 360)) << l;
      ASSERT_TRUE(l["contrast"].is_number()) << l;
      EXPECT_GE(l["contrast"].get<double>(), 1.0);
      EXPECT_LE(l["contrast"].get<double>(), 21.0);
    } else {
      EXPECT_TRUE(l["box"].is_null()) << l;
    }
  }
  EXPECT_TRUE(texts.count("ω") && texts.count("v₀") && texts.count("d⁺"));
  // Each line-like element once; the reference box hides the arc φ (it lies inside the box).
  std::set<std::string> elements;
  for (const json& e : j["elements"]) {
    EXPECT_EQ(keys(e), (std::set<std::string>{"element", "drawn", "contrast"}));
    EXPECT_TRUE(elements.insert(e["element"].get<std::string>()).second) << e;
    if (e["drawn"].get<bool>()) {
      ASSERT_TRUE(e["contrast"].is_number()) << e;
      EXPECT_GE(e["contrast"].get<double>(), 1.0);
      EXPECT_LE(e["contrast"].get<double>(), 21.0);
    } else {
      EXPECT_TRUE(e["contrast"].is_null()) << e;
    }
    if (e["element"] == "arc") EXPECT_FALSE(e["drawn"].get<bool>()) << e;
  }
  EXPECT_TRUE(elements.count("axis") && elements.count("v0") && elements.count("d_plus") && elements.count("arc"));
}

TEST_F(LayoutReport, AnchorsInsideTheOpaqueBoxAreHidden) {
  // The reference figure's box is opaque: C (at its centre) and the arc φ lie inside it.
  const json j = render({ROTVIZ_SCENES_DIR "/reference.toml", "--width", "640", "--height", "360"});
  for (const json& l : j["labels"]) {
    const std::string t = l["text"];
    if (t == "C") {
      EXPECT_FALSE(l["anchor_visible"].get<bool>());
    }
    if (t == "ω") {
      EXPECT_TRUE(l["anchor_visible"].get<bool>());  // the axis' tip, outside the box
    }
  }
  // The default figure's body is glass: it hides nothing.
  const json glass = render({"--width", "640", "--height", "360"});
  ASSERT_FALSE(glass["labels"].empty());
  for (const json& l : glass["labels"]) EXPECT_TRUE(l["anchor_visible"].get<bool>()) << l;
}

// Issue 22: the alt text says what the layout drew. The reference figure's opaque box holds C
// and the arc φ (drawn: false, reason "hidden"): --alt-text names as labelled exactly the labels
// the layout report says are drawn, and calls C and φ hidden.
TEST_F(LayoutReport, TheAltTextLabelsExactlyWhatTheReportSaysIsDrawn) {
  const fs::path png = dir_ / "alt.png", layout = dir_ / "alt.json";
  const auto r = run_rotviz({"render", ROTVIZ_SCENES_DIR "/reference.toml", "--width", "640", "--height", "360", "-q",
                             "-o", png.string(), "--layout", layout.string(), "--alt-text"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(layout);
  const json j = json::parse(in);
  const std::size_t at = r.out.find(" Labelled: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::string labelled = r.out.substr(at + 11, r.out.find('.', at) - at - 11);  // "omega, D, v0, v1, d+ and d-"
  if (const std::size_t last = labelled.rfind(" and "); last != std::string::npos) labelled.replace(last, 5, ", ");
  std::set<std::string> said;
  std::stringstream names(labelled);
  for (std::string name; std::getline(names, name, ',');) said.insert(name.substr(name.front() == ' ' ? 1 : 0));
  const std::map<std::string, std::string> spoken{{"v₀", "v0"}, {"v₁", "v1"}, {"d⁺", "d+"}, {"d⁻", "d-"},
                                                  {"ω", "omega"}, {"φ", "phi"}, {"D", "D"}, {"C", "C"}};
  std::set<std::string> drawn, hidden;
  for (const json& l : j["labels"]) {
    const std::string name = spoken.at(l["text"].get<std::string>());
    if (l["drawn"].get<bool>()) {
      drawn.insert(name);
    } else if (l["reason"] == "hidden") {
      hidden.insert(name);
    }
  }
  EXPECT_EQ(said, drawn) << r.out;
  EXPECT_EQ(hidden, (std::set<std::string>{"C", "phi"}));
  EXPECT_NE(r.out.find("so not seen: the fixed point C and the arc phi."), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("the arc of the angle phi"), std::string::npos) << r.out;
}

TEST_F(LayoutReport, OutputPixelsUnderSupersamplingAndNoPanelOrLabels) {
  const json ss = render({"--width", "640", "--height", "360", "--supersample", "2"});
  EXPECT_EQ(ss["width"], 640);
  EXPECT_TRUE(inside(ss["content_box"], 640, 360));
  EXPECT_TRUE(inside(ss["panel"]["box"], 640, 360));
  // At 320×180 the panel keeps its compact form beside the figure (issue 22), within 12 %.
  const json small = render({"--width", "320", "--height", "180"});
  ASSERT_FALSE(small["panel"].is_null());
  EXPECT_TRUE(inside(small["panel"]["box"], 320, 180));
  const json& b = small["panel"]["box"];
  EXPECT_LE((b[2].get<double>() - b[0].get<double>()) * (b[3].get<double>() - b[1].get<double>()), 0.12 * 320 * 180);
  const json bare = render({"--width", "320", "--height", "180", "--no-overlay", "--no-labels"});
  EXPECT_TRUE(bare["panel"].is_null());
  EXPECT_TRUE(bare["labels"].empty());
  EXPECT_TRUE(inside(bare["content_box"], 320, 180));
}

TEST_F(LayoutReport, BadPathsAreUsageErrorsAndWriteNothing) {
  fs::create_directories(dir_ / "sub");
  for (const std::string& target : {(dir_ / "sub").string(), (dir_ / "no" / "such" / "x.json").string()}) {
    const auto r = run_rotviz({"render", "-o", (dir_ / "fig.png").string(), "--layout", target});
    EXPECT_EQ(r.exit_code, 2) << target << ": " << r.err;
    EXPECT_NE(r.err.find("--layout"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "fig.png"));
  }
}

}  // namespace
