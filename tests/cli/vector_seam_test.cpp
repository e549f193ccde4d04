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
    // 3073 / 3796, crossing 7535 / 11381. Merged into the face's first piece where the layering
    // allowed: 1037 / 1027, 2378 / 2751, 6975 / 10069. Now (what stayed merges into the piece
    // it shares a cut with, cut along whole faces' outlines, translucent ones too, each fill
    // written as the loops around its pieces): 345 / 226, 539 / 470, 3562 / 5387 — in the opaque
    // and translucent figures no cut through D shows (what is counted is single pixels at glyph
    // corners, strokes' ends and along one translucent edge); in the crossing boxes D and the boxes' faces are cut where
    // translucent layers truly interleave (a piece of D behind a face, its neighbour in front),
    // which no painting order of separate paths can join. Without what opaque items painted
    // later cover entirely (drop_hidden: D's pieces behind the opaque body, its hidden strokes,
    // edge-on slivers), whose edges showed through the anti-aliasing of the faces over them:
    // 310 / 223, 410 / 288, 2229 / 4047. What is left in the crossing boxes is the boxes' own
    // interleaving (without D and the lines: 1563 / 3044; docs/guide/vector-output.md).
    // The limits are those counts and a quarter: a regression in the merging fails.
    EXPECT_LE(seams, std::string(raster) == "gs.ppm" ? GetParam().gs : GetParam().poppler) << GetParam().name << " " << raster;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, VectorSeams,
    ::testing::Values(SeamCase{"opaque", "[body]\nkind = \"reference_box\"\nopacity = 1.0\n[show]\nghost = false\nframe = false\npath = false\nprojections = false\nright_angle = false\n", 388, 279},
                      SeamCase{"translucent", "[body]\nkind = \"reference_box\"\nopacity = 0.3\n[show]\nghost = false\nframe = false\npath = false\nprojections = false\nright_angle = false\n", 513, 360},
                      SeamCase{"crossing", "[body]\nkind = \"reference_box\"\nopacity = 0.3\n[show]\nghost = true\nframe = false\npath = false\nprojections = false\nright_angle = false\n", 2786, 5059}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rotviz::test
