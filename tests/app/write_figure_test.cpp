// SPDX-License-Identifier: MIT
// One path from a figure to a file (rotviz/app/output/write_figure.hpp), as render, animate, the
// explorer and the Python module use it: the vector formats need no GL context and record the
// scene; a still is analysed once; the PNG's text chunks come from one place in one order; the
// request of an explorer view at t carries the frame's motion and panel extras.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/explore/frame.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/output/recorded_scene.hpp"
#include "rotviz/app/output/write_figure.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/png.hpp"

namespace rotviz::app {
namespace {

namespace fs = std::filesystem;

ExploreState state(const QueryParams& params) {
  SceneLibrary lib;
  lib.scenes.push_back(default_scene());
  return parse_explore_state(params, lib);
}

/// A fresh folder under the test's temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rotviz_write_figure_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Runs `rotviz render ARGS` in this process, as the program's main does.
int run_render(std::vector<std::string> args) {
  CLI::App root{"rotviz"};
  Action action;
  register_render(root, action);
  args.insert(args.begin(), "render");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a reversed vector
  root.parse(reversed);
  return action();
}

TEST(WriteFigure, ExplorerViewAsPdfRecordsItsScene) {
  const ExploreState s = state({{"axis", "0,0,1"}, {"angle", "30"}, {"width", "320"}, {"height", "180"}});
  const auto pdf = explore_pdf(s);
  ASSERT_GT(pdf.size(), 5u);
  EXPECT_EQ(std::string(pdf.begin(), pdf.begin() + 5), "%PDF-");
  const RecordedScene r = read_recorded_scene(pdf, "view.pdf");
  EXPECT_EQ(r.format, "PDF");
  EXPECT_EQ(r.scene, explore_scene_toml(s));
}

TEST(WriteFigure, SvgAndEpsToo) {
  FigureRequest r = explore_figure(state({{"axis", "1,0,0"}, {"angle", "40"}, {"width", "200"}, {"height", "120"}}),
                                   OutputFormat::svg);
  std::string alt;
  const auto svg = figure_bytes(r, &alt);
  const std::string text(svg.begin(), svg.end());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_EQ(alt, request_alt_text(r));  // the CPU's layout says what the vector backend drew
  EXPECT_NE(text.find("<desc id=\"desc\">" + alt.substr(0, 20)), std::string::npos);  // the alt text is the <desc>
  r.format = OutputFormat::eps;
  const auto eps = figure_bytes(r);
  EXPECT_EQ(std::string(eps.begin(), eps.begin() + 4), "%!PS");
}

// The explorer's alt text (its X-Alt-Text header) is the render thread's, of what it drew: the
// one `rotviz render --alt-text` prints and the PNG carries.
TEST(WriteFigure, ExplorerAltTextIsRendersOwn) {
  ExploreFrameRenderer renderer;
  const auto alt_of = [&](const QueryParams& params, std::vector<std::uint8_t>* png = nullptr) {
    QueryParams small = params;
    small.emplace_back("width", "320");
    small.emplace_back("height", "180");
    std::string alt;
    const auto bytes = renderer.png(state(small), &alt);
    if (png) *png = bytes;
    return alt;
  };
  std::vector<std::uint8_t> png;
  const std::string still = alt_of({{"axis", "0,0,1"}, {"angle", "30"}, {"no-overlay", "1"}}, &png);
  const ExploreState s = state({{"axis", "0,0,1"}, {"angle", "30"}, {"no-overlay", "1"}, {"width", "320"}, {"height", "180"}});
  EXPECT_EQ(still, request_alt_text(still_request(s.scene)));
  const auto text = render::image::read_png_text(png);
  ASSERT_GE(text.size(), 2u);
  EXPECT_EQ(text[1].key, provenance::kDescription);
  EXPECT_EQ(text[1].value, still);
  EXPECT_NE(still, alt_of({{"axis", "0,0,1"}, {"angle", "31"}, {"no-overlay", "1"}}));
  const std::string frame = alt_of({{"axis", "0,0,1"}, {"angle", "30"}, {"t", "0.5"}});
  EXPECT_NE(frame, alt_of({{"axis", "0,0,1"}, {"angle", "30"}}));  // a frame says where on the path
  const auto svg = explore_svg(s);
  EXPECT_EQ(read_recorded_scene(svg, "view.svg").scene, explore_scene_toml(s));
}

TEST(WriteFigure, AViewAtTIsAFrameOfThePath) {
  const FigureRequest still = explore_figure(state({{"axis", "0,0,1"}, {"angle", "60"}}));
  EXPECT_FALSE(still.input.motion.has_value());
  EXPECT_FALSE(still.extras.animated());
  const FigureRequest frame = explore_figure(state({{"axis", "0,0,1"}, {"angle", "60"}, {"t", "0.5"}}));
  ASSERT_TRUE(frame.input.motion.has_value());
  EXPECT_NEAR(frame.input.motion->angle_rad, 30.0 * 3.14159265358979 / 180.0, 1e-6);  // geodesic: φ(t) = t φ
  ASSERT_TRUE(frame.extras.t.has_value());
  EXPECT_DOUBLE_EQ(*frame.extras.t, 0.5);
  EXPECT_EQ(frame.extras.path_name, "geodesic");
}

// The PNG's chunks, from provenance::png_text alone: a still's and a frame's, each in its order.
TEST(WriteFigure, PngTextChunksInTheirOrder) {
  auto keys = [](const std::vector<render::image::PngText>& text) {
    std::string out;
    for (const auto& t : text) out += t.key + ";";
    return out;
  };
  EXPECT_EQ(keys(provenance::png_text({"s", "--width=64", "alt", "", ""})), "Software;Description;rotviz:scene;rotviz:flags;");
  EXPECT_EQ(keys(provenance::png_text({"s", "", "", "", ""})), "Software;rotviz:scene;rotviz:flags;");  // flags always
  EXPECT_EQ(keys(provenance::png_text({"s", "", "alt", "d1g", "3 of 9"})),
            "Software;rotviz:scene;rotviz:inputs;Description;rotviz:frame;");
  const auto frame = provenance::png_text({"s", "", "alt", "d1g", "3 of 9"});
  EXPECT_EQ(frame[0].value, provenance::software());
  EXPECT_EQ(frame[2].value, "d1g");
  EXPECT_EQ(frame[4].value, "3 of 9");
}

// A still is analysed once, whatever its format: the request's analysis is the drawing's, the
// panel's and the alt text's.
TEST(WriteFigure, AStillIsAnalysedOnce) {
  const fs::path dir = scratch("once");
  const Scene scene = default_scene();
  for (const OutputFormat format : {OutputFormat::pdf, OutputFormat::svg, OutputFormat::eps}) {
    const std::uint64_t before = core::analyze_count();
    const FigureRequest r = still_request(scene, "", format);
    const WrittenFigure w = write_figure(r, dir / ("still" + format_extension(format)));
    EXPECT_GT(w.bytes, 0u);
    EXPECT_EQ(core::analyze_count() - before, 1u) << format_name(format);
  }
  // The command itself: one analysis for each scene it renders (before: three).
  const std::uint64_t before = core::analyze_count();
  ASSERT_EQ(run_render({"--axis", "0,0,1", "--angle", "90", "-q", "-o", (dir / "cmd.pdf").string()}), 0);
  EXPECT_EQ(core::analyze_count() - before, 1u);
  const auto flags = read_recorded_scene(render::image::read_file_bytes(dir / "cmd.pdf", 1 << 24), "cmd.pdf").flags;
  ASSERT_TRUE(flags.has_value());
  EXPECT_NE(flags->find("--angle=90"), std::string::npos) << *flags;
  fs::remove_all(dir);
}

// The PNG path (the GL backend): the file `rotviz render` writes is write_figure's, with the
// still's chunks, and the command analyses it once too.
TEST(WriteFigure, PngStillThroughTheGlSession) {
  const fs::path dir = scratch("png");
  const std::uint64_t before = core::analyze_count();
  ASSERT_EQ(run_render({"--width", "160", "--height", "90", "-q", "-o", (dir / "cmd.png").string()}), 0);
  EXPECT_EQ(core::analyze_count() - before, 1u);
  const auto bytes = render::image::read_file_bytes(dir / "cmd.png", 1 << 24);
  const auto text = render::image::read_png_text(bytes);
  ASSERT_EQ(text.size(), 4u);
  EXPECT_EQ(text[1].key, provenance::kDescription);
  Scene scene = default_scene();
  FigureFlags flags;
  flags.width = 160;
  flags.height = 90;
  prepare_still(scene, flags);
  const FigureRequest r = still_request(scene, text[3].value);
  EXPECT_EQ(text[1].value, request_alt_text(r));  // what the GL backend drew, as the CPU lays it out
  EXPECT_EQ(figure_bytes(r), bytes);  // the same pixels and chunks as the command wrote
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rotviz::app
