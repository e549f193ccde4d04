// SPDX-License-Identifier: MIT
// The golden-image workflow of issue 16 through the built binary: folder mode of `rotviz diff`
// with its report and JUnit file, hash and hybrid modes (and a library from another machine
// kind), `rotviz golden update` then `check`, a changed scene, and bad input. The report's HTML
// and the JUnit XML are read back by check_report.py (python3's html.parser and ElementTree).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::render::image::Image;
using rotviz::test::run_rotviz;

/// A 40×30 opaque picture: a gradient, with `spots` pixels on the first row changed by `by`.
Image picture(int seed, int spots = 0, int by = 0) {
  Image image(40, 30);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 6 + seed);
      p[1] = static_cast<std::uint8_t>(y * 8);
      p[2] = static_cast<std::uint8_t>(100 + seed);
      p[3] = 255;
    }
  }
  for (int i = 0; i < spots; ++i) image.pixel(i, 0)[0] = static_cast<std::uint8_t>(image.pixel(i, 0)[0] + by);
  return image;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs check_report.py; returns its stdout, and its exit code in `code`.
std::string check_report(const std::string& mode, const fs::path& target, int& code) {
  const std::string command = "python3 '" ROTVIZ_CHECK_REPORT "' " + mode + " '" + target.string() + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer{};
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  code = pipe ? WEXITSTATUS(::pclose(pipe)) : -1;
  return out;
}

bool one_line(const std::string& err) { return !err.empty() && err.find('\n') == err.size() - 1; }

/// Nothing but `keep` in `dir` (no report, no temporary beside it).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class GoldenWorkflow : public rotviz::test::TestFolder {
 protected:
  /// golden/: a.png, b.png, sub/c.png; actual/: a.png the same, b.png with 12 pixels changed by
  /// 40, no sub/c.png, and an extra d.png.
  void make_pair() {
    golden_ = dir_ / "golden";
    actual_ = dir_ / "actual";
    fs::create_directories(golden_ / "sub");
    fs::create_directories(actual_);
    rotviz::render::image::save_png(golden_ / "a.png", picture(1));
    rotviz::render::image::save_png(golden_ / "b.png", picture(2));
    rotviz::render::image::save_png(golden_ / "sub" / "c.png", picture(3));
    rotviz::render::image::save_png(actual_ / "a.png", picture(1));
    rotviz::render::image::save_png(actual_ / "b.png", picture(2, 12, 40));
    rotviz::render::image::save_png(actual_ / "d.png", picture(4));
  }
  fs::path golden_, actual_;
};

TEST_F(GoldenWorkflow, FolderPairNamesTheChangedTheMissingAndTheExtraFile) {
  make_pair();
  const auto r = run_rotviz({"diff", golden_.string(), actual_.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("different        b.png: 12 pixels (1%) differ by more than 0; largest difference 40"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("missing          sub/c.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("extra            d.png"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("a.png"), std::string::npos) << "an identical file is not listed:\n" << r.out;
  EXPECT_NE(r.out.find("4 files: 1 identical, 1 different, 1 missing, 1 extra"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;

  // Identical folders pass; a tolerance that admits b.png still fails on the missing file.
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), golden_.string()}).exit_code, 0);
  fs::remove(actual_ / "d.png");
  const auto tolerant = run_rotviz({"diff", golden_.string(), actual_.string(), "--max-delta", "40"});
  EXPECT_EQ(tolerant.exit_code, 1);
  EXPECT_NE(tolerant.out.find("within tolerance b.png"), std::string::npos) << tolerant.out;
  fs::create_directories(actual_ / "sub");
  rotviz::render::image::save_png(actual_ / "sub" / "c.png", picture(3));
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), actual_.string(), "--max-delta", "40"}).exit_code, 0);
  // --max-pixels admits 12 of 1200 pixels (1 %); --max-rms 1 then fails it: RMS = 40·√(12/3600) = 2.31.
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), actual_.string(), "--max-pixels", "1%"}).exit_code, 0);
  const auto rms = run_rotviz({"diff", golden_.string(), actual_.string(), "--max-pixels", "1%", "--max-rms", "1"});
  EXPECT_EQ(rms.exit_code, 1);
  EXPECT_NE(rms.out.find("RMS 2.309 > 1"), std::string::npos) << rms.out;
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), actual_.string(), "--max-pixels", "1%", "--max-rms", "2.4"}).exit_code, 0);
  // An extra file fails, unless allowed.
  rotviz::render::image::save_png(actual_ / "d.png", picture(4));
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), actual_.string(), "--max-delta", "40"}).exit_code, 1);
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), actual_.string(), "--max-delta", "40", "--allow-extra"}).exit_code, 0);
}

TEST_F(GoldenWorkflow, SingleFileDiffReportsAndLimitsTheRms) {
  make_pair();
  const auto j = run_rotviz({"diff", (golden_ / "b.png").string(), (actual_ / "b.png").string(), "--json", "--max-pixels",
                             "1%", "--max-rms", "2.3"});
  EXPECT_EQ(j.exit_code, 1) << j.err;
  const auto parsed = nlohmann::json::parse(j.out);
  EXPECT_NEAR(parsed["rms"].get<double>(), 40.0 * std::sqrt(12.0 / 3600.0), 1e-9);
  EXPECT_FALSE(parsed["within_tolerance"].get<bool>());
  EXPECT_EQ(run_rotviz({"diff", (golden_ / "b.png").string(), (actual_ / "b.png").string(), "--max-pixels", "1%",
                        "--max-rms", "2.32"}).exit_code, 0);
  const auto bad = run_rotviz({"diff", (golden_ / "b.png").string(), (actual_ / "b.png").string(), "--max-rms", "x"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--max-rms"), std::string::npos) << bad.err;
}

TEST_F(GoldenWorkflow, ReportShowsEveryFailingFileAndLoadsNothingExternal) {
  make_pair();
  const fs::path report = dir_ / "report";
  const fs::path junit = dir_ / "junit.xml";
  const auto r = run_rotviz({"diff", golden_.string(), actual_.string(), "--report", report.string(), "--junit",
                             junit.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  int code = 0;
  const std::string shown = check_report("report", report, code);
  ASSERT_EQ(code, 0) << shown;
  EXPECT_EQ(shown, "b.png\nd.png\nsub/c.png\n");  // the identical a.png only with --all
  EXPECT_TRUE(fs::is_regular_file(report / "images" / "b.png.diff.png"));
  EXPECT_TRUE(fs::is_regular_file(report / "images" / "b.png.expected.png"));
  EXPECT_TRUE(fs::is_regular_file(report / "images" / "b.png.actual.png"));
  const auto diff_image = rotviz::render::image::load_png(report / "images" / "b.png.diff.png");
  EXPECT_EQ(diff_image.pixel(0, 0)[0], 255);  // a changed pixel is magenta
  EXPECT_EQ(diff_image.pixel(0, 0)[1], 0);

  const auto summary = nlohmann::json::parse(read_text(report / "summary.json"));
  EXPECT_FALSE(summary["passed"].get<bool>());
  EXPECT_EQ(summary["counts"]["different"], 1);
  EXPECT_EQ(summary["counts"]["missing"], 1);
  EXPECT_EQ(summary["counts"]["extra"], 1);
  EXPECT_EQ(summary["counts"]["identical"], 1);
  EXPECT_EQ(summary["files"][1]["path"], "b.png");
  EXPECT_EQ(summary["files"][1]["pixels_over"], 12);

  const std::string cases = check_report("junit", junit, code);
  ASSERT_EQ(code, 0) << cases;
  EXPECT_EQ(cases, "4 3\nb.png\nd.png\nsub/c.png\n");

  // --all shows the identical file too; the earlier report is replaced, not merged.
  const auto all = run_rotviz({"diff", golden_.string(), actual_.string(), "--report", report.string(), "--all"});
  EXPECT_EQ(all.exit_code, 1);
  EXPECT_EQ(check_report("report", report, code), "a.png\nb.png\nd.png\nsub/c.png\n");
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"actual", "golden", "junit.xml", "report"}));

  // A report inside the actual folder is not compared on the next run (its images are no extras).
  const fs::path inside = actual_ / "report";
  EXPECT_EQ(run_rotviz({"diff", golden_.string(), actual_.string(), "--report", inside.string()}).exit_code, 1);
  EXPECT_TRUE(fs::is_regular_file(inside / "images" / "d.png.actual.png"));
  const auto next = run_rotviz({"diff", golden_.string(), actual_.string()});
  EXPECT_NE(next.out.find("4 files: 1 identical, 1 different, 1 missing, 1 extra"), std::string::npos) << next.out;
}

TEST_F(GoldenWorkflow, HashAndHybridModes) {
  make_pair();
  const fs::path hashes = dir_ / "hashes.json";
  const auto h = run_rotviz({"golden", "hash", golden_.string(), "-o", hashes.string()});
  ASSERT_EQ(h.exit_code, 0) << h.err;
  const auto library = nlohmann::json::parse(read_text(hashes));
  EXPECT_EQ(library["images"].size(), 3u);
  EXPECT_EQ(library["images"]["sub/c.png"].get<std::string>().size(), 64u);
  EXPECT_FALSE(library["machine"]["cpu_vendor"].get<std::string>().empty());
  EXPECT_NE(library["machine"]["gl_renderer"].get<std::string>().find("llvmpipe"), std::string::npos);

  // The digest is of pixels, not bytes: the same picture written with other text chunks matches.
  rotviz::render::image::PngEncodeOptions other;
  other.text = {{"Comment", "written by another encoder setting"}};
  rotviz::render::image::save_png(actual_ / "a.png", picture(1), other);
  const auto by_hash = run_rotviz({"diff", "--hashes", hashes.string(), actual_.string()});
  EXPECT_EQ(by_hash.exit_code, 1);
  EXPECT_NE(by_hash.out.find("different        b.png: SHA-256 of the pixels differs"), std::string::npos) << by_hash.out;
  EXPECT_NE(by_hash.out.find("missing          sub/c.png"), std::string::npos) << by_hash.out;
  EXPECT_NE(by_hash.out.find("extra            d.png"), std::string::npos) << by_hash.out;
  EXPECT_EQ(by_hash.err, "") << "the library was made on this machine: no warning";
  EXPECT_EQ(run_rotviz({"diff", "--hashes", hashes.string(), golden_.string()}).exit_code, 0);

  // Hybrid: b.png's hash differs, its golden image is there and within --max-delta 40: it passes
  // by the image; without the image it would fail by the hash.
  fs::remove(actual_ / "d.png");
  fs::create_directories(actual_ / "sub");
  rotviz::render::image::save_png(actual_ / "sub" / "c.png", picture(3));
  const auto hybrid = run_rotviz({"diff", "--hashes", hashes.string(), golden_.string(), actual_.string(), "--max-delta",
                                  "40", "--json"});
  EXPECT_EQ(hybrid.exit_code, 0) << hybrid.out;
  const auto j = nlohmann::json::parse(hybrid.out);
  EXPECT_EQ(j["files"][0]["method"], "hash");
  EXPECT_EQ(j["files"][1]["method"], "hash, then pixels");
  EXPECT_EQ(j["files"][1]["status"], "within tolerance");
  EXPECT_EQ(run_rotviz({"diff", "--hashes", hashes.string(), actual_.string(), "--max-delta", "40"}).exit_code, 1);

  // A library from another machine kind: a warning naming what differs, and the same verdict.
  auto foreign = library;
  foreign["machine"]["cpu_vendor"] = "OtherVendorInc";
  foreign["machine"]["gl_renderer"] = "llvmpipe (LLVM 13.0.1, 256 bits)";
  std::ofstream(dir_ / "foreign.json") << foreign.dump();
  const auto warned = run_rotviz({"diff", "--hashes", (dir_ / "foreign.json").string(), golden_.string()});
  EXPECT_EQ(warned.exit_code, 0);
  EXPECT_TRUE(one_line(warned.err)) << warned.err;
  EXPECT_EQ(warned.err.rfind("rotviz diff: warning: ", 0), 0u) << warned.err;
  EXPECT_NE(warned.err.find("another machine kind (CPU vendor \"OtherVendorInc\", here \""), std::string::npos) << warned.err;
  EXPECT_NE(warned.err.find("renderer \"llvmpipe (LLVM 13.0.1, 256 bits)\""), std::string::npos) << warned.err;
}

TEST_F(GoldenWorkflow, BadInputIsOneLineAndLeavesNoReport) {
  make_pair();
  const fs::path report = dir_ / "report";
  const auto expect_error = [&](const std::vector<std::string>& args, const std::string& names, const char* what) {
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.out << r.err;
    EXPECT_TRUE(one_line(r.err)) << what << ": " << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << what << ": " << r.err;
    EXPECT_FALSE(fs::exists(report)) << what;
    for (const auto& name : names_in(dir_)) EXPECT_EQ(name.find(".report"), std::string::npos) << what << ": " << name;
  };
  expect_error({"diff", (dir_ / "nowhere").string(), actual_.string(), "--report", report.string()}, "nowhere",
               "a golden folder that does not exist");
  expect_error({"diff", golden_.string(), (dir_ / "nowhere").string(), "--report", report.string()}, "nowhere",
               "an actual folder that does not exist");
  expect_error({"diff", golden_.string(), (actual_ / "a.png").string()}, "is a directory", "a folder and a file");
  std::ofstream(dir_ / "not_json.json") << "{\"images\": [1, 2,";
  expect_error({"diff", "--hashes", (dir_ / "not_json.json").string(), actual_.string(), "--report", report.string()},
               "not JSON", "a hash library that is not JSON");
  std::ofstream(dir_ / "not_library.json") << "{\"a.png\": \"00\"}";
  expect_error({"diff", "--hashes", (dir_ / "not_library.json").string(), actual_.string()}, "not a rotviz hash library",
               "JSON that is not a hash library");
  std::ofstream(golden_ / "b.png") << "this is not a PNG";
  expect_error({"diff", golden_.string(), actual_.string(), "--report", report.string(), "--junit",
                (dir_ / "j.xml").string()}, "b.png", "a golden that is not an image");
  EXPECT_FALSE(fs::exists(dir_ / "j.xml"));
  rotviz::render::image::save_png(golden_ / "b.png", picture(2));
  std::ofstream(dir_ / "file") << "x";
  expect_error({"diff", golden_.string(), actual_.string(), "--report", (dir_ / "file" / "report").string()},
               "not a folder", "a report folder under a file");
  expect_error({"diff", golden_.string(), actual_.string(), "--report", (dir_ / "file").string()}, "not a folder",
               "a report folder that is a file");
  expect_error({"diff", golden_.string(), actual_.string(), "--report", report.string(), "--junit",
                (dir_ / "none" / "j.xml").string()}, "none", "a JUnit file in a folder that does not exist");
  // A folder of the user's own files is never replaced by a report.
  const auto r = run_rotviz({"diff", golden_.string(), actual_.string(), "--report", golden_.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--report " + golden_.string() + ": overlaps the golden folder"), std::string::npos) << r.err;
  const auto other = run_rotviz({"diff", golden_.string(), actual_.string(), "--report", (dir_ / "file").string()});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_TRUE(fs::exists(golden_ / "a.png"));
  // A report folder that cannot be written: its parent is read-only to a user without root's override.
  fs::create_directories(dir_ / "ro");
  fs::permissions(dir_ / "ro", fs::perms(0555));
  for (const auto& p : {dir_, golden_, golden_ / "sub", actual_}) fs::permissions(p, fs::perms(0755));
  const auto ro = run_rotviz({"diff", golden_.string(), actual_.string(), "--report", (dir_ / "ro" / "report").string()},
                             {}, [] {
                               if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(125);
                             });
  EXPECT_EQ(ro.exit_code, 2) << ro.err;
  EXPECT_TRUE(one_line(ro.err)) << ro.err;
  EXPECT_NE(ro.err.find("cannot write in"), std::string::npos) << ro.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "ro"));
  fs::permissions(dir_ / "ro", fs::perms(0755));
}

// ---- rotviz golden: scenes drawn by OSMesa, small so the test stays quick -------------------------

constexpr const char* kStill = "[output]\nwidth = 96\nheight = 54\n";
constexpr const char* kAnimation = "[output]\nwidth = 96\nheight = 54\n[animation]\nframes = 3\n";

TEST_F(GoldenWorkflow, UpdateThenCheckPassesAndAChangedSceneFailsByName) {
  const fs::path still = write("still.toml", kStill);
  const fs::path anim = write("turn.toml", kAnimation);
  const fs::path goldens = dir_ / "goldens";
  const auto first = run_rotviz({"golden", "update", still.string(), anim.string(), "--goldens", goldens.string(), "-q"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("new      still.png ("), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("new      turn/frame_0002.png ("), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("new      turn/manifest.json ("), std::string::npos) << first.out;
  EXPECT_TRUE(first.err.empty()) << first.err;

  const auto check = run_rotviz({"golden", "check", still.string(), anim.string(), "--goldens", goldens.string(), "-q"});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_EQ(check.out, "");

  // A second update changes nothing and touches nothing.
  const auto old_time = fs::last_write_time(goldens / "still.png") - std::chrono::hours(1);
  fs::last_write_time(goldens / "still.png", old_time);
  fs::last_write_time(goldens / "turn" / "manifest.json", old_time);
  const auto again = run_rotviz({"golden", "update", still.string(), anim.string(), "--goldens", goldens.string()});
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, "rotviz golden update: 2 scenes: 0 new, 0 changed, 5 unchanged, 0 removed\n");
  EXPECT_EQ(fs::last_write_time(goldens / "still.png"), old_time);
  EXPECT_EQ(fs::last_write_time(goldens / "turn" / "manifest.json"), old_time);

  // A deliberate change of one scene fails the check and names that scene; the other passes.
  write("still.toml", std::string(kStill) + "[camera]\nazimuth = 70\n");
  const fs::path report = dir_ / "report";
  const fs::path junit = dir_ / "junit.xml";
  const auto changed = run_rotviz({"golden", "check", still.string(), anim.string(), "--goldens", goldens.string(), "-q",
                                   "--report", report.string(), "--junit", junit.string()});
  EXPECT_EQ(changed.exit_code, 1) << changed.err;
  EXPECT_NE(changed.out.find("different        still.png: "), std::string::npos) << changed.out;
  EXPECT_NE(changed.out.find("FAILED scene still (" + still.string() + "): 1 of 1 files"), std::string::npos) << changed.out;
  EXPECT_EQ(changed.out.find("FAILED scene turn"), std::string::npos) << changed.out;
  int code = 0;
  EXPECT_EQ(check_report("report", report, code), "still.png\n");
  EXPECT_EQ(code, 0);
  EXPECT_EQ(check_report("junit", junit, code), "5 1\nstill.png\n");

  // The animation's manifest is compared: another frame count fails on it, and update then removes
  // the stale frame.
  write("turn.toml", "[output]\nwidth = 96\nheight = 54\n[animation]\nframes = 2\n");
  const auto shorter = run_rotviz({"golden", "check", anim.string(), "--goldens", goldens.string(), "-q"});
  EXPECT_EQ(shorter.exit_code, 1);
  EXPECT_NE(shorter.out.find("different        turn/manifest.json: frame count 3, actual 2"), std::string::npos) << shorter.out;
  EXPECT_NE(shorter.out.find("missing          turn/frame_0002.png"), std::string::npos) << shorter.out;
  const auto refreshed = run_rotviz({"golden", "update", still.string(), anim.string(), "--goldens", goldens.string(), "-q"});
  EXPECT_EQ(refreshed.exit_code, 0) << refreshed.err;
  EXPECT_NE(refreshed.out.find("changed  still.png: "), std::string::npos) << refreshed.out;
  EXPECT_NE(refreshed.out.find("removed  turn/frame_0002.png"), std::string::npos) << refreshed.out;
  EXPECT_NE(refreshed.out.find("changed  turn/manifest.json: frame count 3, actual 2"), std::string::npos) << refreshed.out;
  EXPECT_FALSE(fs::exists(goldens / "turn" / "frame_0002.png"));
  EXPECT_EQ(run_rotviz({"golden", "check", still.string(), anim.string(), "--goldens", goldens.string(), "-q"}).exit_code, 0);
}

TEST_F(GoldenWorkflow, GoldenCheckBadInput) {
  const fs::path still = write("still.toml", kStill);
  const auto missing = run_rotviz({"golden", "check", still.string(), "--goldens", (dir_ / "none").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(one_line(missing.err)) << missing.err;
  EXPECT_NE(missing.err.find("rotviz golden update"), std::string::npos) << missing.err;
  fs::create_directories(dir_ / "goldens");
  const auto no_golden = run_rotviz({"golden", "check", still.string(), "--goldens", (dir_ / "goldens").string(), "-q"});
  EXPECT_EQ(no_golden.exit_code, 1);
  EXPECT_NE(no_golden.out.find("extra            still.png: no golden"), std::string::npos) << no_golden.out;
  const fs::path bad = write("bad.toml", "[camera]\nazimut = 3\n");
  const auto bad_scene = run_rotviz({"golden", "check", bad.string(), "--goldens", (dir_ / "goldens").string(),
                                     "--report", (dir_ / "report").string()});
  EXPECT_EQ(bad_scene.exit_code, 2);
  EXPECT_TRUE(one_line(bad_scene.err)) << bad_scene.err;
  EXPECT_NE(bad_scene.err.find("bad.toml:2"), std::string::npos) << bad_scene.err;
  EXPECT_FALSE(fs::exists(dir_ / "report"));
  const fs::path twin = write("other/still.toml", kStill);
  const auto twins = run_rotviz({"golden", "update", still.string(), twin.string(), "--goldens", (dir_ / "goldens").string()});
  EXPECT_EQ(twins.exit_code, 2);
  EXPECT_NE(twins.err.find("would be named \"still\""), std::string::npos) << twins.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "goldens"));
}

}  // namespace
