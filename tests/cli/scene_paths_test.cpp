// SPDX-License-Identifier: MIT
// Paths a scene may touch (issue 5): a path in a scene (body.mesh) resolves against the scene's
// own folder and may not leave it — not by an absolute path, not by `..`, not through a symbolic
// link — unless it ends under a folder the command line allowed with --allow-path DIR (repeatable,
// on render and animate). Output paths come from the command line only. Each rule is run both
// ways: refused without the flag (exit 2, one line naming file:line: body.mesh), drawn with it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

class ScenePaths : public rotviz::test::TestFolder {
 protected:
  void SetUp() override {
    TestFolder::SetUp();
    write("scenes/inside.obj", kTriangle);
    write("meshes/outside.obj", kTriangle);  // beside the scene's folder, not in it
    write("mesh/decoy.obj", kTriangle);      // "mesh" is a prefix of "meshes" as text, not as a path
  }
  /// A scene in scenes/ whose body is `mesh` (as written in the file).
  fs::path scene_with_mesh(const std::string& mesh) const {
    return write("scenes/s.toml", "[body]\nmesh = \"" + mesh + "\"\n[output]\nwidth = 64\nheight = 36\n");
  }
  rotviz::test::RunResult render(const std::vector<std::string>& extra) const {
    std::vector<std::string> args{"render", "-q", (dir_ / "scenes/s.toml").string(), "-o", (dir_ / "out.png").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_rotviz(args);
  }
  /// Refused: exit 2, one line naming the key and the rule, no figure.
  void expect_refused(const rotviz::test::RunResult& r, const std::string& rule) const {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find((dir_ / "scenes/s.toml").string() + ":2: body.mesh: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(rule), std::string::npos) << "expected \"" << rule << "\" in: " << r.err;
    EXPECT_NE(r.err.find("--allow-path DIR"), std::string::npos) << "the message says how to allow it: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.png"));
  }
  /// Drawn: exit 0 and a figure with the mesh as its body.
  void expect_drawn(const rotviz::test::RunResult& r) {
    EXPECT_EQ(r.exit_code, 0) << r.err;
    ASSERT_TRUE(fs::exists(dir_ / "out.png"));
    EXPECT_EQ(rotviz::render::image::load_png(dir_ / "out.png").width, 64);
    fs::remove(dir_ / "out.png");
  }
  std::string meshes() const { return (dir_ / "meshes").string(); }
};

TEST_F(ScenePaths, InsideTheScenesFolderIsAllowed) {
  scene_with_mesh("inside.obj");
  expect_drawn(render({}));
  fs::create_directories(dir_ / "scenes/sub");
  scene_with_mesh("sub/../inside.obj");  // `..` that stays inside
  expect_drawn(render({}));
  scene_with_mesh("./inside.obj");
  expect_drawn(render({}));
}

TEST_F(ScenePaths, AbsolutePathIsRefusedUnlessUnderAnAllowedFolder) {
  scene_with_mesh((dir_ / "meshes/outside.obj").string());
  expect_refused(render({}), "is absolute; paths in a scene are relative to its folder");
  expect_drawn(render({"--allow-path", meshes()}));
  // Another folder does not allow it, nor does one whose name is a prefix of it as text.
  expect_refused(render({"--allow-path", (dir_ / "mesh").string()}), "is absolute");
  // Allowing the scene's own folder does not allow an absolute path elsewhere.
  expect_refused(render({"--allow-path", (dir_ / "scenes").string()}), "is absolute");
  // An absolute path into the scene's own folder is still absolute: only an allowed folder admits it.
  scene_with_mesh((dir_ / "scenes/inside.obj").string());
  expect_refused(render({}), "is absolute");
}

TEST_F(ScenePaths, DotDotOutOfTheFolderIsRefusedUnlessItEndsUnderAnAllowedFolder) {
  scene_with_mesh("../meshes/outside.obj");
  expect_refused(render({}), "\"../meshes/outside.obj\" leads out of the scene's folder " +
                                 fs::canonical(dir_ / "scenes").string());
  expect_drawn(render({"--allow-path", meshes()}));
  expect_drawn(render({"--allow-path", dir_.string()}));  // a folder above it allows it too
  expect_refused(render({"--allow-path", (dir_ / "mesh").string()}), "leads out of the scene's folder");
  // A relative --allow-path is relative to the working directory, as any command-line path.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  expect_drawn(render({"--allow-path", "meshes"}));
  fs::current_path(cwd);
}

TEST_F(ScenePaths, SymbolicLinkOutOfTheFolderIsRefusedUnlessItEndsUnderAnAllowedFolder) {
  fs::create_symlink(dir_ / "meshes/outside.obj", dir_ / "scenes/link.obj");
  scene_with_mesh("link.obj");
  expect_refused(render({}), "\"link.obj\" leads out of the scene's folder");
  expect_drawn(render({"--allow-path", meshes()}));
  // A linked folder, too.
  fs::create_directory_symlink(dir_ / "meshes", dir_ / "scenes/linked");
  scene_with_mesh("linked/outside.obj");
  expect_refused(render({}), "\"linked/outside.obj\" leads out of the scene's folder");
  expect_drawn(render({"--allow-path", meshes()}));
  // A link that stays inside is fine.
  fs::create_symlink(dir_ / "scenes/inside.obj", dir_ / "scenes/alias.obj");
  scene_with_mesh("alias.obj");
  expect_drawn(render({}));
}

TEST_F(ScenePaths, AllowPathIsRepeatableAndLeavesTheSceneArgumentAScene) {
  write("more/extra.obj", kTriangle);
  scene_with_mesh("../more/extra.obj");
  // The flag before the scene: one DIR per --allow-path, the scene stays the scene.
  const auto r = run_rotviz({"render", "-q", "--allow-path", meshes(), "--allow-path", (dir_ / "more").string(),
                             (dir_ / "scenes/s.toml").string(), "-o", (dir_ / "out.png").string()});
  expect_drawn(r);
  expect_refused(render({"--allow-path", meshes()}), "leads out of the scene's folder");
}

TEST_F(ScenePaths, AnimateTakesAllowPathToo) {
  scene_with_mesh("../meshes/outside.obj");
  const fs::path out = dir_ / "frames";
  const auto refused = run_rotviz({"animate", "-q", (dir_ / "scenes/s.toml").string(), "-o", out.string(),
                                   "--frames-count", "1"});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("leads out of the scene's folder"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out));
  const auto allowed = run_rotviz({"animate", "-q", (dir_ / "scenes/s.toml").string(), "-o", out.string(),
                                   "--frames-count", "1", "--allow-path", meshes()});
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_TRUE(fs::exists(out / "frame_0000.png"));
}

TEST_F(ScenePaths, AnMtllibLineOfAMeshOpensNothing) {
  // The mesh is parsed from memory: its material library, here a FIFO outside the scene's folder
  // that would block whoever opened it, is never opened.
  const fs::path fifo = dir_ / "meshes/evil.mtl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  write("scenes/inside.obj", std::string("mtllib ../meshes/evil.mtl\nusemtl x\n") + kTriangle);
  scene_with_mesh("inside.obj");
  expect_drawn(render({}));
}

TEST_F(ScenePaths, TheFigureGoesWhereTheCommandLineSaysAndNowhereElse) {
  scene_with_mesh("inside.obj");
  expect_drawn(render({}));
  // Only the inputs are in the scene's folder; nothing was written beside them.
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "scenes")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"inside.obj", "s.toml"}));
}

}  // namespace
