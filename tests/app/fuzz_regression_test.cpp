// Inputs the fuzz targets (fuzz/) found a bug with, each asserting the clean error it must give.
// The same inputs are in fuzz/corpus/<target>/ (named regression_*), replayed by FuzzCorpus.*.
#include <gtest/gtest.h>

#include <string>

#include "app/errors.hpp"
#include "app/scene.hpp"

namespace {

std::string scene_error(const std::string& text) {
  try {
    rotviz::app::parse_scene(text, "fuzz.toml", ".");
  } catch (const rotviz::app::UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

// fuzz_scene: a table header whose key starts with a character no key may start with. toml++
// 3.3.0 enters parse_key() with its precondition violated (an assertion abort in a debug build,
// an assumption the optimiser may rely on in a clang release build: marzer/tomlplusplus PR #301).
// rotviz must report it as the parse error it is, with the file and line.
TEST(FuzzRegression, TableHeaderWithAKeyThatCannotStartAKey) {
  EXPECT_EQ(scene_error(std::string("[#ca\na]erMazimut = 19\x12", 22)),
            "fuzz.toml:1: Error while parsing key: expected bare key starting character or string delimiter, saw '#'");
  EXPECT_EQ(scene_error("title = \"x\"\n[[[1]]]\n"),
            "fuzz.toml:2: Error while parsing key: expected bare key starting character or string delimiter, saw '['");
  EXPECT_EQ(scene_error("[[=\n"),
            "fuzz.toml:1: Error while parsing key: expected bare key starting character or string delimiter, saw '='");
}

}  // namespace
