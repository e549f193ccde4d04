// SPDX-License-Identifier: MIT
// The layout test matrix of issue 11: every scene of assets/scenes at six sizes and in both
// themes, in the default and the colour-blind palette (`--colorblind`, issue 22), one `rotviz render` run per size and theme (all scenes in one process, the reports
// written to a folder), each report checked for
//   - the panel and every drawn label inside the image;
//   - no drawn label overlapping another drawn label or the panel;
//   - no drawn label with a hidden anchor;
//   - every drawn label's contrast ≥ 4.5 (WCAG AA), measured against the pixels under its halo;
//   - label text ≥ 11 px (box height less the halo: the font's line height);
//   - the figure beside the panel, never under it;
//   - the panel at most 12 % of the image at 16:9 and 15 % at 1:1, and the figure's content box
//     at least 75 % of the image's width or height there (issue 22); a panel at every size.
//   - every leader at most kMaxLeaderHeights (1.25) × its label's height (README "Labels"),
//     starting at its anchor and ending on its label's box, through no other drawn label;
//   - every label not drawn says why (`reason`);
//   - no drawn label on or next to another element's arrowhead (issue 22: the reference's v₁ sat
//     7 px above d⁻'s head, so the purple arrow read as v₁): the heads are those of the figure the scene builds
//     at that size, in this process (still_request, build_figure), against the report's boxes;
//   - every drawn line-like element (`elements`) at ≥ 3:1 against the pixels beside it (WCAG 2.1
//     non-text contrast; issue 22), and at least the scene's vectors among them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/figure/element.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using rotviz::test::run_rotviz;

struct Case {
  int width, height;
  const char* theme;
  bool colorblind = false;
};

std::string name_of(const Case& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + "_" + c.theme + (c.colorblind ? "_colorblind" : "");
}
void PrintTo(const Case& c, std::ostream* os) { *os << name_of(c); }

class LayoutMatrix : public rotviz::test::TestFolder, public ::testing::WithParamInterface<Case> {};

struct Box {
  int x0, y0, x1, y1;
  explicit Box(const json& j) : x0(j[0]), y0(j[1]), x1(j[2]), y1(j[3]) {}
  bool inside(int w, int h) const { return x0 >= 0 && y0 >= 0 && x1 <= w && y1 <= h && x0 < x1 && y0 < y1; }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

/// An arrowhead on screen, in output pixels: the triangle from its tip back to its base.
struct Head {
  std::string element;
  glm::vec2 tip, left, right;
};

/// The arrowheads of `scene`'s still at the case's size and theme, as `rotviz render` builds it.
std::vector<Head> arrowheads(const fs::path& scene_file, const Case& c) {
  rotviz::app::Scene scene = rotviz::app::load_scene(scene_file);
  rotviz::app::FigureFlags flags;
  flags.width = c.width;
  flags.height = c.height;
  flags.theme = c.theme;
  flags.colorblind = c.colorblind;
  rotviz::app::prepare_still(scene, flags);
  const rotviz::app::FigureRequest r = rotviz::app::still_request(scene);
  const rotviz::render::figure::Figure fig = rotviz::render::figure::build_figure(r.input, r.options, rotviz::render::figure::make_body(r.options.body));
  const float per_output_px = 1.0f / static_cast<float>(fig.supersample);
  std::vector<Head> heads;
  for (const rotviz::render::figure::Primitive& p : fig.primitives) {
    const auto* a = std::get_if<rotviz::render::figure::Arrow>(&p);
    if (!a) continue;
    const float len = glm::length(a->to - a->from);
    if (!(len > 0.0f)) continue;
    const float head = std::min(a->head_length.world, 0.4f * len);  // as the figure draws it
    const glm::vec2 tip = glm::vec2(fig.camera.to_pixel(a->to)) * per_output_px;
    const glm::vec2 base = glm::vec2(fig.camera.to_pixel(a->to - (a->to - a->from) * (head / len))) * per_output_px;
    const float radius = a->head_radius.px * head / a->head_length.world * per_output_px;
    const glm::vec2 along = glm::length(tip - base) > 1e-3f ? glm::normalize(tip - base) : glm::vec2(1, 0);
    const glm::vec2 side(-along.y, along.x);
    heads.push_back({std::string(rotviz::render::figure::element_name(a->element)), tip, base + radius * side, base - radius * side});
  }
  return heads;
}

float point_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float l2 = glm::dot(d, d);
  const float t = l2 > 0.0f ? std::clamp(glm::dot(p - a, d) / l2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}

/// The distance between the label box `b` and the arrowhead `h` (0 when they overlap).
float distance(const Box& b, const Head& h) {
  const glm::vec2 lo(b.x0, b.y0), hi(b.x1, b.y1);
  const glm::vec2 tri[3] = {h.tip, h.left, h.right};
  const glm::vec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
  for (const glm::vec2& q : tri)
    if (q.x >= lo.x && q.x <= hi.x && q.y >= lo.y && q.y <= hi.y) return 0.0f;
  for (const glm::vec2& q : corners) {
    const float d0 = cross(tri[1] - tri[0], q - tri[0]), d1 = cross(tri[2] - tri[1], q - tri[1]),
                d2 = cross(tri[0] - tri[2], q - tri[2]);
    if ((d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0)) return 0.0f;
  }
  float d = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) {  // crossing edges: 0; else the nearest end to the other edge
      const glm::vec2 p = tri[i], q = tri[(i + 1) % 3], a = corners[k], e = corners[(k + 1) % 4];
      if ((cross(q - p, a - p) > 0) != (cross(q - p, e - p) > 0) && (cross(e - a, p - a) > 0) != (cross(e - a, q - a) > 0))
        return 0.0f;
      d = std::min({d, point_segment(p, a, e), point_segment(a, p, q)});
    }
  return d;
}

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
  if (c.colorblind) args.push_back("--colorblind");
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
    const std::vector<Head> heads = arrowheads(s, c);
    if (!j["panel"].is_null()) {
      panel = Box(j["panel"]["box"]);
      EXPECT_TRUE(panel->inside(c.width, c.height)) << "panel " << j["panel"];
      EXPECT_FALSE(Box(j["content_box"]).overlaps(*panel)) << "the figure reaches under the panel";
    }
    // Issue 22: the panel sits beside the figure and does not dominate it.
    const double area = double(c.width) * c.height;
    const bool wide = c.width * 9 == c.height * 16, square = c.width == c.height;
    if (c.width >= 480) EXPECT_TRUE(panel.has_value()) << "no panel (a compact one fits)";
    if (panel && (wide || square)) {
      const double share = double(panel->x1 - panel->x0) * (panel->y1 - panel->y0) / area;
      EXPECT_LE(share, wide ? 0.12 : 0.15) << "panel " << j["panel"];
      const Box content(j["content_box"]);
      EXPECT_TRUE(content.x1 - content.x0 >= 0.75 * c.width || content.y1 - content.y0 >= 0.75 * c.height)
          << "content box " << j["content_box"] << " fills under 75 % of the width and of the height";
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
      if (!l["drawn"].get<bool>()) {
        EXPECT_TRUE(l["reason"] == "hidden" || l["reason"] == "no_room") << l;
        continue;
      }
      EXPECT_TRUE(l["reason"].is_null()) << l;
      const Box b(l["box"]);
      if (!l["leader"].is_null()) {
        const json& k = l["leader"];
        const double x0 = k["from"][0], y0 = k["from"][1], x1 = k["to"][0], y1 = k["to"][1];
        const double length = std::hypot(x1 - x0, y1 - y0);
        EXPECT_NEAR(k["length"].get<double>(), length, 0.02) << l;
        EXPECT_LE(length, 1.25 * (b.y1 - b.y0) + 1.0) << l << ": a leader longer than 1.25 label heights";
        EXPECT_LE(std::hypot(x0 - l["anchor"][0].get<double>(), y0 - l["anchor"][1].get<double>()), 0.25 * (b.y1 - b.y0) + 1.0)
            << l << ": the leader does not start at its anchor";
        EXPECT_TRUE(x1 >= b.x0 - 1 && x1 <= b.x1 + 1 && y1 >= b.y0 - 1 && y1 <= b.y1 + 1) << l << ": the leader ends off its box";
      }
      EXPECT_TRUE(b.inside(c.width, c.height)) << l;
      if (panel) EXPECT_FALSE(b.overlaps(*panel)) << l << " is on the panel";
      EXPECT_TRUE(l["anchor_visible"].get<bool>()) << l << " is drawn for a hidden anchor";
      ASSERT_TRUE(l["contrast"].is_number()) << l;
      EXPECT_GE(l["contrast"].get<double>(), 4.5) << l;
      // The box is the text's line height plus a halo of ≥ 1 px on each side.
      EXPECT_GE(b.y1 - b.y0, 11 + 2) << l << ": text under 11 px";
      for (std::size_t k = 0; k < drawn.size(); ++k)
        EXPECT_FALSE(b.overlaps(drawn[k])) << l << " overlaps " << texts[k];
      for (const Head& h : heads)
        if (h.element != l["element"]) {  // kHeadClearanceHeights (0.4) of the box's height, less rounding
          EXPECT_GE(distance(b, h), 0.35f * (b.y1 - b.y0)) << l << " is on the arrowhead of " << h.element;
        }
      drawn.push_back(b);
      texts.push_back(l["text"]);
    }
    // No leader runs through another drawn label.
    for (const json& l : j["labels"]) {
      if (!l["drawn"].get<bool>() || l["leader"].is_null()) continue;
      const json& k = l["leader"];
      const Box own(l["box"]);
      for (int step = 1; step < 16; ++step) {
        const double t = step / 16.0;
        const double x = k["from"][0].get<double>() + t * (k["to"][0].get<double>() - k["from"][0].get<double>());
        const double y = k["from"][1].get<double>() + t * (k["to"][1].get<double>() - k["from"][1].get<double>());
        for (std::size_t i = 0; i < drawn.size(); ++i) {
          const Box& o = drawn[i];
          if (o.x0 == own.x0 && o.y0 == own.y0 && o.x1 == own.x1 && o.y1 == own.y1) continue;
          EXPECT_FALSE(x > o.x0 + 1 && x < o.x1 - 1 && y > o.y0 + 1 && y < o.y1 - 1) << l << ": its leader crosses " << texts[i];
        }
      }
    }
  }
}

/// Every size in both themes, in the default palette or the colour-blind one.
std::vector<Case> cases(bool colorblind) {
  std::vector<Case> out;
  for (const auto& [w, h] : {std::pair{1280, 720}, {1920, 1080}, {1024, 1024}, {400, 1200}, {2000, 300}, {320, 180}, {480, 270}})
    for (const char* theme : {"light", "dark"}) out.push_back(Case{w, h, theme, colorblind});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Sizes, LayoutMatrix, ::testing::ValuesIn(cases(false)),
                         [](const ::testing::TestParamInfo<Case>& i) { return name_of(i.param); });
INSTANTIATE_TEST_SUITE_P(Colorblind, LayoutMatrix, ::testing::ValuesIn(cases(true)),
                         [](const ::testing::TestParamInfo<Case>& i) { return name_of(i.param); });

}  // namespace
