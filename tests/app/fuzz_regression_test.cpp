// SPDX-License-Identifier: MIT
// Inputs the fuzz targets (fuzz/) found a bug with, each asserting the clean error it must give.
// The same inputs are in fuzz/corpus/<target>/ (named regression_*), replayed by FuzzCorpus.*.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/app/scene/toml_guard.hpp"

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

// fuzz_scene: toml++ 3.3.0's whitespace test reaches __builtin_unreachable() (undefined behaviour,
// UBSan's report) for a character such as U+00A7 where it looks for whitespace: after a key, or
// after a line-ending backslash of a multi-line string (marzer/tomlplusplus #190, #295). TOML
// allows other than ASCII only in strings and comments: rotviz/app/scene/toml_guard.hpp says so first.
TEST(FuzzRegression, NonAsciiOutsideStringsIsACleanErrorBeforeToml) {
  EXPECT_EQ(scene_error("pointitest \xc2\xa7" "4: "),
            "fuzz.toml:1: a character other than ASCII outside a string or comment, which TOML does not allow "
            "(U+00A7)");
  EXPECT_EQ(scene_error("title = \"x\"\n\xcf\x86 = 1\n"),
            "fuzz.toml:2: a character other than ASCII outside a string or comment, which TOML does not allow "
            "(U+03C6)");
  EXPECT_EQ(scene_error("title = \"\"\"\\\n\xc2\xa7\"\"\"\n"),
            "fuzz.toml:2: a character other than ASCII in a multi-line string, which this TOML parser (toml++ 3.3.0) "
            "cannot read safely; use a one-line string (U+00A7)");
  EXPECT_EQ(scene_error("title = \"\"\"a \\\n  b \xc2\xa7\"\"\"\n"),
            "fuzz.toml:2: a character other than ASCII in a multi-line string, which this TOML parser (toml++ 3.3.0) "
            "cannot read safely; use a one-line string (U+00A7)");
}

// The guard must not refuse what TOML allows and a scene uses: text other than ASCII in one-line
// strings, in comments and quoted keys, and a byte-order mark. (Multi-line strings stay ASCII:
// MultiLineStringsStayAscii.)
TEST(FuzzRegression, NonAsciiInStringsAndCommentsStillLoads) {
  EXPECT_EQ(scene_error("\xef\xbb\xbf# \xc2\xa7 \xcf\x86 \xc2\xb0 comment\n"
                        "title = \"\xc2\xa7 \\\" \xcf\x86\"  # \xc2\xa7\n"
                        "[rotation]\naxis = [0, 0, 1]\nangle = '30\xc2\xb0'\n"
                        "[animation]\npath = \"\"\"geodesic\"\"\"\n"),
            "(no error)");
  EXPECT_NE(scene_error("\"\xcf\x86\" = 1\n").find("unknown key"), std::string::npos);
}

// fuzz_scene: toml++ 3.3.0 reads a backslash in a multi-line basic string followed by spaces and
// a non-ASCII character (`"""x\\ §`) as a line-ending backslash and reaches the same undefined
// behaviour; every variant of this came from multi-line strings, which a scene has no use for, so
// they must be ASCII (the fuzzer's input: fuzz/corpus/fuzz_scene/toml_multiline_backslash_space).
TEST(FuzzRegression, MultiLineStringsStayAscii) {
  const std::string message = "a character other than ASCII in a multi-line string";
  EXPECT_NE(scene_error("title = \"\"\"\"t = \"N \xc2\xa7\" \\ \xc2\xa7 x\"\"\"\n").find(message), std::string::npos);
  EXPECT_NE(scene_error("title = \"\"\"a\n  b \xc2\xa7\"\"\"\n").find("fuzz.toml:2: " + message), std::string::npos);
  EXPECT_NE(scene_error("title = '\'\'\xc2\xa7\n\xcf\x86'\'\'\n").find("fuzz.toml:1: " + message), std::string::npos);
  EXPECT_EQ(scene_error("title = \"\"\"a \\\n  b\"\"\"\n[rotation]\naxis = [0, 0, 1]\nangle = 30\n"), "(no error)");
}

// fuzz_scene: toml++'s description of a parse error quotes what it saw, line break included
// ("expected 'true', saw 'tr<newline>'"); every rotviz error is one line, so it is escaped.
TEST(FuzzRegression, ParseErrorThatQuotesALineBreakIsOneLine) {
  const std::string message = scene_error("[show]\nframe = tr\n");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find("fuzz.toml:2: "), std::string::npos) << message;
  EXPECT_NE(message.find("\\n"), std::string::npos) << message;
}

// fuzz_scene: toml++ reads a bare value on through a quote (`x = 8"§"`) into what would be a
// string's text, reaching the same undefined behaviour; TOML never has a quote there.
TEST(FuzzRegression, QuoteInsideABareValueIsACleanError) {
  EXPECT_EQ(scene_error("capombu = 8\"\xc2\xa7\"\n"),
            "fuzz.toml:1: a quote in the middle of a bare key or value, which TOML does not allow (byte 0x22)");
}

// Every shipped scene passes the guard unchanged (it only refuses what TOML does not allow).
TEST(FuzzRegression, TheShippedScenesPassTheTomlGuard) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ROTVIZ_SCENES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(rotviz::app::check_toml_text(text, entry.path().string())) << entry.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 6);
}

// fuzz_scene: after a backslash in a string toml++ tests the next character for whitespace (a
// line-ending backslash), with the same undefined behaviour for `\§`; no TOML escape is that.
TEST(FuzzRegression, BackslashBeforeNonAsciiIsACleanError) {
  EXPECT_EQ(scene_error("title = \"a\\\xce\xa7\"\n"),
            "fuzz.toml:1: a backslash before a character other than ASCII, which is not a TOML escape (U+03A7)");
  EXPECT_EQ(scene_error("s = \"\"\"\\\n\\\xce\xa7\"\"\"\"\"\n"),
            "fuzz.toml:2: a backslash before a character other than ASCII, which is not a TOML escape (U+03A7)");
}

}  // namespace
