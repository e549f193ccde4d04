// SPDX-License-Identifier: MIT
// Issue 26: seams where the BSP cut a face, translucent or opaque. The gallery's size of the
// reference figure (480×270) as PDF, rasterised at 600 dpi by poppler (pdftoppm) and by
// Ghostscript, and the faint one- or two-pixel lines counted (seam_pixels.hpp): the opaque
// reference, its body translucent (D through translucent faces), and two translucent boxes
// crossing (the body and its ghost) with D through both.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "run_binary.hpp"
#include "seam_pixels.hpp"
#include "shell_tools.hpp"
#include "test_folder.hpp"

namespace rotviz::test {
namespace {

struct SeamCase {
  const char* name;
  const char* body;  // the [body] and [show] of the reference scene that make the case
  int poppler, gs;   // the most seam pixels allowed (see below)
};

class VectorSeams : public TestFolder, public ::testing::WithParamInterface<SeamCase> {};

TEST_P(VectorSeams, SeamCountsAt600DpiInPopplerAndGhostscript) {
  require_tool("pdftoppm", "poppler-utils");
  require_tool("gs", "ghostscript");
  std::string scene = slurp(fs::path(ROTVIZ_SCENES_DIR) / "reference.toml");
  const std::size_t body = scene.find("[body]");
  ASSERT_NE(body, std::string::npos);
  scene = scene.substr(0, body) + GetParam().body + "\n[camera]\nazimuth = 20\nelevation = 15\nprojection = \"orthographic\"\n";
  write("case.toml", scene);
  const auto r = run_rotviz({"render", (dir_ / "case.toml").string(), "--width", "480", "--height", "270", "-q", "-o",
                             (dir_ / "f.pdf").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(sh("pdftoppm -r 600 -singlefile " + q(dir_ / "f.pdf") + " " + q(dir_ / "poppler")).status, 0);
  ASSERT_EQ(sh("gs -q -dNOPAUSE -dBATCH -dSAFER -sDEVICE=ppmraw -r600 -dGraphicsAlphaBits=4 -dTextAlphaBits=4 -sOutputFile=" +
               q(dir_ / "gs.ppm") + " " + q(dir_ / "f.pdf")).status, 0);
  for (const char* raster : {"poppler.ppm", "gs.ppm"}) {
    const Rgb8 img = read_ppm((dir_ / raster).string());
    ASSERT_EQ(img.width, 3000) << raster;
    const int seams = seam_pixels(img);
    std::printf("%s %s: %d seam pixels at 600 dpi\n", GetParam().name, raster, seams);
    // Before issue 26 (a face's pieces filled as one path only when painted one after the
    // other) the cuts through D drew, poppler / Ghostscript: opaque 2209 / 2590, translucent
    // 3073 / 3796, crossing 7535 / 11381. Merged where the layering allows: 876 / 978, 2241 /
    // 2795, 7287 / 11071 — what is left are cuts of D that run through an item painted between
    // its pieces, or along a translucent one (about 40 single pixels are strokes' ends and
    // glyph corners on flat faces).
    // The limits are those counts and a quarter: a regression in the merging fails.
    EXPECT_LE(seams, std::string(raster) == "gs.ppm" ? GetParam().gs : GetParam().poppler) << GetParam().name << " " << raster;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, VectorSeams,
    ::testing::Values(SeamCase{"opaque", "[body]\nkind = \"reference_box\"\nopacity = 1.0\n[show]\nghost = false\nframe = false\npath = false\nprojections = false\nright_angle = false\n", 1095, 1223},
                      SeamCase{"translucent", "[body]\nkind = \"reference_box\"\nopacity = 0.3\n[show]\nghost = false\nframe = false\npath = false\nprojections = false\nright_angle = false\n", 2801, 3494},
                      SeamCase{"crossing", "[body]\nkind = \"reference_box\"\nopacity = 0.3\n[show]\nghost = true\nframe = false\npath = false\nprojections = false\nright_angle = false\n", 9109, 13839}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rotviz::test
