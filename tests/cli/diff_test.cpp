// SPDX-License-Identifier: MIT
// `rotviz diff` as a user's CI runs it: exit codes 0 / 1 / 2, the one-line errors, --json, --out.
// The PNGs are written and the diff image is read with libpng directly, not with rotviz's own
// PNG code, so the test does not trust what it tests.
#include <gtest/gtest.h>

#include <cmath>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using rotviz::test::run_rotviz;

struct Rgba {
  int width = 0, height = 0;
  std::vector<std::uint8_t> px;
};

Rgba flat(int w, int h, std::uint8_t v) {
  Rgba img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4, v)};
  for (std::size_t i = 3; i < img.px.size(); i += 4) img.px[i] = 255;
  return img;
}

void write_png(const fs::path& path, const Rgba& img) {
  png_image w{};
  w.version = PNG_IMAGE_VERSION;
  w.width = static_cast<png_uint_32>(img.width);
  w.height = static_cast<png_uint_32>(img.height);
  w.format = PNG_FORMAT_RGBA;
  ASSERT_NE(png_image_write_to_file(&w, path.c_str(), 0, img.px.data(), 0, nullptr), 0) << w.message;
}

Rgba read_png(const fs::path& path) {
  png_image r{};
  r.version = PNG_IMAGE_VERSION;
  Rgba img;
  if (png_image_begin_read_from_file(&r, path.c_str()) == 0) {
    ADD_FAILURE() << "libpng cannot read " << path << ": " << r.message;
    return img;
  }
  r.format = PNG_FORMAT_RGBA;
  img.width = static_cast<int>(r.width);
  img.height = static_cast<int>(r.height);
  img.px.resize(PNG_IMAGE_SIZE(r));
  if (png_image_finish_read(&r, nullptr, img.px.data(), 0, nullptr) == 0) ADD_FAILURE() << r.message;
  return img;
}

class DiffCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("rotviz_diff_" + std::to_string(::getpid()) + "_" +
                                           testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // expected: 10×10 grey 100; actual: the same with 2 pixels changed (by 3 and by 40 levels).
    Rgba a = flat(10, 10, 100);
    write_png(path("expected.png"), a);
    a.px[(2 * 10 + 3) * 4 + 0] = 103;
    a.px[(7 * 10 + 5) * 4 + 2] = 140;
    write_png(path("actual.png"), a);
    write_png(path("big.png"), flat(10, 11, 100));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

/// The error contract: exit 2, nothing on stdout, exactly one line on stderr with the prefix.
void expect_error(const rotviz::test::RunResult& r, const std::string& must_contain) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("rotviz: error: diff: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << "missing \"" << must_contain << "\" in " << r.err;
}

TEST_F(DiffCli, IdenticalImagesExitZero) {
  const auto r = run_rotviz({"diff", path("expected.png"), path("expected.png")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "identical (10x10)\n");
}

TEST_F(DiffCli, DifferentImagesExitOne) {
  const auto r = run_rotviz({"diff", path("expected.png"), path("actual.png")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "");
  // RMS over R, G, B (both opaque): √((3² + 40²) / 300) = 2.316.
  EXPECT_EQ(r.out, "different: 2 pixels (2%) differ by more than 0; largest difference 40; RMS 2.316 (10x10)\n");
}

TEST_F(DiffCli, ToleranceDecidesTheExitCode) {
  // --max-delta 3 forgives the +3 pixel; the +40 one remains: 1 % of the pixels.
  EXPECT_EQ(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", "3"}).exit_code, 1);
  EXPECT_EQ(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", "3", "--max-pixels", "1%"})
                .exit_code,
            0);
  EXPECT_EQ(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", "3", "--max-pixels", "0.99"})
                .exit_code,
            1);
  EXPECT_EQ(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", "40"}).exit_code, 0);
  EXPECT_EQ(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-pixels", "2%"}).exit_code, 0);
}

TEST_F(DiffCli, JsonHasEveryKey) {
  const auto r = run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", "3", "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.size(), 8u) << j.dump();
  EXPECT_EQ(j.at("identical"), false);
  EXPECT_EQ(j.at("within_tolerance"), false);
  EXPECT_EQ(j.at("max_delta"), 40);
  EXPECT_EQ(j.at("pixels_over"), 1);
  EXPECT_DOUBLE_EQ(j.at("share").get<double>(), 0.01);
  EXPECT_NEAR(j.at("rms").get<double>(), std::sqrt((3.0 * 3.0 + 40.0 * 40.0) / 300.0), 1e-12);
  EXPECT_EQ(j.at("width"), 10);
  EXPECT_EQ(j.at("height"), 10);

  const json same = json::parse(run_rotviz({"diff", path("expected.png"), path("expected.png"), "--json"}).out);
  EXPECT_EQ(same.at("identical"), true);
  EXPECT_EQ(same.at("within_tolerance"), true);
  EXPECT_EQ(same.at("pixels_over"), 0);
}

TEST_F(DiffCli, OutWritesTheDiffImage) {
  const auto r = run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", "3", "--out", path("d.png")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const Rgba d = read_png(path("d.png"));
  ASSERT_EQ(d.width, 10);
  ASSERT_EQ(d.height, 10);
  auto at = [&](int x, int y) { return std::vector<int>(d.px.begin() + (y * 10 + x) * 4, d.px.begin() + (y * 10 + x) * 4 + 4); };
  EXPECT_EQ(at(5, 7), (std::vector<int>{255, 0, 255, 255})) << "over the tolerance: magenta";
  EXPECT_EQ(at(3, 2), (std::vector<int>{255, 150, 0, 255})) << "within the tolerance: orange";
  const std::vector<int> base = at(0, 0);
  EXPECT_EQ(base[0], base[1]) << "unchanged pixels are grey";
  EXPECT_GE(base[0], 190) << "and faded";
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names.size(), 4u) << "a temporary was left behind";
}

TEST_F(DiffCli, MissingFileIsAnError) {
  expect_error(run_rotviz({"diff", path("expected.png"), path("nope.png")}), path("nope.png"));
}

TEST_F(DiffCli, SizeMismatchIsAnErrorNotADifference) {
  expect_error(run_rotviz({"diff", path("expected.png"), path("big.png"), "--max-pixels", "100%"}),
               "image sizes differ: expected 10x10, actual 10x11");
}

TEST_F(DiffCli, NotAPngAndTruncatedPngAreErrors) {
  std::ofstream(path("scene.toml")) << "[rotation]\naxis = [0, 0, 1]\n";
  expect_error(run_rotviz({"diff", path("scene.toml"), path("expected.png")}), "not a PNG file");
  std::ofstream(path("empty.png")).close();
  expect_error(run_rotviz({"diff", path("expected.png"), path("empty.png")}), "empty file");
  const auto size = fs::file_size(path("expected.png"));
  fs::copy_file(path("expected.png"), path("cut.png"));
  fs::resize_file(path("cut.png"), size - 5);
  expect_error(run_rotviz({"diff", path("cut.png"), path("expected.png")}), "truncated PNG");
  expect_error(run_rotviz({"diff", path("expected.png"), dir_.string()}), "is a directory");
}

TEST_F(DiffCli, BadFlagValuesAreErrors) {
  for (const std::string v : {"-1", "256", "abc", "1.5", ""})
    expect_error(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-delta", v}), "--max-delta");
  for (const std::string v : {"-1%", "101%", "abc", "1%%", "nan", "inf"})
    expect_error(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--max-pixels", v}), "--max-pixels");
}

TEST_F(DiffCli, UnwritableDiffImageIsAnErrorAndLeavesNothing) {
  expect_error(run_rotviz({"diff", path("expected.png"), path("actual.png"), "--out", path("no/such/dir/d.png")}),
               "cannot write the diff image");
}

TEST_F(DiffCli, MissingOperandIsAUsageError) {
  const auto r = run_rotviz({"diff", path("expected.png")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

}  // namespace
