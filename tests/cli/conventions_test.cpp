// SPDX-License-Identifier: MIT
// The conventions every subcommand follows (issue 14): a suggestion for a mistyped subcommand or
// flag, `rotviz help [COMMAND]`, --version and --quiet everywhere, one error prefix, the ROTVIZ_*
// limits in --help, `-o -` to standard output, a scene of `-` from standard input, `-o DIR/` made.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::run_rotviz;

const std::vector<std::string> kSubcommands{"analyze", "render", "animate", "diff", "scene", "help", "completion"};

/// A failure is one line, `rotviz: error: …`, exit 2.
void expect_usage_error(const rotviz::test::RunResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("rotviz: error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

/// Runs `command` in a shell (for pipes and redirections), returning its exit status.
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

class Conventions : public rotviz::test::TestFolder {};

TEST_F(Conventions, AMistypedSubcommandOrFlagGetsTheNearestName) {
  expect_usage_error(run_rotviz({"rendr"}), "unknown subcommand \"rendr\"; did you mean 'render'?");
  expect_usage_error(run_rotviz({"anlyze"}), "did you mean 'analyze'?");
  expect_usage_error(run_rotviz({"render", "--widht", "3"}), "--widht; did you mean '--width'?");
  expect_usage_error(run_rotviz({"render", "--widht=3"}), "did you mean '--width'?");
  expect_usage_error(run_rotviz({"analyze", "--jsno"}), "did you mean '--json'?");
  expect_usage_error(run_rotviz({"animate", "-o", "x", "--frame-count", "3"}), "did you mean '--frames-count'?");
  // Nothing near: the known names instead of a guess.
  const auto r = run_rotviz({"xyzzy"});
  expect_usage_error(r, "unknown subcommand \"xyzzy\" (one of: analyze, diff, render, animate, scene, golden, explore, help, completion)");
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos);
  EXPECT_EQ(run_rotviz({"render", "--qqqqqqqq"}).err.find("did you mean"), std::string::npos);
}

TEST_F(Conventions, HelpPrintsTheHelpOfRotvizOrOfASubcommand) {
  const auto top = run_rotviz({"help"});
  EXPECT_EQ(top.exit_code, 0) << top.err;
  EXPECT_EQ(top.out, run_rotviz({"--help"}).out);
  for (const auto& name : {"analyze", "render", "animate", "diff", "scene"}) {
    EXPECT_NE(top.out.find(name), std::string::npos) << name;
    const auto sub = run_rotviz({"help", name});
    EXPECT_EQ(sub.exit_code, 0) << sub.err;
    EXPECT_NE(sub.out.find(std::string("Usage: rotviz ") + name), std::string::npos) << sub.out;
  }
  expect_usage_error(run_rotviz({"help", "rendr"}), "help: no subcommand \"rendr\"; did you mean 'render'?");
}

TEST_F(Conventions, EverySubcommandHasVersionAndQuiet) {
  const std::string version = run_rotviz({"--version"}).out;
  ASSERT_EQ(version.rfind("rotviz ", 0), 0u);
  for (const auto& name : kSubcommands) {
    const auto r = run_rotviz({name, "--version"});
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, version) << name;
    if (name != "help") {
      EXPECT_NE(run_rotviz({name, "--help"}).out.find("--quiet"), std::string::npos) << name;
    }
  }
  const auto analyze = run_rotviz({"analyze", "-q", "--axis", "0,0,1", "--angle", "90", "--json"});
  EXPECT_EQ(analyze.exit_code, 0);
  EXPECT_NE(analyze.out.find("\"angle_deg\""), std::string::npos);  // the result still goes to stdout
  EXPECT_EQ(analyze.err, "");
  const auto render = run_rotviz({"render", "-q", "--width", "64", "--height", "48", "-o", (dir_ / "a.png").string()});
  EXPECT_EQ(render.exit_code, 0);
  EXPECT_EQ(render.err, "");
  EXPECT_EQ(run_rotviz({"diff", "-q", (dir_ / "a.png").string(), (dir_ / "a.png").string()}).err, "");
  // A subcommand's subcommand too.
  const auto hash = run_rotviz({"golden", "hash", "-q", dir_.string()});
  EXPECT_EQ(hash.exit_code, 0) << hash.err;
  EXPECT_EQ(hash.err, "");
  EXPECT_NE(hash.out.find("a.png"), std::string::npos) << hash.out;
  EXPECT_EQ(run_rotviz({"golden", "hash", "--version"}).out, version);
}

TEST_F(Conventions, OneErrorPrefixForEverySubcommand) {
  expect_usage_error(run_rotviz({"diff", (dir_ / "none.png").string(), (dir_ / "none.png").string()}),
                     "rotviz: error: diff: ");
  expect_usage_error(run_rotviz({"scene", (dir_ / "none.png").string()}), "none.png");
  expect_usage_error(run_rotviz({"analyze", "--axis", "0,0,0", "--angle", "3"}), "--axis");
}

TEST_F(Conventions, HelpListsTheLimitsOfTheEnvironment) {
  for (const auto& command : {std::vector<std::string>{"--help"}, {"render", "--help"}, {"animate", "--help"}}) {
    const auto r = run_rotviz(command);
    for (const auto& env : {"ROTVIZ_MAX_PIXELS", "ROTVIZ_MAX_FRAMES", "ROTVIZ_MAX_SCENE_BYTES", "ROTVIZ_MAX_MESH_BYTES",
                            "ROTVIZ_MAX_MESH_VERTICES", "ROTVIZ_MAX_MESH_TRIANGLES", "ROTVIZ_MAX_MEMORY_MB"}) {
      EXPECT_NE(r.out.find(env), std::string::npos) << command[0] << ": " << env;
    }
    EXPECT_NE(r.out.find("default 33554432, at most 67108864"), std::string::npos);
  }
}

TEST_F(Conventions, DashOutputWritesThePngToStandardOutput) {
  // --no-overlay: at 96×64 the panel does not fit with 11 px text, which is warned about.
  const auto r = run_rotviz({"render", "-o", "-", "--width", "96", "--height", "64", "--theme", "dark", "--no-overlay"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "rotviz: wrote standard output (96×64)\n");
  const std::vector<std::uint8_t> piped(r.out.begin(), r.out.end());
  const auto image = rotviz::render::image::decode_png(piped);
  ASSERT_EQ(run_rotviz({"render", "-o", (dir_ / "f.png").string(), "--width", "96", "--height", "64", "--theme", "dark"}).exit_code, 0);
  EXPECT_EQ(image, rotviz::render::image::load_png(dir_ / "f.png"));
  EXPECT_FALSE(fs::exists("-"));
  const std::string s = ROTVIZ_SCENES_DIR;
  expect_usage_error(run_rotviz({"render", "-o", "-", s + "/rodrigues.toml", s + "/euler_axis.toml"}),
                     "-o -: standard output takes one figure, and 2 scenes were given");
}

TEST_F(Conventions, DashOutputWritesVectorFiguresToStandardOutput) {
  // Each format's own opening and ending, whole: what a file of it holds.
  const std::vector<std::tuple<std::string, std::string, std::string>> formats{
      {"svg", "<?xml", "</svg>\n"}, {"pdf", "%PDF-", "%%EOF\n"}, {"eps", "%!PS-Adobe", "%%EOF\n"}};
  for (const auto& [format, head, tail] : formats) {
    const auto r = run_rotviz({"render", "-o", "-", "--format", format, "--width", "160", "--height", "90", "--no-overlay"});
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    EXPECT_EQ(r.err.rfind("rotviz: wrote standard output (" + format, 0), 0u) << r.err;
    EXPECT_EQ(r.out.rfind(head, 0), 0u) << format;
    ASSERT_GE(r.out.size(), tail.size());
    EXPECT_EQ(r.out.substr(r.out.size() - tail.size()), tail) << format;
    const fs::path file = dir_ / ("f." + format);
    ASSERT_EQ(run_rotviz({"render", "-q", "-o", file.string(), "--width", "160", "--height", "90", "--no-overlay"}).exit_code, 0);
    EXPECT_NEAR(static_cast<double>(r.out.size()), static_cast<double>(fs::file_size(file)), 0.05 * fs::file_size(file))
        << format;  // the same figure; only the recorded flags (-o) differ
  }
  EXPECT_FALSE(fs::exists("-"));
  expect_usage_error(run_rotviz({"render", "-o", "-", "--format", "pdf", "--latex"}),
                     "--latex: writes NAME.tex beside the PDF, which standard output has not");
}

TEST_F(Conventions, ASubcommandsErrorPointsToItsOwnHelp) {
  expect_usage_error(run_rotviz({"render", "--widht", "3"}), "did you mean '--width'? (see rotviz render --help)");
  expect_usage_error(run_rotviz({"analyze", "--angle"}), "(see rotviz analyze --help)");
  expect_usage_error(run_rotviz({"golden", "check", "--goldens"}), "(see rotviz golden check --help)");
  expect_usage_error(run_rotviz({"render", "-o", "check", "--bogus"}), "(see rotviz render --help)");
  expect_usage_error(run_rotviz({"rendr"}), "(see rotviz --help)");
}

TEST_F(Conventions, HelpShowsValueNamesNotTypeLabels) {
  const auto render = run_rotviz({"render", "--help"}).out;
  for (const auto* shown : {"--width PX", "--supersample N", "--azimuth DEG", "--theme light|dark",
                            "--projection orthographic|perspective", "--format png|pdf|svg|eps", "-o,--output FILE"})
    EXPECT_NE(render.find(shown), std::string::npos) << shown << " in\n" << render;
  const auto analyze = run_rotviz({"analyze", "--help"}).out;
  for (const auto* shown : {"--angle ANGLE", "--axis X,Y,Z", "--euler ORDER:A,B,C"})
    EXPECT_NE(analyze.find(shown), std::string::npos) << shown << " in\n" << analyze;
  const auto animate = run_rotviz({"animate", "--help"}).out;
  for (const auto* shown : {"--easing linear|ease-in-out", "--path geodesic|cayley", "--format png|pdf|svg", "-o,--output DIR"})
    EXPECT_NE(animate.find(shown), std::string::npos) << shown << " in\n" << animate;
  for (const auto& help : {render, analyze, animate})
    for (const auto* label : {"INT", "FLOAT", "TEXT", "NUMBER"}) EXPECT_EQ(help.find(label), std::string::npos) << label;
}

TEST_F(Conventions, QuietExportPrintsNothing) {
  const auto site = dir_ / "site";
  const auto r = run_rotviz({"explore", "--export", site.string(), "--steps", "2", "--width", "64", "--height", "36", "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(site / "index.html"));
  const auto loud = run_rotviz({"explore", "--export", site.string(), "--steps", "2", "--width", "64", "--height", "36"});
  EXPECT_EQ(loud.err.rfind("rotviz: wrote " + site.string(), 0), 0u) << loud.err;
}

TEST_F(Conventions, DashSceneIsReadFromStandardInput) {
  const fs::path scene = fs::path(ROTVIZ_SCENES_DIR) / "eigen_plane.toml";
  const fs::path from_file = dir_ / "file.png", from_stdin = dir_ / "stdin.png";
  ASSERT_EQ(run_rotviz({"render", scene.string(), "-o", from_file.string(), "--width", "160", "--height", "90"}).exit_code, 0);
  ASSERT_EQ(shell(std::string(ROTVIZ_BINARY) + " render - -q -o " + q(from_stdin) + " --width 160 --height 90 < " + q(scene)), 0);
  EXPECT_EQ(rotviz::render::image::load_png(from_stdin), rotviz::render::image::load_png(from_file));
  // Without -o the figure is stdin.png; a bad scene names <stdin> and its line.
  ASSERT_EQ(shell("cd " + q(dir_) + " && printf '[camera]\\nazimuth = 10\\n' | " + ROTVIZ_BINARY +
                  " render - -q --width 32 --height 32"), 0);
  EXPECT_TRUE(fs::exists(dir_ / "stdin.png"));
  const fs::path err = dir_ / "err.txt";
  EXPECT_EQ(shell("printf '[camera]\\nazimut = 10\\n' | " + std::string(ROTVIZ_BINARY) + " render - -o " +
                  q(dir_ / "x.png") + " 2> " + q(err)), 2);
  std::ifstream in(err);
  const std::string line((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(line.rfind("rotviz: error: <stdin>:2: unknown key \"azimut\" in [camera]", 0), 0u) << line;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(Conventions, OutputEndingInASlashIsAFolderMadeWhenMissing) {
  const auto r = run_rotviz({"render", "-o", (dir_ / "a" / "b").string() + "/", "--width", "32", "--height", "32"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "a" / "b" / "default.png"));
  const fs::path s = fs::path(ROTVIZ_SCENES_DIR);
  const auto several = run_rotviz({"render", (s / "rodrigues.toml").string(), (s / "euler_axis.toml").string(), "-o",
                                   (dir_ / "figures").string(), "--width", "32", "--height", "32"});
  ASSERT_EQ(several.exit_code, 0) << several.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "figures" / "rodrigues.png"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "figures" / "euler_axis.png"));
  // A file in the way is bad input, and a bad scene leaves no folder behind.
  std::ofstream(dir_ / "file") << "x";
  expect_usage_error(run_rotviz({"render", "-o", (dir_ / "file").string() + "/"}), "is not a folder");
  expect_usage_error(run_rotviz({"render", "-o", (dir_ / "new").string() + "/", "--width", "0"}), "--width");
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

}  // namespace
