// SPDX-License-Identifier: MIT
// Golden images: each scene of assets/scenes/ rendered by the built binary at the golden size and
// compared, decoded pixel by decoded pixel, with tests/golden/<scene>.png. Goldens change only
// through scripts/update-goldens.sh, never through a test run. On a failure the actual image,
// the expected one and a diff image are written to <build>/golden-failures/.
#include <gtest/gtest.h>

#include <filesystem>

#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

// The golden size: 480×270 keeps each golden at a few tens of KB (issue 3) and every element of
// the figure still several pixels wide. scripts/update-goldens.sh uses the same numbers.
const std::vector<std::string> kGoldenSize{"--width", "480", "--height", "270"};

// Tolerance when pixels are not identical. llvmpipe's approximate rcp/rsqrt differ between CPU
// vendors and vector widths (DESIGN.md), which moves anti-aliased edge and blended pixels by a
// few levels: 6 levels per channel is 2.4 % of the range, invisible, but any real change of
// colour, lighting or geometry exceeds it. 0.5 % of the pixels is ~650 pixels at 480×270, about
// the edge pixels of one arrow: a moved or missing element covers more than that.
constexpr rotviz::render::image::CompareTolerance kTolerance{6, 0.005};

fs::path render_scene(const fs::path& scene, const fs::path& out, const std::vector<std::string>& env = {}) {
  std::vector<std::string> args{"render", scene.string(), "-q", "-o", out.string()};
  args.insert(args.end(), kGoldenSize.begin(), kGoldenSize.end());
  const auto r = run_rotviz(args, env);
  EXPECT_EQ(r.exit_code, 0) << scene << ": " << r.err;
  return out;
}

std::vector<fs::path> scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(ROTVIZ_SCENES_DIR))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Golden, EverySceneHasAGolden) {
  for (const auto& scene : scenes()) {
    EXPECT_TRUE(fs::exists(fs::path(ROTVIZ_GOLDEN_DIR) / (scene.stem().string() + ".png")))
        << scene << " has no golden; run scripts/update-goldens.sh";
  }
}

TEST(Golden, ScenesMatchTheirGoldens) {
  const fs::path failures = fs::path(ROTVIZ_BUILD_DIR) / "golden-failures";
  fs::create_directories(failures);
  for (const auto& scene : scenes()) {
    const std::string name = scene.stem().string();
    const fs::path golden = fs::path(ROTVIZ_GOLDEN_DIR) / (name + ".png");
    if (!fs::exists(golden)) continue;  // reported by EverySceneHasAGolden
    const fs::path actual_path = render_scene(scene, failures / (name + ".actual.png"));
    const auto expected = rotviz::render::image::load_png(golden);
    const auto actual = rotviz::render::image::load_png(actual_path);
    ASSERT_EQ(actual.width, expected.width) << name;
    ASSERT_EQ(actual.height, expected.height) << name;
    const auto result = rotviz::render::image::compare_images(expected, actual, kTolerance);
    if (result.within_tolerance) {
      fs::remove(actual_path);
      continue;
    }
    fs::copy_file(golden, failures / (name + ".expected.png"), fs::copy_options::overwrite_existing);
    rotviz::render::image::save_png(failures / (name + ".diff.png"),
                             rotviz::render::image::make_diff_image(expected, actual, kTolerance.max_delta));
    ADD_FAILURE() << name << ": " << result.pixels_over << " pixels (" << 100 * result.share
                  << " %) differ by more than " << kTolerance.max_delta << " levels (largest " << result.max_delta_seen
                  << "); see " << failures.string() << "/" << name << ".{actual,expected,diff}.png";
  }
}

// Determinism: the same scene twice, and with 1 and 2 llvmpipe threads, gives identical pixels.
TEST(Golden, RenderingIsDeterministic) {
  const fs::path dir = fs::temp_directory_path() / ("rotviz_determinism_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path scene = fs::path(ROTVIZ_SCENES_DIR) / "rodrigues.toml";
  const auto a = rotviz::render::image::load_png(render_scene(scene, dir / "a.png"));
  const auto b = rotviz::render::image::load_png(render_scene(scene, dir / "b.png"));
  const auto one = rotviz::render::image::load_png(render_scene(scene, dir / "one.png", {"LP_NUM_THREADS=1"}));
  const auto two = rotviz::render::image::load_png(render_scene(scene, dir / "two.png", {"LP_NUM_THREADS=2"}));
  EXPECT_TRUE(rotviz::render::image::compare_images(a, b).identical);
  EXPECT_TRUE(rotviz::render::image::compare_images(one, two).identical);
  EXPECT_TRUE(rotviz::render::image::compare_images(a, one).identical);
  fs::remove_all(dir);
}

}  // namespace
