// SPDX-License-Identifier: MIT
// `rotviz render` with scene files, as a user runs it: every shipped scene renders and records
// itself in the PNG; every class of bad scene is a compiler-like error (file:line: key), exit
// code 2, and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

class SceneCli : public rotviz::test::TestFolder {
 protected:
  /// Nothing but the inputs in the folder: no figure, no temporary file.
  void expect_no_output() const {
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      EXPECT_NE(entry.path().extension(), ".png") << entry.path();
      EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }
  }
};

TEST_F(SceneCli, EveryShippedSceneRendersAndRecordsItself) {
  for (const auto& entry : fs::directory_iterator(ROTVIZ_SCENES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    const fs::path out = dir_ / (entry.path().stem().string() + ".png");
    const auto r = run_rotviz({"render", entry.path().string(), "-o", out.string(), "--width", "320", "--height", "180"});
    ASSERT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    const auto bytes = rotviz::render::image::read_file_bytes(out);
    const auto image = rotviz::render::image::decode_png(bytes);
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 180);
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto chunks = rotviz::render::image::read_png_text(bytes);
    const auto* scene = rotviz::render::image::find_png_text(chunks, "rotviz:scene");
    ASSERT_NE(scene, nullptr);
    EXPECT_EQ(scene->value, text);
    ASSERT_NE(rotviz::render::image::find_png_text(chunks, "Software"), nullptr);
    // Its alt text (issue 11): the rotation, in words.
    const auto* alt = rotviz::render::image::find_png_text(chunks, "Description");
    ASSERT_NE(alt, nullptr) << entry.path();
    EXPECT_NE(alt->value.find("about the axis omega"), std::string::npos) << entry.path() << ": " << alt->value;
  }
}

TEST_F(SceneCli, SeveralScenesInOneCallGoIntoTheFolder) {
  const auto a = write("a.toml", "[rotation]\naxis = [0, 0, 1]\nangle = 90\n[output]\nwidth = 160\nheight = 90\n");
  const auto b = write("b.toml", "[rotation]\nquaternion = [1, 0, 0, 0]\n[output]\nwidth = 160\nheight = 90\n");
  const auto r = run_rotviz({"render", a.string(), b.string(), "-o", dir_.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "a.png"));
  EXPECT_TRUE(fs::exists(dir_ / "b.png"));
}

struct BadScene {
  const char* text;
  const char* message;  ///< expected in the one-line error, after "bad.toml:"
};

TEST_F(SceneCli, BadScenesAreCompilerLikeErrors) {
  const std::vector<BadScene> cases{
      {"[rotation\naxis = [0,0,1]\n", "bad.toml:1: "},                                   // malformed TOML
      {"[camera]\nazimut = 20\n", "bad.toml:2: unknown key \"azimut\" in [camera]"},   // a typo
      {"colour = 1\n", "bad.toml:1: unknown key \"colour\" in the scene"},
      {"[camera]\nazimuth = \"left\"\n", "bad.toml:2: camera.azimuth: expected a number, got a string"},
      {"[camera]\nelevation = 100\n", "bad.toml:2: camera.elevation: must be in [-90, 90], got 100"},
      {"[camera]\nazimuth = nan\n", "bad.toml:2: camera.azimuth: must be finite"},
      {"[output]\nwidth = 0\n", "bad.toml:2: output.width: must be in [1, 8192], got 0"},
      {"[output]\nwidth = 9000\n", "bad.toml:2: output.width: must be in [1, 8192], got 9000"},
      {"[output]\nwidth = 4000\nsupersample = 4\n", "output.supersample: width and height × supersample must be at most 8192"},
      {"[output]\nwidth = 1.5\n", "bad.toml:2: output.width: expected an integer, got a number"},
      {"[style]\ntheme = \"sepia\"\n", "bad.toml:2: style.theme: unknown value \"sepia\" (one of: light, dark)"},
      {"[show]\naxis = 1\n", "bad.toml:2: show.axis: expected true or false, got an integer"},
      {"[rotation]\nmatrix = [1,0,0, 0,1,0, 0,0,-1]\n", "bad.toml:2: rotation.matrix: not a rotation (det = -1.000"},
      {"[rotation]\nmatrix = [[1,0,0],[0,1,0],[0,0,2]]\n", "rotation.matrix: not a rotation (det = 2.000"},
      {"[rotation]\nmatrix = [[1,0,0],[0,1,0],[0,0,0]]\n", "rotation.matrix: not a rotation (det = 0.000"},
      {"[rotation]\nmatrix = [1,0,0]\n", "bad.toml:2: rotation.matrix: expected 9 numbers, got 3"},
      {"[rotation]\naxis = [0,0,0]\nangle = 30\n", "bad.toml:2: rotation.axis: axis is the zero vector"},
      {"[rotation]\naxis = [0,0,1]\n", "rotation.axis: needs rotation.angle"},
      {"[rotation]\naxis = [0,0,1]\nangle = \"30grad\"\n", "bad.toml:3: rotation.angle: unknown angle unit \"grad\""},
      {"[rotation]\naxis = [0,0,1]\nangle = 30\ngibbs = [0,0,1]\n", "rotation.gibbs: the rotation is already given by rotation.axis"},
      {"[rotation]\nquaternion = [0,0,0,0]\n", "bad.toml:2: rotation.quaternion: quaternion is zero"},
      {"[rotation]\neuler = { order = \"XXZ\", angles = [1,2,3] }\n", "rotation.euler: unknown Euler order \"XXZ\""},
      {"[rotation]\n", "rotation.matrix: no rotation given"},
      {"point = [1, 2]\n", "bad.toml:1: point: expected 3 numbers, got 2"},
      {"point = [1, 2, 1e999]\n", "bad.toml:1: "},  // TOML rejects an out-of-range float itself
      {"[body]\nmesh = \"/etc/passwd\"\n", "body.mesh: \"/etc/passwd\" is absolute"},
      {"[body]\nmesh = \"../outside.obj\"\n", "body.mesh: \"../outside.obj\" leads out of the scene's folder"},
      {"[body]\nmesh = \"link.obj\"\n", "body.mesh: \"link.obj\" leads out of the scene's folder"},
      {"[body]\nmesh = \"missing.obj\"\n", "body.mesh: no such mesh file"},
      {"[body]\nmesh = \"empty.obj\"\n", "has no triangles"},
      {"[body]\nmesh = \"absurd.obj\"\n", "has a face with vertex index 99 but only 3 vertices"},
      {"[body]\nopacity = 0\n", "bad.toml:2: body.opacity: must be in [0.01, 1], got 0"},
      {"[overlay]\nscale = 1\nrows = [\"matrix\", \"rhombuss\"]\n",
       "bad.toml:3: overlay.rows: unknown row \"rhombuss\" (one of: matrix, angle_axis, gibbs, residual, rhombus, "
       "eigenvectors, euler, tan_half)"},
      {"[overlay]\nrows = [\"gibbs\", \"gibbs\"]\n", "bad.toml:2: overlay.rows: \"gibbs\" is listed twice"},
      {"[overlay]\nrows = []\n", "bad.toml:2: overlay.rows: is empty"},
      {"[overlay]\nrows = \"matrix\"\n", "bad.toml:2: overlay.rows: expected an array"},
      {"[overlay]\nrows = [1]\n", "bad.toml:2: overlay.rows"},
  };
  write("empty.obj", "# no faces\nv 0 0 0\n");
  write("absurd.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
  // A symbolic link inside the folder that points out of it.
  const fs::path outside = dir_.parent_path() / ("rotviz_outside_" + std::to_string(::getpid()) + ".obj");
  std::ofstream(outside) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  fs::create_symlink(outside, dir_ / "link.obj");
  for (const auto& c : cases) {
    const auto scene = write("bad.toml", c.text);
    const auto r = run_rotviz({"render", scene.string(), "-o", (dir_ / "out.png").string()});
    EXPECT_EQ(r.exit_code, 2) << c.text << " → " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    expect_no_output();
  }
  fs::remove(outside);
}

TEST_F(SceneCli, BadFilesAndFlags) {
  const auto binary = write("binary.toml", std::string("\x89PNG\r\n\x1a\n\0\0", 10));
  const auto good = write("good.toml", "[rotation]\naxis = [0,0,1]\nangle = 30\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"render", (dir_ / "nope.toml").string()}, "cannot open the scene file"},
      {{"render", binary.string()}, "is a binary file"},
      {{"render", dir_.string()}, "is a directory"},
      {{"render", good.string(), "-o", (dir_ / "no_such_dir" / "x.png").string()}, "does not exist"},
      {{"render", good.string(), "--width", "0"}, "--width: must be in 1..8192, got 0"},
      {{"render", good.string(), "--height", "8193"}, "--height: must be in 1..8192"},
      {{"render", good.string(), "--matrix", "1,0,0,0,1,0,0,0,-1"}, "--matrix: not a rotation (det = -1.000"},
      {{"render", good.string(), "--theme", "sepia"}, "--theme: unknown theme \"sepia\""},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 2) << message << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "expected \"" << message << "\" in: " << r.err;
    expect_no_output();
  }
}

TEST_F(SceneCli, UnwritableOutputIsAnEnvironmentFailure) {
  if (::geteuid() == 0) {
    // root writes anywhere; /proc is not writable even for root.
    const auto r = run_rotviz({"render", "--width", "64", "--height", "36", "-o", "/proc/rotviz.png"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    return;
  }
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = run_rotviz({"render", "--width", "64", "--height", "36", "-o", (dir_ / "x.png").string()});
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

}  // namespace

namespace {

// The built-in default records a scene text too, and that text renders the same figure.
TEST_F(SceneCli, TheDefaultFigureRecordsASceneThatRemakesIt) {
  const fs::path first = dir_ / "default.png";
  ASSERT_EQ(run_rotviz({"render", "-q", "--width", "160", "--height", "90", "-o", first.string()}).exit_code, 0);
  const auto bytes = rotviz::render::image::read_file_bytes(first);
  const auto chunks = rotviz::render::image::read_png_text(bytes);
  const auto* scene = rotviz::render::image::find_png_text(chunks, "rotviz:scene");
  ASSERT_NE(scene, nullptr);
  const fs::path again = dir_ / "again.png";
  const auto file = write("recorded.toml", scene->value);
  const auto r = run_rotviz({"render", file.string(), "-q", "--width", "160", "--height", "90", "-o", again.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(rotviz::render::image::load_png(first), rotviz::render::image::load_png(again));
}

}  // namespace
