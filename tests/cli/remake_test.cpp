// SPDX-License-Identifier: MIT
// `rotviz scene FIG.png` (issue 14): it prints the scene a figure recorded with its flags written
// in, and `rotviz scene fig.png | rotviz render - -o again.png` draws the same pixels.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

class Remake : public rotviz::test::TestFolder {
 protected:
  /// Renders with `args`, remakes through `rotviz scene … | rotviz render -` and compares pixels.
  void expect_remade(const std::vector<std::string>& args) {
    const fs::path fig = dir_ / "fig.png", again = dir_ / "again.png";
    std::vector<std::string> render{"render", "-o", fig.string()};
    render.insert(render.end(), args.begin(), args.end());
    const auto r = run_rotviz(render);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string pipe = std::string(ROTVIZ_BINARY) + " scene " + q(fig) + " | " + ROTVIZ_BINARY +
                             " render - -q -o " + q(again);
    ASSERT_EQ(std::system(pipe.c_str()), 0) << pipe << "\n" << run_rotviz({"scene", fig.string()}).out;
    EXPECT_EQ(rotviz::render::image::load_png(again), rotviz::render::image::load_png(fig)) << run_rotviz({"scene", fig.string()}).out;
    // No flags were needed the second time: `again` remakes to itself unchanged.
    EXPECT_EQ(run_rotviz({"scene", again.string()}).out, run_rotviz({"scene", fig.string()}).out);
  }
};

TEST_F(Remake, WithoutFlagsTheSceneIsPrintedAsWritten) {
  // A still, a staged animation's scene and the reference (each at its own full size: no flags).
  for (const char* name : {"cayley_rhombus.toml", "derivation.toml", "reference.toml"}) {
    const fs::directory_entry entry(fs::path(ROTVIZ_SCENES_DIR) / name);
    const fs::path fig = dir_ / "fig.png";
    ASSERT_EQ(run_rotviz({"render", entry.path().string(), "-o", fig.string(), "-q"}).exit_code, 0);
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto r = run_rotviz({"scene", fig.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, text) << entry.path();
  }
}

TEST_F(Remake, TheFlagsBecomeSceneKeysAndThePixelsAreTheSame) {
  const std::string s = ROTVIZ_SCENES_DIR;
  expect_remade({s + "/cayley_rhombus.toml", "--width", "320", "--height", "180", "--theme", "dark", "--matrix",
                 "0,-1,0; 1,0,0; 0,0,1", "--point", "0.7,0.2,0.4", "--no-labels"});
  expect_remade({s + "/reference.toml", "--width", "200", "--height", "150", "--supersample", "2", "--transparent",
                 "--colorblind", "--projection", "perspective", "--elevation", "12.5", "--azimuth", "-40",
                 "--no-overlay", "--body", "standard", "--euler", "zyx:10,20,30deg"});
  expect_remade({"--width", "240", "--height", "135", "--axis", "1,1,0", "--angle", "1.1rad"});  // the default scene
}

TEST_F(Remake, ThePanelRowsAndTheEulerAnglesAreKept) {
  // [overlay] rows survive the rewriting (the pixels of the panel would differ otherwise), and
  // --euler stays Euler angles, which the panel's euler row prints.
  const std::string s = ROTVIZ_SCENES_DIR;
  expect_remade({s + "/euler_axis.toml", "--width", "320", "--height", "180", "--euler", "ZYX:40,10,5"});
  const fs::path fig = dir_ / "fig.png";
  const auto out = run_rotviz({"scene", fig.string()}).out;
  EXPECT_NE(out.find("rows = [ \"matrix\", \"euler\", \"angle_axis\" ]"), std::string::npos) << out;
  EXPECT_NE(out.find("order = \"ZYX\""), std::string::npos) << out;
  EXPECT_NE(out.find("angles = [ 40.0, 10.0, 5.0 ]"), std::string::npos) << out;
  // --nearest-rotation: the projected matrix is written, and draws the same.
  expect_remade({"--width", "240", "--height", "135", "--matrix", "1.001,0,0; 0,1,0; 0,0,1", "--nearest-rotation"});
}

// Issue 11: the label font and the vectors' decoration are scene keys too ([style]
// label_typeface, vector_decoration), written by `rotviz scene` and read back to the same pixels.
TEST_F(Remake, TheLabelFontAndDecorationBecomeSceneKeys) {
  expect_remade({"--width", "320", "--height", "180", "--label-font", "Latin Modern Roman", "--vector-decoration", "arrow"});
  const fs::path fig = dir_ / "fig.png";
  ASSERT_EQ(run_rotviz({"render", "-q", "-o", fig.string(), "--width", "160", "--height", "90", "--label-font",
                        "Latin Modern Roman", "--vector-decoration", "bold"})
                .exit_code,
            0);
  const std::string scene = run_rotviz({"scene", fig.string()}).out;
  EXPECT_NE(scene.find("label_typeface = \"Latin Modern Roman\""), std::string::npos) << scene;
  EXPECT_NE(scene.find("vector_decoration = \"bold\""), std::string::npos) << scene;
}

// The default labels are STIX General italic: the same pixels as naming its italic file, other
// pixels than its upright file in the italic's place (upright letters), and than Latin Modern.
TEST_F(Remake, TheDefaultLabelsAreSetInStixItalic) {
  const auto draw = [&](const std::string& name, std::vector<std::string> extra) {
    const fs::path out = dir_ / (name + ".png");
    std::vector<std::string> args{"render", "-q", "--width", "640", "--height", "360", "--no-overlay", "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return rotviz::render::image::load_png(out);
  };
  const std::string stix = "/usr/share/fonts/opentype/stix/";
  const auto by_default = draw("default", {});
  EXPECT_EQ(by_default, draw("italic", {"--label-font", stix + "STIXGeneral-Italic.otf"}));
  EXPECT_NE(by_default, draw("upright", {"--label-font", stix + "STIXGeneral-Regular.otf"}));
  EXPECT_NE(by_default, draw("lm", {"--label-font", "Latin Modern Roman"}));
  EXPECT_EQ(draw("nolabels", {"--no-labels"}), draw("nolabels_lm", {"--no-labels", "--label-font", "Latin Modern Roman"}))
      << "the font changed something besides the labels";
}

// A thousandth of a degree about z: the remade matrix holds sin 0.001° (about 1.7e-5), a float
// below 0.1. toml++ 3.3.0's formatter takes log10 of such a float's width (undefined behaviour:
// UBSan aborts there in the asan preset); the one TOML writer (rotviz/app/scene/toml_writer.hpp)
// prints it exactly. (A quarter turn no longer reaches it: multiples of 90° are exact, cos 90° = 0.)
TEST_F(Remake, ATinySineIsWrittenAndReadBack) {
  expect_remade({"--width", "64", "--height", "48", "--axis", "0,0,1", "--angle", "0.001"});
  const auto out = run_rotviz({"scene", (dir_ / "fig.png").string()}).out;
  const auto row = out.find("matrix = [ ");
  ASSERT_NE(row, std::string::npos) << out;
  const std::string matrix = out.substr(row, out.find('\n', row) - row);
  EXPECT_NE(matrix.find("e-05"), std::string::npos) << "no float below 0.1 in the remade matrix: " << matrix;
}

TEST_F(Remake, ThePrintedSceneSaysWhichFlagsItHolds) {
  const fs::path fig = dir_ / "fig.png";
  ASSERT_EQ(run_rotviz({"render", "-o", fig.string(), "-q", "--width", "64", "--height", "48", "--theme", "dark"}).exit_code, 0);
  const auto r = run_rotviz({"scene", fig.string()});
  EXPECT_EQ(r.out.rfind("# The recorded scene with the flags --width=64 --height=48 --theme=dark written into it", 0), 0u)
      << r.out;
  EXPECT_NE(r.out.find("theme = \"dark\""), std::string::npos) << r.out;
  const auto recorded = run_rotviz({"scene", "--recorded", fig.string()});
  EXPECT_EQ(recorded.out.rfind("# The built-in default figure", 0), 0u) << recorded.out;
  EXPECT_NE(recorded.err.find("--theme=dark"), std::string::npos) << recorded.err;
}

TEST_F(Remake, AFileWithoutARecordedSceneIsAOneLineError) {
  const auto check = [](const rotviz::test::RunResult& r, const std::string& part) {
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.rfind("rotviz: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  };
  std::ofstream(dir_ / "text.png") << "not a png";
  check(run_rotviz({"scene", (dir_ / "text.png").string()}), "text.png: not a PNG, SVG or PDF file");
  rotviz::render::image::save_png(dir_ / "plain.png", rotviz::render::image::Image(4, 4));
  check(run_rotviz({"scene", (dir_ / "plain.png").string()}), "holds no rotviz:scene text chunk");
  check(run_rotviz({"scene", (dir_ / "missing.png").string()}), "missing.png: cannot read the figure");
  check(run_rotviz({"scene", dir_.string()}), "is a folder");
}

}  // namespace
