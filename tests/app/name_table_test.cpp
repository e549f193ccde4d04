// SPDX-License-Identifier: MIT
// Enum ↔ name tables (rotviz/text/name_table.hpp): one table per enum, read by the scene file, the
// flags and the explorer, written by the TOML writer and the manifest.
#include <gtest/gtest.h>

#include <string>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/flags/named_value.hpp"
#include "rotviz/app/scene/animation.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/figure/option_names.hpp"

namespace rotviz::app {
namespace {

TEST(NameTable, EveryNameRoundTrips) {
  for (const auto& n : render::figure::kThemeNames) EXPECT_EQ(text::name_of(render::figure::kThemeNames, *text::value_named(render::figure::kThemeNames, n.name)), n.name);
  for (const auto& n : render::figure::kProjectionNames) EXPECT_EQ(text::name_of(render::figure::kProjectionNames, n.value), n.name);
  for (const auto& n : render::figure::kBodyKindNames) EXPECT_EQ(text::name_of(render::figure::kBodyKindNames, n.value), n.name);
  for (const auto& n : kPathNames) EXPECT_EQ(text::name_of(kPathNames, n.value), n.name);
  for (const auto& n : kEasingNames) EXPECT_EQ(text::name_of(kEasingNames, n.value), n.name);
  EXPECT_EQ(text::name_of(kShardLayoutNames, true), "contiguous");
  EXPECT_EQ(*text::value_named(kEasingNames, "ease-in-out"), Easing::ease_in_out);
  EXPECT_FALSE(text::value_named(render::figure::kThemeNames, "Dark").has_value());  // names are exact
  EXPECT_EQ(text::name_of(render::figure::kBodyKindNames, render::figure::BodyKind::mesh), "");  // a mesh has no kind name
  EXPECT_EQ(path_name(AnimationPath::cayley), std::string("cayley"));
  EXPECT_EQ(easing_name(Easing::linear), std::string("linear"));
}

TEST(NameTable, ListsForMessages) {
  EXPECT_EQ(text::names(render::figure::kThemeNames), "light, dark");
  EXPECT_EQ(text::names(render::figure::kProjectionNames, ", ", " or "), "orthographic or perspective");
  constexpr text::Named<int> three[] = {{"a", 1}, {"b", 2}, {"c", 3}};
  EXPECT_EQ(text::names(three, ", ", " or "), "a, b or c");
}

TEST(NameTable, AFlagNamesOneOrIsBadInput) {
  EXPECT_EQ(named(render::figure::kThemeNames, std::optional<std::string>("dark"), "--theme", "theme"), render::figure::Theme::dark);
  EXPECT_FALSE(named(render::figure::kThemeNames, std::nullopt, "--theme", "theme").has_value());
  try {
    (void)named(kPathNames, std::optional<std::string>("straight\x1b"), "--path", "path");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--path: unknown path \"straight\\x1b\" (geodesic or cayley)");
  }
}

TEST(NameTable, TheSceneFileReadsTheSameNames) {
  const Scene dark = parse_scene("[style]\ntheme = \"dark\"\n[animation]\neasing = \"ease-in-out\"\n", "t.toml", ".", {});
  EXPECT_EQ(dark.figure.style.theme, render::figure::Theme::dark);
  EXPECT_EQ(dark.animation.easing, Easing::ease_in_out);
  try {
    (void)parse_scene("[camera]\nprojection = \"fisheye\"\n", "t.toml", ".", {});
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown value \"fisheye\" (one of: orthographic, perspective)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rotviz::app
