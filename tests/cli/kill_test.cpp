// SPDX-License-Identifier: MIT
// No data lost (issue 5): `rotviz animate` killed with SIGKILL mid-run — no handler runs, no
// manifest is written — leaves only complete frames (every frame_*.png decodes at the right
// size); the temporary files of the killed run and of earlier ones do not get in the way, and
// stale ones are removed by the next run (only those that match rotviz's own naming, whose
// process is gone and that are old); `--resume` then finishes the job with frames identical to
// those of an uninterrupted run. (SIGTERM: tests/cli/animate_test.cpp.)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

constexpr int kFrames = 48;
const char* const kScene =
    "[rotation]\naxis = [0.3, 0.5, 0.81]\nangle = 150\n[output]\nwidth = 120\nheight = 68\n[animation]\nframes = 48\n";

class KillCli : public rotviz::test::TestFolder {
 protected:
  static std::set<std::string> names(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
    return out;
  }
  static std::string frame(int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    return name;
  }
  /// A pid that belonged to a process which has exited (and was reaped): a killed run's.
  static pid_t dead_pid() {
    const pid_t pid = fork();
    if (pid == 0) _exit(0);
    int status = 0;
    waitpid(pid, &status, 0);
    return pid;
  }
  /// Makes `p` look as if written an hour ago.
  static void age(const fs::path& p) { fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::hours(1)); }
};

TEST_F(KillCli, SigkillMidRunLeavesCompleteFramesAndResumeFinishesIdentically) {
  const auto scene = write("scene.toml", kScene);
  const fs::path ref = dir_ / "ref", out = dir_ / "out";
  const auto full = run_rotviz({"animate", scene.string(), "-o", ref.string(), "-q"});
  ASSERT_EQ(full.exit_code, 0) << full.err;

  const pid_t pid = rotviz::test::start_rotviz({"animate", scene.string(), "-o", out.string(), "-q"});
  // Kill it while frames are being written: as soon as the sixth is on disk.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / frame(5)) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run ended before the kill";

  // Only complete frames: each decodes, at the scene's size; no manifest (nothing ran after the kill).
  std::set<int> complete;
  std::set<std::string> killed_temps;
  for (const auto& name : names(out)) {
    if (name.starts_with("frame_")) {
      ASSERT_TRUE(name.ends_with(".png")) << name;
      rotviz::render::image::Image image;
      ASSERT_NO_THROW(image = rotviz::render::image::load_png(out / name)) << "a broken frame: " << name;
      EXPECT_EQ(image.width, 120);
      EXPECT_EQ(image.height, 68);
      complete.insert(std::stoi(name.substr(6, 4)));
    } else {
      // Anything else can only be a hidden temporary of the killed run, never under a final name.
      EXPECT_TRUE(name.starts_with(".frame_") && name.find(".tmp." + std::to_string(pid) + ".") != std::string::npos) << name;
      killed_temps.insert(name);
    }
  }
  EXPECT_GE(complete.size(), 6u);
  EXPECT_LT(complete.size(), static_cast<std::size_t>(kFrames)) << "the kill came too late to test anything";

  // Debris as earlier killed runs leave it, made to look an hour old (as the killed run's own):
  // a truncated frame's temporary, a manifest's, a shard manifest's.
  const std::string gone = std::to_string(dead_pid());
  const std::string png_head("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  const std::vector<std::string> stale{".frame_0030.png.tmp." + gone + ".0", ".manifest.json.tmp." + gone + ".7",
                                       ".manifest.shard-1-of-4.json.tmp." + gone + ".2"};
  for (const auto& name : stale) write("out/" + name, png_head);
  for (const auto& name : killed_temps) age(out / name);
  for (const auto& name : stale) age(out / name);
  // …and what must stay: a temporary of a live process (ours), a fresh one (a writer on another
  // machine may be busy with it), names that are not rotviz's, a folder.
  const std::string live = std::to_string(getpid());
  const std::vector<std::string> kept{".frame_0031.png.tmp." + live + ".0", ".frame_0032.png.tmp." + gone + ".1",
                                      ".notes.txt.tmp." + gone + ".0", "frame_0033.png.tmp." + gone + ".0",
                                      ".frame_x.png.tmp." + gone + ".0", "keep.tmp"};
  for (const auto& name : kept) write("out/" + name, "x");
  age(out / kept[0]);
  for (std::size_t i = 2; i < kept.size(); ++i) age(out / kept[i]);
  fs::create_directory(out / (".frame_0034.png.tmp." + gone + ".0"));
  fs::last_write_time(out / (".frame_0034.png.tmp." + gone + ".0"),
                      fs::file_time_type::clock::now() - std::chrono::hours(1));

  const auto resumed = run_rotviz({"animate", scene.string(), "-o", out.string(), "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("rotviz: removed " + std::to_string(stale.size() + killed_temps.size()) +
                             " stale temporary file(s) of an earlier, killed run"),
            std::string::npos)
      << resumed.err;

  const auto now = names(out);
  for (const auto& name : stale) EXPECT_FALSE(now.contains(name)) << name;
  for (const auto& name : killed_temps) EXPECT_FALSE(now.contains(name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(now.contains(name)) << "removed what was not stale rotviz debris: " << name;
  EXPECT_TRUE(fs::is_directory(out / (".frame_0034.png.tmp." + gone + ".0")));

  // The job is finished, and every frame is the frame of the uninterrupted run.
  for (int k = 0; k < kFrames; ++k) {
    ASSERT_TRUE(now.contains(frame(k))) << frame(k);
    EXPECT_EQ(rotviz::render::image::load_png(out / frame(k)).rgba, rotviz::render::image::load_png(ref / frame(k)).rgba) << frame(k);
  }
  const auto manifest = nlohmann::json::parse(std::ifstream(out / "manifest.json"));
  EXPECT_TRUE(manifest["complete"].get<bool>());
  ASSERT_EQ(manifest["frames"].size(), static_cast<std::size_t>(kFrames));
  std::size_t kept_frames = 0;
  for (const auto& f : manifest["frames"]) kept_frames += f.value("resumed", false) ? 1 : 0;
  EXPECT_EQ(kept_frames, complete.size());
}

TEST_F(KillCli, ATemporaryNameLeftByAnEarlierProcessWithOurPidIsNoObstacle) {
  // After a restart pids repeat: a killed run may have left exactly the temporary name this run
  // will try first. The child plants it under its own pid before rotviz starts (same pid).
  const auto scene = write("scene.toml", kScene);
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  const std::string planted_dir = out.string();
  const auto r = run_rotviz({"animate", scene.string(), "-o", out.string(), "-q", "--frames-count", "2"}, {}, [&] {
    for (const char* name : {"/.frame_0000.png.tmp.", "/.frame_0001.png.tmp."}) {
      for (int counter = 0; counter < 3; ++counter) {
        const std::string p = planted_dir + name + std::to_string(getpid()) + "." + std::to_string(counter);
        const int fd = open(p.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
        if (fd >= 0) close(fd);
      }
    }
  });
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(rotviz::render::image::load_png(out / "frame_0000.png").width, 120);
  EXPECT_EQ(rotviz::render::image::load_png(out / "frame_0001.png").width, 120);
}

TEST_F(KillCli, AVideoTemporaryOfAKilledRunIsRemovedAndTheVideoMadeAgain) {
  // A run killed while ffmpeg wrote left ".v.tmp.<pid>.mp4" beside the video. The next run removes
  // it (its process is gone, it is old), keeps a live process's, and renames its own into place.
  // ffmpeg here is a script that writes "video" to its last argument.
  const auto scene = write("scene.toml", kScene);
  const fs::path ffmpeg = write("bin/ffmpeg", "#!/bin/sh\nfor last; do :; done\nprintf video > \"$last\"\n");
  fs::permissions(ffmpeg, fs::perms(0755));
  const std::string gone = std::to_string(dead_pid()), live = std::to_string(getpid());
  for (const std::string& name : {".v.tmp." + gone + ".mp4", ".v.tmp." + live + ".mp4", ".w.tmp." + gone + ".mp4"}) {
    age(write("videos/" + name, "half a video"));
  }
  const auto r = run_rotviz({"animate", scene.string(), "-o", (dir_ / "out").string(), "--frames-count", "2", "--video",
                             (dir_ / "videos/v.mp4").string()},
                            {"PATH=" + (dir_ / "bin").string() + ":/usr/bin:/bin"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("rotviz: removed 1 stale temporary file(s)"), std::string::npos) << r.err;
  EXPECT_EQ(names(dir_ / "videos"), (std::set<std::string>{"v.mp4", ".v.tmp." + live + ".mp4", ".w.tmp." + gone + ".mp4"}));
  std::ifstream in(dir_ / "videos/v.mp4");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "video");
}

}  // namespace
