// SPDX-License-Identifier: MIT
// Issue 22, vector parity: the point spheres and the arrowheads look the same in the PNG and in
// the PDF. The reference figure is drawn both ways at 1280×720 and the PDF rasterised by poppler
// at 96 dpi (1 px = 1 px); around P₀ (v₀'s tip, its head and sphere), P₁ (d⁻'s head and the
// sphere at v₁'s tip) and d⁻ the inked pixels — the coloured ones — must agree in mean colour
// and in area. Lit tubes against flat strokes failed it: d⁻'s ink was (114, 39, 137) in the PNG
// against (138, 53, 165) in the PDF.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "rotviz/render/image/png.hpp"
#include "run_binary.hpp"
#include "shell_tools.hpp"
#include "test_folder.hpp"

namespace rotviz::test {
namespace {

struct Ink {
  int pixels = 0;
  double r = 0, g = 0, b = 0;  ///< mean colour of the inked pixels
};

/// The coloured pixels (chroma max − min > 25 and > 30 % of max: not white, grey, black, the
/// box's beige or D's pale blue, but the dark line colours too) of the 21 × 21 crop centred on (x, y).
Ink ink_around(const render::image::Image& image, int x, int y) {
  Ink ink;
  for (int yy = y - 10; yy <= y + 10; ++yy)
    for (int xx = x - 10; xx <= x + 10; ++xx) {
      if (xx < 0 || yy < 0 || xx >= image.width || yy >= image.height) continue;
      const std::uint8_t* p = image.pixel(xx, yy);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (hi - lo <= 25 || hi - lo <= 0.3 * hi) continue;
      ++ink.pixels;
      ink.r += p[0], ink.g += p[1], ink.b += p[2];
    }
  if (ink.pixels > 0) ink.r /= ink.pixels, ink.g /= ink.pixels, ink.b /= ink.pixels;
  return ink;
}

class PngPdfElements : public TestFolder {};

TEST_F(PngPdfElements, PointSpheresAndArrowheadsAgree) {
  require_tool("pdftoppm", "poppler-utils");
  const std::string scene = std::string(ROTVIZ_SCENES_DIR) + "/reference.toml";
  const fs::path png = dir_ / "ref.png", pdf = dir_ / "ref.pdf", layout = dir_ / "ref.json";
  ASSERT_EQ(run_rotviz({"render", scene, "-q", "-o", png.string(), "--layout", layout.string()}).exit_code, 0);
  ASSERT_EQ(run_rotviz({"render", scene, "-q", "-o", pdf.string()}).exit_code, 0);
  ASSERT_EQ(sh("pdftoppm -r 96 -png -singlefile " + q(pdf) + " " + q(dir_ / "pdf")).status, 0);
  const render::image::Image a = render::image::load_png(png), b = render::image::load_png(dir_ / "pdf.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  std::ifstream in(layout);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::map<std::string, nlohmann::json> anchor;
  for (const auto& l : j["labels"]) anchor[l["text"]] = l["anchor"];
  for (const char* at : {"v₀", "v₁", "d⁻"}) {
    ASSERT_TRUE(anchor.count(at)) << at;
    const int x = static_cast<int>(std::lround(anchor[at][0].get<double>()));
    const int y = static_cast<int>(std::lround(anchor[at][1].get<double>()));
    const Ink p = ink_around(a, x, y), v = ink_around(b, x, y);
    SCOPED_TRACE(std::string("around ") + at + ": PNG ink " + std::to_string(p.pixels) + " px (" + std::to_string(p.r) +
                 ", " + std::to_string(p.g) + ", " + std::to_string(p.b) + "), PDF " + std::to_string(v.pixels) + " px (" +
                 std::to_string(v.r) + ", " + std::to_string(v.g) + ", " + std::to_string(v.b) + ")");
    ASSERT_GT(v.pixels, 20);
    EXPECT_NEAR(p.pixels, v.pixels, 0.25 * v.pixels);  // the sphere and the head as large
    // … and of one colour: the antialiased rims (4× MSAA against poppler's coverage) move a dark
    // line colour's mean by up to ~12 levels; lit tubes against flat strokes differed by 24 and more.
    EXPECT_NEAR(p.r, v.r, 16.0);
    EXPECT_NEAR(p.g, v.g, 16.0);
    EXPECT_NEAR(p.b, v.b, 16.0);
  }
}

}  // namespace
}  // namespace rotviz::test
