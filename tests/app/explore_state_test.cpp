// SPDX-License-Identifier: MIT
// The explorer's state (rotviz/app/explore/state.hpp): query parameters parsed as the CLI's flags,
// with the CLI's messages, and the scene TOML that remakes the view.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/explore/state.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/explore/request_guard.hpp"

namespace rotviz::app {
namespace {

SceneLibrary library() {
  SceneLibrary lib;
  lib.scenes.push_back(default_scene());
  return lib;
}

std::string error_of(const QueryParams& params) {
  try {
    parse_explore_state(params, library());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ExploreState, BadValuesGetTheCliMessage) {
  // The message `rotviz render --matrix 1,2,3` prints, from the CLI's own code.
  FigureFlags flags;
  flags.rotation.matrix = "1,2,3";
  Scene scene = default_scene();
  std::string cli;
  try {
    apply_figure_flags(flags, scene);
  } catch (const UsageError& e) {
    cli = e.what();
  }
  ASSERT_FALSE(cli.empty());
  EXPECT_EQ(error_of({{"matrix", "1,2,3"}}), cli);
  EXPECT_EQ(error_of({{"matrix", "1,0,0; 0,1,0; 0,0,-1"}}).rfind("--matrix: not a rotation", 0), 0u);
  EXPECT_EQ(error_of({{"axis", "0,0,1"}}), "--axis: needs --angle (the rotation angle about the axis)");
  EXPECT_EQ(error_of({{"theme", "blue"}}), "--theme: unknown theme \"blue\" (light or dark)");
  EXPECT_EQ(error_of({{"axis", "0,0,1"}, {"angle", "30"}, {"gibbs", "0,0,1"}}),
            "--axis/--angle and --gibbs both give the rotation; give only one");
}

TEST(ExploreState, RefusesWhatTheCliWouldNotTakeAndFiles) {
  EXPECT_EQ(error_of({{"foo", "1"}}).rfind("unknown parameter \"foo\"", 0), 0u);
  EXPECT_EQ(error_of({{"help", "1"}}).rfind("unknown parameter \"help\"", 0), 0u);
  EXPECT_EQ(error_of({{"Angle", "1"}}).rfind("unknown parameter \"Angle\"", 0), 0u);
  // A request is written by anyone: its control characters escaped, its UTF-8 kept, a long name
  // cut at a code point with its length.
  EXPECT_EQ(error_of({{"fooφ\x1b[2J\xff", "1"}}).rfind("unknown parameter \"fooφ\\x1b[2J\uFFFD\"", 0), 0u)
      << error_of({{"fooφ\x1b[2J\xff", "1"}});
  std::string long_name = "a";
  for (int i = 0; i < 30; ++i) long_name += "φ";
  EXPECT_EQ(error_of({{long_name, "1"}}).rfind("unknown parameter \"" + long_name.substr(0, 39) + "… (61 bytes)\"", 0), 0u)
      << error_of({{long_name, "1"}});
  EXPECT_EQ(error_of({{"allow-path", "/etc"}}).rfind("allow-path: not accepted", 0), 0u);
  EXPECT_EQ(error_of({{"scene", "../../etc/passwd"}}).rfind("scene: no scene named", 0), 0u);
  EXPECT_EQ(error_of({{"angle", "1"}, {"angle", "2"}}), "angle: given twice");
  EXPECT_EQ(error_of({{"width", "8192"}, {"height", "8192"}, {"supersample", "4"}}).rfind("--width/--height/--supersample:", 0), 0u);
}

TEST(ExploreState, SwitchesTakeOneOrZero) {
  EXPECT_FALSE(parse_explore_state({{"no-overlay", "1"}}, library()).scene.figure.overlay.enabled);
  EXPECT_FALSE(parse_explore_state({{"no-overlay", ""}}, library()).scene.figure.overlay.enabled);
  EXPECT_TRUE(parse_explore_state({{"no-overlay", "0"}}, library()).scene.figure.overlay.enabled);
  EXPECT_EQ(error_of({{"no-overlay", "2"}}), "--no-overlay: a switch takes 1 or 0, got \"2\"");
}

TEST(ExploreState, PathParameterAndPose) {
  const auto s = parse_explore_state({{"axis", "0,0,1"}, {"angle", "120"}, {"t", "0.5"}}, library());
  double angle = 0;
  const Eigen::Matrix3d pose = explore_pose(s, &angle);
  EXPECT_NEAR(angle, std::numbers::pi / 3, 1e-12);  // geodesic: φ(t) = tφ
  EXPECT_NEAR(pose(0, 0), 0.5, 1e-12);
  const auto c = parse_explore_state({{"axis", "0,0,1"}, {"angle", "120"}, {"t", "0.5"}, {"path", "cayley"}}, library());
  explore_pose(c, &angle);
  EXPECT_NEAR(angle, 2 * std::atan(0.5 * std::tan(std::numbers::pi / 3)), 1e-12);  // 2 atan(t tan(φ/2))
  EXPECT_EQ(error_of({{"t", "1.5"}}), "t: must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of({{"path", "straight"}}), "path: unknown path \"straight\" (geodesic or cayley)");
  EXPECT_EQ(error_of({{"axis", "0,0,1"}, {"angle", "180"}, {"t", "0.5"}, {"path", "cayley"}}).rfind("path: the Cayley path does not exist", 0), 0u);
}

TEST(ExploreState, ShowListsExactlyTheElementsDrawn) {
  const auto s = parse_explore_state({{"show", "axis,v0"}}, library());
  EXPECT_TRUE(s.scene.figure.show.axis);
  EXPECT_TRUE(s.scene.figure.show.v0);
  EXPECT_FALSE(s.scene.figure.show.body);
  EXPECT_FALSE(s.scene.figure.show.labels);
  EXPECT_EQ(error_of({{"show", "axis,nothing"}}).rfind("show: unknown element \"nothing\"", 0), 0u);
}

TEST(ExploreState, TheCacheKeyIgnoresTheClient) {
  const auto a = parse_explore_state({{"angle", "30"}, {"axis", "0,0,1"}, {"client", "x"}, {"seq", "4"}}, library());
  const auto b = parse_explore_state({{"axis", "0,0,1"}, {"angle", "30"}}, library());
  EXPECT_EQ(a.canonical, b.canonical);
  EXPECT_EQ(a.client, "x");
  EXPECT_EQ(a.seq, 4u);
  EXPECT_NE(a.canonical, parse_explore_state({{"axis", "0,0,1"}, {"angle", "31"}}, library()).canonical);
  EXPECT_EQ(error_of({{"seq", "-1"}}), "seq: expected a whole number ≥ 0, got \"-1\"");
}

TEST(ExploreState, TheSceneTomlRemakesTheView) {
  const auto s = parse_explore_state({{"euler", "ZYX:31,-20,7"}, {"point", "0.3,-1,2"}, {"theme", "dark"},
                                      {"azimuth", "12.5"}, {"elevation", "-33"}, {"width", "321"}, {"height", "123"},
                                      {"no-overlay", "1"}, {"show", "body,axis,labels"}, {"colorblind", "1"}},
                                     library());
  const Scene back = parse_scene(explore_scene_toml(s), "back.toml", ".");
  EXPECT_EQ(back.rotation, s.scene.rotation);  // the same doubles, bit for bit
  EXPECT_EQ(back.point, s.scene.point);
  const auto& f = back.figure;
  EXPECT_EQ(f.style.theme, render::figure::Theme::dark);
  EXPECT_TRUE(f.style.colorblind_safe);
  EXPECT_EQ(f.camera.azimuth_deg, 12.5);
  EXPECT_EQ(f.camera.elevation_deg, -33);
  EXPECT_EQ(f.output.width, 321);
  EXPECT_EQ(f.output.height, 123);
  EXPECT_FALSE(f.overlay.enabled);
  for (const auto& e : render::figure::kElementNames) EXPECT_EQ(f.show.*(e.member), s.scene.figure.show.*(e.member)) << e.name;
}

TEST(ExploreState, AnalysisJsonCarriesEveryForm) {
  const auto j = explore_analysis_json(parse_explore_state({{"axis", "0,0,2"}, {"angle", "90"}}, library()));
  const auto& f = j["explore"]["forms"];
  EXPECT_NEAR(f["angle_deg"].get<double>(), 90, 1e-12);
  EXPECT_NEAR(f["axis"][2].get<double>(), 1, 1e-15);
  EXPECT_NEAR(f["quaternion"][0].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(f["gibbs"][2].get<double>(), 1, 1e-12);  // tan 45°
  EXPECT_NEAR(f["rotvec_deg"][2].get<double>(), 90, 1e-12);
  EXPECT_TRUE(j["explore"]["t"].is_null());
  EXPECT_NEAR(j["angle_deg"].get<double>(), 90, 1e-12);  // analyze --json's own keys are there too
}

// The page's style controls follow the scene unless the user set them: the view says its style.
TEST(ExploreState, AnalysisJsonCarriesTheStyle) {
  const auto plain = explore_analysis_json(parse_explore_state({}, library()))["explore"];
  EXPECT_EQ(plain["theme"], "light");
  EXPECT_EQ(plain["projection"], "orthographic");
  EXPECT_EQ(plain["overlay"], true);
  EXPECT_EQ(plain["colorblind"], false);
  EXPECT_EQ(plain["supersample"], 1);
  const auto set = explore_analysis_json(parse_explore_state({{"theme", "dark"}, {"projection", "perspective"},
      {"no-overlay", "1"}, {"colorblind", "1"}, {"transparent", "1"}, {"supersample", "2"}}, library()))["explore"];
  EXPECT_EQ(set["theme"], "dark");
  EXPECT_EQ(set["projection"], "perspective");
  EXPECT_EQ(set["overlay"], false);
  EXPECT_EQ(set["colorblind"], true);
  EXPECT_EQ(set["transparent"], true);
  EXPECT_EQ(set["supersample"], 2);
}

TEST(ExploreRequestGuard, HostMustNameThisServer) {
  EXPECT_TRUE(names_this_server("127.0.0.1:8080", "127.0.0.1", 8080));
  EXPECT_TRUE(names_this_server("localhost:8080", "127.0.0.1", 8080));
  EXPECT_TRUE(names_this_server("LOCALHOST:8080", "127.0.0.1", 8080));
  EXPECT_TRUE(names_this_server("[::1]:8080", "::1", 8080));
  EXPECT_TRUE(names_this_server("mybox:8080", "mybox", 8080));  // the --host name
  EXPECT_TRUE(names_this_server("127.0.0.1", "127.0.0.1", 80));
  EXPECT_FALSE(names_this_server("evil.example:8080", "127.0.0.1", 8080));  // DNS rebinding
  EXPECT_FALSE(names_this_server("127.0.0.1:8081", "127.0.0.1", 8080));
  EXPECT_FALSE(names_this_server("127.0.0.1", "127.0.0.1", 8080));
  EXPECT_FALSE(names_this_server("127.0.0.1:8080.evil.example", "127.0.0.1", 8080));
  EXPECT_FALSE(names_this_server("127.0.0.1:", "127.0.0.1", 8080));
  EXPECT_FALSE(names_this_server("[::1", "::1", 8080));
  EXPECT_FALSE(names_this_server("::1:8080", "::1", 8080));
  EXPECT_FALSE(names_this_server("", "127.0.0.1", 8080));
}

TEST(ExploreRequestGuard, RefusesOtherSitesAndManyRanges) {
  RequestHeaders ok;
  ok.host = "127.0.0.1:9000";
  EXPECT_FALSE(refuse(ok, "127.0.0.1", 9000));
  RequestHeaders h = ok;
  h.host.reset();
  EXPECT_EQ(refuse(h, "127.0.0.1", 9000)->status, 403);
  h = ok;
  h.origin = "http://evil.example";
  EXPECT_EQ(refuse(h, "127.0.0.1", 9000)->status, 403);
  h.origin = "null";
  EXPECT_EQ(refuse(h, "127.0.0.1", 9000)->status, 403);
  h.origin = "http://127.0.0.1:9000";
  EXPECT_FALSE(refuse(h, "127.0.0.1", 9000));
  h.sec_fetch_site = "cross-site";
  EXPECT_EQ(refuse(h, "127.0.0.1", 9000)->status, 403);
  h.sec_fetch_site = "same-origin";
  h.ranges = 2;
  EXPECT_EQ(refuse(h, "127.0.0.1", 9000)->status, 416);
}

TEST(ExploreState, LabelFontIsAFamilyNeverAFile) {
  EXPECT_TRUE(is_font_family_name("STIXGeneral"));
  EXPECT_TRUE(is_font_family_name("Latin Modern Roman"));
  for (const char* bad : {"/etc/passwd", "../x", "x.ttf", "X.OTF", "a:weight=200", "a\\b", "", "a\nb"})
    EXPECT_FALSE(is_font_family_name(bad)) << bad;
}

}  // namespace
}  // namespace rotviz::app
