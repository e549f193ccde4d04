// SPDX-License-Identifier: MIT
// Animation goldens (issue 4): each animated scene of assets/scenes/ (one with an [animation]
// table) is animated by the built binary at the golden size, and
//   - its keyframes (first, middle, last) are compared pixel by pixel with
//     tests/golden/animations/<scene>/frame_NNNN.png, with the tolerance of the still goldens;
//   - every other frame is compared by its fingerprint with tests/golden/animations/<scene>.json.
// A fingerprint is the mean colour of each cell of a 16 × 9 grid (30 × 30 pixels at 480 × 270),
// per channel, in 8 bits. Not an exact hash of the pixels: llvmpipe's rounding differs between
// CPUs (see golden_test.cpp), which would break an exact hash on a CI machine of another kind,
// while a cell mean moves by less than a level. A moved, missing or recoloured element moves
// the means of its cells by far more than kCellTolerance.
//
// Goldens change only through scripts/update-goldens.sh, which runs this test with
// ROTVIZ_UPDATE_GOLDENS=1: then it writes the keyframes and fingerprints instead of comparing.
// On a failure the frames are kept in <build>/golden-failures/animations/<scene>/.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

// The golden run: the still goldens' size; fewer frames than a real run, so that CI stays quick
// and the fingerprints small, but the same scene and path (a staged scene at 10 frames/s).
const std::vector<std::string> kGoldenArgs{"--width", "480", "--height", "270", "-q"};
constexpr int kGoldenFrames = 24;
constexpr double kStagedFps = 10;
constexpr rotviz::render::image::CompareTolerance kKeyframeTolerance{6, 0.005};
constexpr int kGridX = 16, kGridY = 9;
constexpr int kCellTolerance = 3;  // levels of a cell's mean colour

bool update_mode() {
  const char* v = std::getenv("ROTVIZ_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct AnimatedScene {
  fs::path file;
  std::string name;
  bool staged;
};

std::vector<AnimatedScene> animated_scenes() {
  std::vector<AnimatedScene> out;
  for (const auto& e : fs::directory_iterator(ROTVIZ_SCENES_DIR)) {
    if (e.path().extension() != ".toml") continue;
    const std::string text = read_text(e.path());
    if (text.find("\n[animation]") == std::string::npos) continue;
    out.push_back({e.path(), e.path().stem().string(), text.find("[[animation.stages]]") != std::string::npos});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

/// The mean colour of each grid cell, RGB, one byte each, as hex.
std::string fingerprint(const rotviz::render::image::Image& image) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (int gy = 0; gy < kGridY; ++gy)
    for (int gx = 0; gx < kGridX; ++gx) {
      const int x0 = gx * image.width / kGridX, x1 = (gx + 1) * image.width / kGridX;
      const int y0 = gy * image.height / kGridY, y1 = (gy + 1) * image.height / kGridY;
      for (int c = 0; c < 3; ++c) {
        long sum = 0;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) sum += image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4 + c];
        const long n = static_cast<long>(x1 - x0) * (y1 - y0);
        const int mean = static_cast<int>((sum + n / 2) / n);
        out += kHex[mean >> 4];
        out += kHex[mean & 15];
      }
    }
  return out;
}

/// The largest difference between two fingerprints' cells (levels); a length mismatch is 255.
int fingerprint_distance(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return 255;
  int worst = 0;
  for (std::size_t i = 0; i + 1 < a.size(); i += 2)
    worst = std::max(worst, std::abs(std::stoi(a.substr(i, 2), nullptr, 16) - std::stoi(b.substr(i, 2), nullptr, 16)));
  return worst;
}

std::vector<std::string> golden_args(const AnimatedScene& s, const fs::path& out) {
  std::vector<std::string> args{"animate", s.file.string(), "-o", out.string()};
  args.insert(args.end(), kGoldenArgs.begin(), kGoldenArgs.end());
  if (s.staged) {
    args.insert(args.end(), {"--fps", std::to_string(static_cast<int>(kStagedFps))});
  } else {
    args.insert(args.end(), {"--frames-count", std::to_string(kGoldenFrames)});
  }
  return args;
}

TEST(AnimationGolden, EveryAnimatedSceneMatchesItsKeyframesAndFingerprints) {
  const auto scenes = animated_scenes();
  ASSERT_GE(scenes.size(), 6u) << "the section scenes and derivation/path_comparison are animated";
  const fs::path golden_root = fs::path(ROTVIZ_GOLDEN_DIR) / "animations";
  const fs::path work_root = fs::path(ROTVIZ_BUILD_DIR) / "golden-failures" / "animations";
  for (const AnimatedScene& s : scenes) {
    SCOPED_TRACE(s.name);
    const fs::path work = work_root / s.name;
    fs::remove_all(work);
    const auto r = run_rotviz(golden_args(s, work));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto manifest = nlohmann::json::parse(read_text(work / "manifest.json"));
    const int n = manifest["settings"]["frame_count"].get<int>();
    ASSERT_EQ(static_cast<int>(manifest["frames"].size()), n);
    const std::set<int> keyframes{0, n / 2, n - 1};

    const fs::path golden_dir = golden_root / s.name;
    const fs::path prints_file = golden_root / (s.name + ".json");
    if (update_mode()) {
      fs::remove_all(golden_dir);
      fs::create_directories(golden_dir);
      nlohmann::json prints{{"scene", s.name}, {"grid", {kGridX, kGridY}}, {"frame_count", n}, {"frames", nlohmann::json::object()}};
      for (const auto& f : manifest["frames"]) {
        const int k = f["index"].get<int>();
        const std::string file = f["file"].get<std::string>();
        if (keyframes.contains(k)) fs::copy_file(work / file, golden_dir / file);
        else prints["frames"][file] = fingerprint(rotviz::render::image::load_png(work / file));
      }
      std::ofstream(prints_file) << prints.dump(1) << "\n";
      fs::remove_all(work);
      continue;
    }

    ASSERT_TRUE(fs::exists(prints_file)) << "no fingerprints; run scripts/update-goldens.sh";
    const auto prints = nlohmann::json::parse(read_text(prints_file));
    ASSERT_EQ(prints["frame_count"].get<int>(), n) << "the golden run's frame count changed";
    int failures = 0;
    for (const auto& f : manifest["frames"]) {
      const int k = f["index"].get<int>();
      const std::string file = f["file"].get<std::string>();
      const auto actual = rotviz::render::image::load_png(work / file);
      if (keyframes.contains(k)) {
        const auto expected = rotviz::render::image::load_png(golden_dir / file);
        const auto result = rotviz::render::image::compare_images(expected, actual, kKeyframeTolerance);
        if (!result.within_tolerance) {
          ++failures;
          rotviz::render::image::save_png(work / (file + ".diff.png"),
                                   rotviz::render::image::make_diff_image(expected, actual, kKeyframeTolerance.max_delta));
          ADD_FAILURE() << file << ": " << result.pixels_over << " pixels differ by more than "
                        << kKeyframeTolerance.max_delta << " levels; see " << work.string();
        }
        continue;
      }
      ASSERT_TRUE(prints["frames"].contains(file)) << file << " has no fingerprint";
      const int d = fingerprint_distance(prints["frames"][file].get<std::string>(), fingerprint(actual));
      if (d > kCellTolerance) {
        ++failures;
        ADD_FAILURE() << file << ": a grid cell's mean colour moved by " << d << " levels (at most " << kCellTolerance
                      << "); see " << work.string();
      }
    }
    if (failures == 0) fs::remove_all(work);
  }
}

// The fingerprint sees what it must: a frame against its neighbour differs (the body moved), a
// frame against itself does not.
TEST(AnimationGolden, FingerprintsSeparateNeighbouringFrames) {
  const fs::path dir = fs::temp_directory_path() / ("rotviz_fingerprint_" + std::to_string(::getpid()));
  const auto r = run_rotviz({"animate", "-o", dir.string(), "--width", "480", "--height", "270", "-q", "--frames-count",
                             "24", "--frames", "10:12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = rotviz::render::image::load_png(dir / "frame_0010.png");
  const auto b = rotviz::render::image::load_png(dir / "frame_0011.png");
  EXPECT_EQ(fingerprint_distance(fingerprint(a), fingerprint(a)), 0);
  EXPECT_GT(fingerprint_distance(fingerprint(a), fingerprint(b)), kCellTolerance);
  fs::remove_all(dir);
}

}  // namespace
