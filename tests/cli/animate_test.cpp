// SPDX-License-Identifier: MIT
// `rotviz animate` as a user runs it: frames and manifest agree with core's path A(t); a frame
// is the same pixels alone, in a range, in a shard and in a full run; --resume keeps complete
// frames and redraws broken ones; bad [animation] keys and flags are one-line errors before any
// work; SIGTERM mid-run leaves only complete PNGs and a manifest that lists them; --video.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <span>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/path.hpp"
#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

class AnimateCli : public rotviz::test::TestFolder {
 protected:
  static nlohmann::json read_json(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
  }
  /// The PNG files of `dir` by name.
  static std::set<std::string> pngs(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".png") names.insert(e.path().filename().string());
    }
    return names;
  }
};

// A small scene: 160×90, 7 frames; the Cayley path differs visibly from the geodesic.
const char* kSmallScene =
    "[rotation]\naxis = [0.3, 0.5, 0.81]\nangle = 120\n[output]\nwidth = 160\nheight = 90\n"
    "[animation]\nframes = 7\n";

TEST_F(AnimateCli, FramesAndManifestFollowCoresPath) {
  const auto scene = write("small.toml", kSmallScene);
  for (const std::string path : {"geodesic", "cayley"}) {
    const fs::path out = dir_ / path;
    const auto r = run_rotviz({"animate", scene.string(), "-o", out.string(), "--path", path, "--easing", "ease-in-out"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(pngs(out).size(), 7u);
    const auto m = read_json(out / "manifest.json");
    EXPECT_EQ(m["settings"]["frame_count"], 7);
    EXPECT_EQ(m["settings"]["path"], path);
    EXPECT_EQ(m["settings"]["easing"], "ease-in-out");
    EXPECT_TRUE(m["complete"].get<bool>());
    EXPECT_EQ(m["scene"]["text"], kSmallScene);
    ASSERT_EQ(m["frames"].size(), 7u);

    const Eigen::Matrix3d a =
        rotviz::core::rotation_from_axis_angle(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 120 * M_PI / 180);
    const rotviz::core::GeodesicPath geodesic(a);
    const auto cayley = rotviz::core::CayleyLinearPath::from_rotation(a);
    ASSERT_TRUE(cayley);
    for (int k = 0; k < 7; ++k) {
      const auto& f = m["frames"][k];
      EXPECT_EQ(f["index"], k);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", k);
      EXPECT_EQ(f["file"], name);
      const double u = k / 6.0, t = 0.5 * (1 - std::cos(M_PI * u));
      EXPECT_NEAR(f["u"].get<double>(), u, 1e-15);
      EXPECT_NEAR(f["t"].get<double>(), t, 1e-15);
      const Eigen::Matrix3d at = path == "geodesic" ? geodesic.at(t) : cayley->at(t);
      const double phi = path == "geodesic" ? geodesic.angle_at(t) : cayley->angle_at(t);
      EXPECT_NEAR(f["phi_t"].get<double>(), phi, 1e-12);
      for (int i = 0; i < 9; ++i) EXPECT_NEAR(f["A_t"][i].get<double>(), at(i / 3, i % 3), 1e-12) << k << " " << i;
      const auto image = rotviz::render::image::load_png(out / name);
      EXPECT_EQ(image.width, 160);
      EXPECT_EQ(image.height, 90);
    }
    // The ends: I at t = 0, A at t = 1.
    EXPECT_NEAR(m["frames"][0]["phi_t"].get<double>(), 0, 1e-15);
    EXPECT_NEAR(m["frames"][6]["phi_t"].get<double>(), 120 * M_PI / 180, 1e-12);
  }
  // The two paths meet at the ends and differ in between (the Cayley-linear path is slower
  // first, then faster): the middle frames differ, the last ones agree.
  const auto g3 = rotviz::render::image::load_png(dir_ / "geodesic" / "frame_0003.png");
  const auto c3 = rotviz::render::image::load_png(dir_ / "cayley" / "frame_0003.png");
  EXPECT_NE(g3.rgba, c3.rgba);
}

TEST_F(AnimateCli, FrameIsTheSamePixelsAloneInARangeInAShardAndInAFullRun) {
  const auto scene = write("small.toml", kSmallScene);
  const fs::path full = dir_ / "full", alone = dir_ / "alone", range = dir_ / "range", shard = dir_ / "shard";
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", full.string(), "-q"}).exit_code, 0);
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", alone.string(), "-q", "--frames", "4:5"}).exit_code, 0);
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", range.string(), "-q", "--frames", "2:6"}).exit_code, 0);
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", shard.string(), "-q", "--shard", "1/3"}).exit_code, 0);
  EXPECT_EQ(pngs(alone), (std::set<std::string>{"frame_0004.png"}));
  EXPECT_EQ(pngs(range), (std::set<std::string>{"frame_0002.png", "frame_0003.png", "frame_0004.png", "frame_0005.png"}));
  EXPECT_EQ(pngs(shard), (std::set<std::string>{"frame_0001.png", "frame_0004.png"}));
  EXPECT_TRUE(fs::exists(alone / "manifest.frames-4-5.json"));
  EXPECT_TRUE(fs::exists(shard / "manifest.shard-1-of-3.json"));
  const auto pixels = [](const fs::path& p) { return rotviz::render::image::load_png(p).rgba; };
  const auto f4 = pixels(full / "frame_0004.png");
  EXPECT_EQ(pixels(alone / "frame_0004.png"), f4);
  EXPECT_EQ(pixels(range / "frame_0004.png"), f4);
  EXPECT_EQ(pixels(shard / "frame_0004.png"), f4);
  EXPECT_EQ(pixels(shard / "frame_0001.png"), pixels(full / "frame_0001.png"));
  EXPECT_NE(pixels(full / "frame_0001.png"), f4);  // the body really moves
}

TEST_F(AnimateCli, ResumeKeepsCompleteFramesAndRedrawsBrokenOnes) {
  const auto scene = write("small.toml", kSmallScene);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", out.string(), "-q", "--shard", "0/2"}).exit_code, 0);
  const auto kept_time = fs::last_write_time(out / "frame_0002.png");
  std::ofstream(out / "frame_0004.png", std::ios::binary | std::ios::trunc) << "\x89PNG\r\n";  // truncated
  const auto r = run_rotviz({"animate", scene.string(), "-o", out.string(), "--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(pngs(out).size(), 7u);
  EXPECT_EQ(fs::last_write_time(out / "frame_0002.png"), kept_time);
  EXPECT_EQ(rotviz::render::image::load_png(out / "frame_0004.png").width, 160);
  const auto m = read_json(out / "manifest.json");
  ASSERT_EQ(m["frames"].size(), 7u);
  EXPECT_TRUE(m["complete"].get<bool>());
  int resumed = 0;
  for (const auto& f : m["frames"]) resumed += f.value("resumed", false) ? 1 : 0;
  EXPECT_EQ(resumed, 3);  // 0, 2, 6 kept; 4 was broken
  // A different size makes every frame stale.
  const auto bigger = run_rotviz({"animate", scene.string(), "-o", out.string(), "--resume", "--width", "170", "-q"});
  ASSERT_EQ(bigger.exit_code, 0) << bigger.err;
  EXPECT_EQ(rotviz::render::image::load_png(out / "frame_0002.png").width, 170);
}

TEST_F(AnimateCli, BadAnimationKeysAndFlagsAreOneLineErrorsBeforeAnyWork) {
  const std::vector<std::pair<std::string, std::string>> scenes{
      {"[animation]\nframes = 0\n", "bad.toml:2: animation.frames: must be in [1, 100000], got 0"},
      {"[animation]\nframes = 100001\n", "bad.toml:2: animation.frames: must be in [1, 100000], got 100001"},
      {"[animation]\nframes = 2.5\n", "bad.toml:2: animation.frames: expected an integer, got a number"},
      {"[animation]\nframes = 10\nduration = 2\n", "bad.toml:3: animation.duration: give either animation.frames"},
      {"[animation]\nduration = 10000\nfps = 30\n", "bad.toml:2: animation.duration: 10000 s × fps = 300000 frames"},
      {"[animation]\npath = \"slerp\"\n", "bad.toml:2: animation.path: unknown value \"slerp\" (one of: geodesic, cayley)"},
      {"[animation]\neasing = \"bounce\"\n", "bad.toml:2: animation.easing: unknown value \"bounce\""},
      {"[animation]\nframe = 10\n", "bad.toml:2: unknown key \"frame\" in [animation]"},
      {"[rotation]\naxis = [0,0,1]\nangle = 180\n[animation]\npath = \"cayley\"\n", "does not exist at φ = π"},
      {"[rotation]\naxis = [0,0,1]\nangle = 180\n[animation]\ncompare = true\n", "or animation.compare) does not exist"},
      {"[animation]\norbit = 1000\n", "bad.toml:2: animation.orbit: must be within ±720°"},
      {"[animation]\nfade = -1\n", "bad.toml:2: animation.fade: must be in [0, 60]"},
      {"[animation]\nstages = 3\n", "bad.toml:2: animation.stages: expected an array of tables"},
      {"[animation]\n[[animation.stages]]\nshow = [\"vee\"]\n", "bad.toml:3: animation.stages[0].show: unknown element \"vee\""},
      {"[animation]\n[[animation.stages]]\nshow = [1]\n", "bad.toml:3: animation.stages[0].show: expected strings"},
      {"[show]\nplane = false\n[animation]\n[[animation.stages]]\nseconds = 1\n[[animation.stages]]\nshow = [\"plane\"]\n",
       "bad.toml:7: animation.stages[1].show: \"plane\" is off in [show]"},
      {"[animation]\nframes = 10\n[[animation.stages]]\nseconds = 1\n", "bad.toml:2: animation.frames: a staged animation's length"},
      {"[animation]\n[[animation.stages]]\ncaption = \"日本\"\n", "animation.stages[0].caption: the panel's font cannot print the character U+65E5"},
      {"[animation]\n[[animation.stages]]\nseconds = 0\n", "animation.stages[0].seconds: must be in"},
      {"[animation]\n[[animation.stages]]\nmotion = true\nspeed = 2\n", "unknown key \"speed\" in [animation.stages[0]]"},
  };
  const fs::path out = dir_ / "out";
  for (const auto& [text, message] : scenes) {
    const auto scene = write("bad.toml", text);
    const auto r = run_rotviz({"animate", scene.string(), "-o", out.string()});
    EXPECT_EQ(r.exit_code, 2) << text << " → " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "expected \"" << message << "\" in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << text;
  }
  const auto good = write("good.toml", kSmallScene);
  const std::vector<std::pair<std::vector<std::string>, std::string>> flags{
      {{"--frames-count", "0"}, "--frames-count: must be in 1..100000, got 0"},
      {{"--frames-count", "100001"}, "--frames-count: must be in 1..100000"},
      {{"--frames", "5:3"}, "--frames 5:3: the range is empty"},
      {{"--frames", "0:8"}, "--frames 0:8: B must be a whole number in [1, 7]"},
      {{"--frames", "x"}, "--frames x: expected A:B"},
      {{"--shard", "3/3"}, "--shard 3/3: K must be a whole number in [0, N − 1]"},
      {{"--shard", "1/0"}, "--shard 1/0: N must be a whole number"},
      {{"--path", "slerp"}, "--path: unknown path \"slerp\""},
      {{"--easing", "bounce"}, "--easing: unknown easing \"bounce\""},
      {{"--shard", "0/2", "--shard-layout", "diagonal"}, "--shard-layout: unknown layout \"diagonal\""},
      {{"--shard-layout", "contiguous"}, "--shard-layout: needs --shard K/N"},
      {{"--video", (dir_ / "v.avi").string()}, "must end in .mp4, .gif or .pdf"},
      {{"--video", (dir_ / "v.mp4").string(), "--shard", "0/2"}, "--video needs every frame"},
  };
  for (const auto& [extra, message] : flags) {
    std::vector<std::string> args{"animate", good.string(), "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_rotviz(args);
    EXPECT_EQ(r.exit_code, 2) << message << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "expected \"" << message << "\" in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << message;
  }
  write("file", "x");
  const auto r = run_rotviz({"animate", good.string(), "-o", (dir_ / "file").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("exists and is not a folder"), std::string::npos) << r.err;
}

TEST_F(AnimateCli, VideoNeedsFfmpegOnPathBeforeAnyFrame) {
  const auto good = write("good.toml", kSmallScene);
  const fs::path out = dir_ / "out";
  const auto r = run_rotviz({"animate", good.string(), "-o", out.string(), "--video", (dir_ / "v.mp4").string()},
                            {"PATH=/nonexistent"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("ffmpeg is not on PATH"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

bool have_ffmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

TEST_F(AnimateCli, VideoMp4AndGif) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (scripts/install-deps.sh installs it)";
  const auto good = write("good.toml", kSmallScene);  // 160×90; an odd height is padded
  for (const std::string ext : {".mp4", ".gif"}) {
    const fs::path video = dir_ / ("v" + ext);
    const auto r = run_rotviz({"animate", good.string(), "-o", (dir_ / ext).string(), "-q", "--height", "91", "--video", video.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_TRUE(fs::exists(video));
    EXPECT_GT(fs::file_size(video), 1000u);
    std::ifstream in(video, std::ios::binary);
    char head[12] = {};
    in.read(head, sizeof head);
    if (ext == ".gif") EXPECT_EQ(std::string(head, 3), "GIF");
    else EXPECT_EQ(std::string(head + 4, 4), "ftyp");
  }
}

TEST_F(AnimateCli, SigtermMidRunLeavesOnlyCompleteFramesAndAManifest) {
  const auto scene = write("small.toml", kSmallScene);
  const fs::path out = dir_ / "out";
  const pid_t pid = rotviz::test::start_rotviz({"animate", scene.string(), "-o", out.string(), "--frames-count", "5000"});
  // The first frame on disk proves the handlers are installed; then stop it mid-run.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "frame_0003.png") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(fs::exists(out / "frame_0003.png"));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 143);

  const auto m = nlohmann::json::parse(std::ifstream(out / "manifest.json"));
  EXPECT_FALSE(m["complete"].get<bool>());
  EXPECT_EQ(m["interrupted_by"], "SIGTERM");
  std::set<std::string> listed;
  for (const auto& f : m["frames"]) listed.insert(f["file"].get<std::string>());
  EXPECT_GE(listed.size(), 4u);
  EXPECT_LT(listed.size(), 5000u);
  std::set<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(out)) {
    const auto name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "a temporary file is left: " << name;
    if (e.path().extension() != ".png") continue;
    on_disk.insert(name);
    const auto image = rotviz::render::image::load_png(e.path());  // throws on a truncated file
    EXPECT_EQ(image.width, 160);
  }
  EXPECT_EQ(on_disk, listed);
}

}  // namespace

namespace {

// Contiguous shards cut the frames into consecutive blocks; together they are the whole run.
TEST_F(AnimateCli, ContiguousShardsAreConsecutiveBlocksOfTheSamePixels) {
  const auto scene = write("small.toml", kSmallScene);
  const fs::path full = dir_ / "full";
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", full.string(), "-q"}).exit_code, 0);
  const std::set<std::string> expected[3] = {{"frame_0000.png", "frame_0001.png"},
                                             {"frame_0002.png", "frame_0003.png"},
                                             {"frame_0004.png", "frame_0005.png", "frame_0006.png"}};
  for (int k = 0; k < 3; ++k) {
    const fs::path part = dir_ / ("part" + std::to_string(k));
    const auto r = run_rotviz({"animate", scene.string(), "-o", part.string(), "-q", "--shard",
                               std::to_string(k) + "/3", "--shard-layout", "contiguous"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(pngs(part), expected[k]) << k;
    EXPECT_EQ(read_json(part / ("manifest.shard-" + std::to_string(k) + "-of-3.json"))["selection"]["shard_layout"],
              "contiguous");
    for (const auto& name : expected[k])
      EXPECT_EQ(rotviz::render::image::load_png(part / name).rgba, rotviz::render::image::load_png(full / name).rgba) << name;
  }
}

// A staged animation: the body turns in the motion stage only, each stage's elements fade in
// when it begins, and once the fade is over a still stage's frames are identical.
TEST_F(AnimateCli, StagedAnimationTurnsInItsMotionStageAndFadesEachStageIn) {
  const auto scene = write("staged.toml",
                           "[rotation]\naxis = [0.3, 0.5, 0.81]\nangle = 120\n[output]\nwidth = 160\nheight = 90\n"
                           "[animation]\nfps = 20\nfade = 0.1\n"
                           "[[animation.stages]]\ncaption = \"v₀ → v₁\"\nseconds = 0.5\nmotion = true\nshow = [\"v0\", \"v1\"]\n"
                           "[[animation.stages]]\ncaption = \"d⁻ ⊥ d⁺\"\nseconds = 0.5\nshow = [\"rhombus\", \"d_plus\", \"d_minus\"]\n");
  const fs::path out = dir_ / "out";
  const auto r = run_rotviz({"animate", scene.string(), "-o", out.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_json(out / "manifest.json");
  ASSERT_EQ(m["settings"]["frame_count"], 20);  // (0.5 + 0.5) s × 20 frames/s
  EXPECT_EQ(m["settings"]["stages"], 2);
  const auto& frames = m["frames"];
  // Stage 0 spans u < 0.5 of the timeline; the motion reaches t = 1 at its end and stays there.
  for (int k = 0; k < 20; ++k) {
    const double u = k / 19.0;
    EXPECT_EQ(frames[k]["stage"], u * 1.0 < 0.5 ? 0 : 1) << k;
    const double t = std::min(1.0, u / 0.5);
    EXPECT_NEAR(frames[k]["t"].get<double>(), t, 1e-12) << k;
  }
  EXPECT_NEAR(frames[0]["phi_t"].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(frames[19]["phi_t"].get<double>(), 120 * M_PI / 180, 1e-12);
  const auto pixels = [&](int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    return rotviz::render::image::load_png(out / name).rgba;
  };
  // Frame 9 (u ≈ 0.47): the body at A, no rhombus yet; frame 11 (0.08 s into stage 1): fading in;
  // from frame 13 the fade is over and the labels the new elements displaced glide to their new
  // places, 0.3 em a frame (rotviz/render/figure/labels.hpp); from frame 17 nothing moves.
  EXPECT_NE(pixels(9), pixels(11));
  EXPECT_NE(pixels(11), pixels(13));
  EXPECT_EQ(pixels(17), pixels(19));
}

// Path comparison: the other path's angle is in the manifest, and its body is drawn.
TEST_F(AnimateCli, ComparisonDrawsTheOtherPathAtTheSameT) {
  const auto scene = write("small.toml", kSmallScene);
  const fs::path plain = dir_ / "plain", compared = dir_ / "compared";
  ASSERT_EQ(run_rotviz({"animate", scene.string(), "-o", plain.string(), "-q", "--frames", "3:4"}).exit_code, 0);
  const auto with = write("compare.toml", std::string(kSmallScene) + "compare = true\n");
  const auto r = run_rotviz({"animate", with.string(), "-o", compared.string(), "-q", "--frames", "3:4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto f = read_json(compared / "manifest.frames-3-4.json")["frames"][0];
  const Eigen::Matrix3d a =
      rotviz::core::rotation_from_axis_angle(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 120 * M_PI / 180);
  const auto cayley = rotviz::core::CayleyLinearPath::from_rotation(a);
  ASSERT_TRUE(cayley);
  EXPECT_NEAR(f["compare_phi_t"].get<double>(), cayley->angle_at(0.5), 1e-12);
  EXPECT_NEAR(f["phi_t"].get<double>(), 0.5 * 120 * M_PI / 180, 1e-12);
  EXPECT_NE(rotviz::render::image::load_png(plain / "frame_0003.png").rgba,
            rotviz::render::image::load_png(compared / "frame_0003.png").rgba);
}

// Camera orbit: the azimuth turns with u; the framing is the same for every frame.
TEST_F(AnimateCli, OrbitTurnsTheAzimuthWithTime) {
  const auto scene = write("orbit.toml", std::string("[camera]\nazimuth = 10\n") + kSmallScene + "orbit = 60\n");
  const fs::path out = dir_ / "out";
  const auto r = run_rotviz({"animate", scene.string(), "-o", out.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_json(out / "manifest.json");
  EXPECT_NEAR(m["settings"]["orbit_deg"].get<double>(), 60.0, 1e-12);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(m["frames"][k]["azimuth_deg"].get<double>(), 10 + 60 * k / 6.0, 1e-12);
}

}  // namespace

namespace {

// Issue 13: --resume kept 6 frames of another animation (it only checked the size). Each frame
// carries the digest of its inputs; a frame of other inputs is redrawn, one of the same is kept.
TEST_F(AnimateCli, ResumeRedrawsFramesDrawnFromOtherInputs) {
  const fs::path out = dir_ / "r";
  const std::vector<std::string> common{"animate", "-o", out.string(), "--frames-count", "6", "--width", "48", "--height", "27"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_rotviz(args);
  };
  ASSERT_EQ(with({"-q", "--axis", "0,0,1", "--angle", "90"}).exit_code, 0);
  const auto first = rotviz::render::image::load_png(out / "frame_0005.png");
  const auto other = with({"--axis", "1,0,0", "--angle", "170", "--resume"});
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(other.err.find("kept"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("redrew 6 frame(s) that were drawn from other inputs"), std::string::npos) << other.err;
  EXPECT_NE(rotviz::render::image::load_png(out / "frame_0005.png").rgba, first.rgba);
  const auto m = read_json(out / "manifest.json");
  for (const auto& f : m["frames"]) EXPECT_FALSE(f.value("resumed", false)) << f;
  // The same inputs, written differently (90deg for 90, --angle=…): every frame is kept.
  const auto same = with({"--axis", "1,0,0", "--angle=170deg", "--resume"});
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_NE(same.err.find("kept 6 complete frames"), std::string::npos) << same.err;
  // The digest is in the manifest and in each frame's text.
  const auto digest = read_json(out / "manifest.json")["inputs_digest"].get<std::string>();
  EXPECT_EQ(digest.size(), 32u);
  std::ifstream in(out / "frame_0003.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const auto text = rotviz::render::image::read_png_text(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  ASSERT_NE(rotviz::render::image::find_png_text(text, "rotviz:inputs"), nullptr);
  EXPECT_EQ(rotviz::render::image::find_png_text(text, "rotviz:inputs")->value, digest);
}

// Issue 13: after 10 frames, a 5-frame run into the same folder made a 10-frame video. Now the
// frames rotviz wrote that this run does not make are removed, a file rotviz did not write stays,
// and ffmpeg reads exactly this run's frames.
TEST_F(AnimateCli, AShorterRunLeavesOnlyItsOwnFramesAndItsVideoHasThem) {
  const fs::path out = dir_ / "f";
  const auto r0 = run_rotviz({"animate", "-q", "-o", out.string(), "--frames-count", "10", "--width", "32", "--height", "18"});
  ASSERT_EQ(r0.exit_code, 0) << r0.err;
  std::ofstream(out / "frame_0042.png") << "not rotviz's";  // a user's file with a frame's name
  std::vector<std::string> args{"animate", "-q", "-o", out.string(), "--frames-count", "5", "--width", "32", "--height", "18"};
  const bool video = have_ffmpeg();
  if (video) args.insert(args.end(), {"--video", (dir_ / "v.mp4").string()});
  const auto r = run_rotviz(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(pngs(out), (std::set<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png",
                                               "frame_0004.png", "frame_0042.png"}));
  if (!video) GTEST_SKIP() << "ffmpeg is not installed: the video part is not checked";
  const fs::path count = dir_ / "count.txt";
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 '" +
                            (dir_ / "v.mp4").string() + "' > '" + count.string() + "'";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "no ffprobe";
  std::ifstream in(count);
  std::string frames;
  std::getline(in, frames);
  EXPECT_EQ(frames, "5");
}

// Issue 13: SIGINT and SIGTERM were ignored while ffmpeg ran. With an ffmpeg that hangs, a signal
// stops rotviz, ffmpeg and its children, removes the video's temporary and exits 128 + signal.
TEST_F(AnimateCli, ASignalStopsAHungFfmpeg) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path bin = dir_ / "bin", out = dir_ / ("out" + std::to_string(sig));
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nfor a; do last=$a; done\n: > \"$last\"\nsleep 600\n";
    fs::permissions(bin / "ffmpeg", fs::perms(0755));
    const std::string saved_path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
    ::setenv("PATH", (bin.string() + ":/usr/bin:/bin").c_str(), 1);  // the child inherits it
    const pid_t pid = rotviz::test::start_rotviz({"animate", "-q", "-o", out.string(), "--frames-count", "2", "--width", "32",
                                                  "--height", "18", "--video", (dir_ / "v.mp4").string()});
    ::setenv("PATH", saved_path.c_str(), 1);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool started = false;  // ffmpeg made its (empty) output: rotviz now waits for it
    while (!started && std::chrono::steady_clock::now() < deadline) {
      for (const auto& e : fs::directory_iterator(dir_)) started |= e.path().filename().string().starts_with(".v.tmp.");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(started);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    for (const auto& e : fs::directory_iterator(dir_)) {
      EXPECT_FALSE(e.path().filename().string().starts_with(".v.tmp.")) << "the video's temporary is left";
    }
    EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
  }
}

}  // namespace
