// SPDX-License-Identifier: MIT
// The one child-process runner (rotviz/app/base/child_process.hpp), as `rotviz golden` runs rotviz
// and `animate --video` runs ffmpeg: exit status and stderr kept, a stop signal or a stall ends
// the child (and what it started).
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "rotviz/app/base/child_process.hpp"
#include "rotviz/app/base/errors.hpp"

namespace rotviz::app {
namespace {

TEST(ChildProcess, StatusAndLastLineOfStderr) {
  const ChildResult r = run_program({"/bin/sh", "-c", "echo first >&2; echo 'last one' >&2; exit 3"});
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.last_line(), "last one");
  EXPECT_EQ(r.stopped_by, 0);
  EXPECT_FALSE(r.stalled);
}

TEST(ChildProcess, AProgramThatCannotStartIsOneLine) {
  try {
    (void)run_program({"/nonexistent/ffmpeg"});
    FAIL() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot start /nonexistent/ffmpeg: ", 0), 0u) << e.what();
  }
}

// A stop signal ends the child and the children it started (its own process group).
TEST(ChildProcess, AStopSignalStopsTheGroup) {
  const std::filesystem::path marker = std::filesystem::temp_directory_path() / ("rotviz_child_" + std::to_string(::getpid()));
  std::filesystem::remove(marker);
  std::atomic<int> stop{0};
  std::thread asker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.store(SIGINT);
  });
  // The grandchild would write the marker after 2 s, long after the stop.
  const ChildResult r = run_program({"/bin/sh", "-c", "(sleep 2; touch " + marker.string() + ") & sleep 30"},
                                    {.read_stdout = true, .own_group = true, .stop_signal = &stop});
  asker.join();
  EXPECT_EQ(r.stopped_by, SIGINT);
  EXPECT_EQ(r.status, 128 + SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_FALSE(std::filesystem::exists(marker)) << "the grandchild outlived the stop";
  std::filesystem::remove(marker);
}

TEST(ChildProcess, AStalledChildIsStopped) {
  const ChildResult r = run_program({"/bin/sh", "-c", "echo started; sleep 30"}, {.read_stdout = true, .own_group = true, .stall_seconds = 1});
  EXPECT_TRUE(r.stalled);
  EXPECT_EQ(r.stopped_by, 0);
}

}  // namespace
}  // namespace rotviz::app
