// SPDX-License-Identifier: MIT
// The GL context's two APIs through `rotviz render` (issue 19): on llvmpipe EGL and OSMesa draw
// byte-identical pixels for every shipped scene and the built-in default; with EGL made
// unavailable (no EGL vendor for glvnd), `--gl auto` falls back to OSMesa and `--gl egl` fails
// with one line and no file; a bad ROTVIZ_GL is one line too.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

const std::string kNoEglVendor = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent";

class GlContextCli : public rotviz::test::TestFolder {
 protected:
  /// `scene` (empty: the built-in default) drawn with `--gl api` into NAME.png, decoded.
  rotviz::render::image::Image draw(const std::string& scene, const std::string& api, const std::string& name,
                             const std::vector<std::string>& env = {}) {
    const fs::path out = dir_ / (name + ".png");
    std::vector<std::string> args{"render"};
    if (!scene.empty()) args.push_back(scene);
    for (const char* a : {"-q", "--width", "320", "--height", "180", "--gl"}) args.emplace_back(a);
    args.push_back(api);
    args.push_back("-o");
    args.push_back(out.string());
    const auto r = run_rotviz(args, env);
    EXPECT_EQ(r.exit_code, 0) << scene << " --gl " << api << ": " << r.err;
    return r.exit_code == 0 ? rotviz::render::image::load_png(out) : rotviz::render::image::Image{};
  }
};

TEST_F(GlContextCli, EglAndOsmesaDrawTheSamePixelsForEveryScene) {
  std::vector<std::string> scenes{""};
  for (const auto& entry : fs::directory_iterator(ROTVIZ_SCENES_DIR))
    if (entry.path().extension() == ".toml") scenes.push_back(entry.path().string());
  ASSERT_GT(scenes.size(), 5u);
  for (const std::string& scene : scenes) {
    const std::string name = scene.empty() ? "default" : fs::path(scene).stem().string();
    const auto egl = draw(scene, "egl", name + "_egl");
    const auto osmesa = draw(scene, "osmesa", name + "_osmesa");
    ASSERT_GT(egl.width, 0) << name;
    EXPECT_TRUE(egl == osmesa) << name << ": EGL and OSMesa pixels differ";
  }
}

TEST_F(GlContextCli, WithoutEglAutoFallsBackToOsmesaAndEglFailsInOneLine) {
  const auto fallback = draw("", "auto", "auto", {kNoEglVendor});
  const auto osmesa = draw("", "osmesa", "osmesa");
  ASSERT_GT(fallback.width, 0);
  EXPECT_TRUE(fallback == osmesa);

  const fs::path out = dir_ / "egl.png";
  const auto r = run_rotviz({"render", "-q", "--width", "64", "--height", "36", "--gl", "egl", "-o", out.string()},
                            {kNoEglVendor});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("EGL"), std::string::npos) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The same through the environment.
  const auto env = run_rotviz({"render", "-q", "--width", "64", "--height", "36", "-o", out.string()},
                              {kNoEglVendor, "ROTVIZ_GL=egl"});
  EXPECT_NE(env.exit_code, 0);
  EXPECT_EQ(env.err, r.err);
}

// The context is made on another thread while the scene is read (EarlyGlSession): a bad scene
// is still what a run with a failing context reports, and as bad input, not the context's error.
TEST_F(GlContextCli, ABadSceneIsReportedBeforeAContextThatFails) {
  const fs::path scene = dir_ / "bad.toml";
  std::FILE* f = std::fopen(scene.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("[rotation]\naxis = [0, 0, 1]\nangle_deg = \"ninety\"\n", f);
  std::fclose(f);
  const fs::path out = dir_ / "bad.png";
  const auto r = run_rotviz({"render", scene.string(), "-q", "--gl", "egl", "-o", out.string()}, {kNoEglVendor});
  EXPECT_EQ(r.exit_code, 2) << r.err;  // kExitBadInput
  EXPECT_NE(r.err.find("bad.toml"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("EGL"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(GlContextCli, ABadRotvizGlIsOneLine) {
  const fs::path out = dir_ / "x.png";
  const auto r = run_rotviz({"render", "-q", "--width", "64", "--height", "36", "-o", out.string()}, {"ROTVIZ_GL=vulkan"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("ROTVIZ_GL=vulkan"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
