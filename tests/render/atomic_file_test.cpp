// SPDX-License-Identifier: MIT
// Atomic file writes: complete file or the old one, never a truncated file or a left-over temp.
#include "rotviz/render/image/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using rotviz::render::image::FileWriteError;
using rotviz::render::image::write_file_atomically;

class AtomicFile : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("rotviz_atomic_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.insert(e.path().filename().string());
    return names;
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesAndReplacesLeavingNoTemporary) {
  const fs::path target = dir_ / "fig.png";
  write_file_atomically(target, std::string_view("first"));
  EXPECT_EQ(slurp(target), "first");
  write_file_atomically(target, std::string_view("second, longer"));
  EXPECT_EQ(slurp(target), "second, longer");
  write_file_atomically(dir_ / "empty", std::string_view(""), rotviz::render::image::Durability::process_crash_only);
  EXPECT_EQ(fs::file_size(dir_ / "empty"), 0u);
  EXPECT_EQ(entries(), (std::set<std::string>{"empty", "fig.png"}));
}

TEST_F(AtomicFile, NewFilesGetOrdinaryPermissions) {
  const mode_t old_mask = ::umask(022);
  write_file_atomically(dir_ / "f", std::string_view("x"));
  ::umask(old_mask);
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "f").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u) << "not mkstemp's 0600";
}

/// A full disk, simulated with RLIMIT_FSIZE: write(2) fails with EFBIG part-way through.
TEST_F(AtomicFile, FailedWriteKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path target = dir_ / "frame_0001.png";
  write_file_atomically(target, std::string_view("old complete frame"));

  struct rlimit saved {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::vector<std::uint8_t> big(1 << 20, 0xAB);
  int error_number = 0;
  std::string what;
  try {
    write_file_atomically(target, big);
  } catch (const FileWriteError& e) {
    error_number = e.error_number();
    what = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_EQ(error_number, EFBIG) << what;
  EXPECT_NE(what.find(target.string()), std::string::npos) << what;
  EXPECT_NE(what.find("File too large"), std::string::npos) << what;
  EXPECT_EQ(slurp(target), "old complete frame");
  EXPECT_EQ(entries(), (std::set<std::string>{"frame_0001.png"}));
}

TEST_F(AtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
  const fs::path target = dir_ / "no" / "such" / "fig.png";
  try {
    write_file_atomically(target, std::string_view("x"));
    FAIL() << "wrote into a missing directory";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
    EXPECT_EQ(e.path(), target);
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, UnwritableDirectoryIsAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path target = dir_ / "fig.png";
  write_file_atomically(target, std::string_view("old"));
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(write_file_atomically(target, std::string_view("new")), FileWriteError);
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(entries(), (std::set<std::string>{"fig.png"}));
}

TEST_F(AtomicFile, TargetThatIsADirectoryIsLeftAlone) {
  fs::create_directories(dir_ / "out.png" / "inside");
  EXPECT_THROW(write_file_atomically(dir_ / "out.png", std::string_view("x")), FileWriteError);
  EXPECT_TRUE(fs::is_directory(dir_ / "out.png" / "inside"));
  EXPECT_EQ(entries(), (std::set<std::string>{"out.png"}));
  EXPECT_THROW(write_file_atomically(dir_ / ".", std::string_view("x")), FileWriteError);
}

/// Writers racing for one name (an encoder thread and a resumed run): the result is always one
/// complete version, and no temporary survives.
TEST_F(AtomicFile, ConcurrentWritersNeverMixOrTruncate) {
  const fs::path target = dir_ / "m.json";
  std::vector<std::string> versions;
  for (int t = 0; t < 4; ++t) versions.push_back(std::string(100000 + t * 1000, static_cast<char>('a' + t)));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i)
        write_file_atomically(target, versions[static_cast<std::size_t>(t)], rotviz::render::image::Durability::process_crash_only);
    });
  for (std::thread& th : threads) th.join();
  const std::string got = slurp(target);
  EXPECT_TRUE(got == versions[0] || got == versions[1] || got == versions[2] || got == versions[3]);
  EXPECT_EQ(entries(), (std::set<std::string>{"m.json"}));
}

}  // namespace
