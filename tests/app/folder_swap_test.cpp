// SPDX-License-Identifier: MIT
// The one atomic folder swap (rotviz/app/base/folder_swap.hpp) of `golden --report` and
// `explore --export`: the new folder replaces a missing, empty or earlier one whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/folder_swap.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

struct FolderSwap : ::testing::Test {
  fs::path root = fs::temp_directory_path() / ("rotviz_swap_" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path built(const std::string& content) {
    const fs::path dir = root / ".report.tmp";
    fs::create_directories(dir);
    std::ofstream(dir / "index.html") << content;
    return dir;
  }
  std::string read(const fs::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), {}};
  }
};

TEST_F(FolderSwap, IntoAMissingOrEmptyFolder) {
  swap_folder_into_place(built("one"), root / "report", "--report");
  EXPECT_EQ(read(root / "report" / "index.html"), "one");
  EXPECT_FALSE(fs::exists(root / ".report.tmp"));
  fs::create_directories(root / "empty");
  swap_folder_into_place(built("two"), root / "empty", "--report");
  EXPECT_EQ(read(root / "empty" / "index.html"), "two");
}

TEST_F(FolderSwap, AnEarlierFolderIsReplacedWholeAndRemoved) {
  swap_folder_into_place(built("old"), root / "report", "--report");
  std::ofstream(root / "report" / "only-in-old.png") << "x";
  swap_folder_into_place(built("new"), root / "report", "--report");
  EXPECT_EQ(read(root / "report" / "index.html"), "new");
  EXPECT_FALSE(fs::exists(root / "report" / "only-in-old.png"));
  EXPECT_FALSE(fs::exists(root / ".report.tmp"));  // the earlier folder went
}

TEST_F(FolderSwap, AFileInTheWayIsOneLine) {
  std::ofstream(root / "report") << "a file";
  try {
    swap_folder_into_place(built("x"), root / "report", "--export");
    FAIL() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--export: cannot rename ", 0), 0u) << e.what();
  }
  EXPECT_EQ(read(root / "report"), "a file");
}

}  // namespace
}  // namespace rotviz::app
