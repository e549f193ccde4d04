// SPDX-License-Identifier: MIT
// What a stage caption may hold (rotviz/render/figure/caption.hpp), checked when a scene is read,
// before any backend: the panel font's characters — printable ASCII, the panel's words, kCaptionGlyphs.
#include <gtest/gtest.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/figure/caption.hpp"

namespace rotviz::app {
namespace {

TEST(Caption, ThePanelFontsCharactersPass) {
  EXPECT_FALSE(render::figure::unprintable_in_panel("φ₁ → α, |v₀| = |v₁| ± 0.5°").has_value());
  EXPECT_FALSE(render::figure::unprintable_in_panel(render::figure::kCaptionGlyphs).has_value());
  EXPECT_FALSE(render::figure::unprintable_in_panel("").has_value());
}

TEST(Caption, TheFirstOtherCharacterIsNamed) {
  EXPECT_EQ(render::figure::unprintable_in_panel("ab日本"), U'日');
  EXPECT_EQ(render::figure::unprintable_in_panel("a\tb"), U'\t');        // a control character
  EXPECT_EQ(render::figure::unprintable_in_panel("ok \xF0\x9F\x98\x80"), U'\U0001F600');  // beyond the BMP
  EXPECT_EQ(render::figure::unprintable_in_panel("bad \xFF"), U'\uFFFD');        // a bad byte
}

TEST(Caption, TheSceneReaderRefusesOne) {
  const std::string scene = "[animation]\n[[animation.stages]]\nseconds = 1\ncaption = \"x ✓\"\n";
  try {
    (void)parse_scene(scene, "t.toml", ".", {});
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("the panel's font cannot print the character U+2713"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rotviz::app
