// SPDX-License-Identifier: MIT
// `rotviz scene` reads the scene back from each format a figure can be (rotviz/app/output/recorded_scene.hpp):
// a PNG's text chunks, an SVG's <metadata> and a PDF's document information, written the way
// rotviz/render/vector writes them (literal and UTF-16BE hex strings as cairo 1.16 does).
#include <gtest/gtest.h>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/output/recorded_scene.hpp"
#include "rotviz/render/image/png.hpp"

namespace {

using rotviz::app::read_recorded_scene;

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

const std::string kScene = "# §2 Cayley's rhombus: d⁻ ⊥ d⁺ & <φ>\n[camera]\nazimuth = -95\n";

TEST(RecordedScene, PngTextChunks) {
  rotviz::render::image::PngEncodeOptions png;
  png.text = {{"rotviz:scene", kScene}, {"rotviz:flags", "--width=64"}, {"rotviz:frame", "0 of 3"}};
  const auto r = read_recorded_scene(rotviz::render::image::encode_png(rotviz::render::image::Image(2, 2), png), "a.png");
  EXPECT_EQ(r.format, "PNG");
  EXPECT_EQ(r.scene, kScene);
  EXPECT_EQ(r.flags, "--width=64");
  EXPECT_TRUE(r.frame);
}

TEST(RecordedScene, SvgMetadataWithItsEntities) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\">\n<title>x</title>\n"
      "<metadata><rotviz xmlns=\"https://github.com/rotviz/rotviz\" creator=\"rotviz 0.1.0\" "
      "flags=\"--matrix=&apos;0,-1,0; 1,0,0; 0,0,1&apos; --theme=dark\"><scene># §2 Cayley&apos;s rhombus: d⁻ ⊥ d⁺ "
      "&amp; &lt;φ&gt;\n[camera]\nazimuth = -95\n</scene></rotviz></metadata>\n<path d=\"M0 0\"/></svg>\n";
  const auto r = read_recorded_scene(bytes(svg), "a.svg");
  EXPECT_EQ(r.format, "SVG");
  EXPECT_EQ(r.scene, kScene);
  EXPECT_EQ(r.flags, "--matrix='0,-1,0; 1,0,0; 0,0,1' --theme=dark");
}

TEST(RecordedScene, PdfInfoLiteralAndUtf16HexStrings) {
  // "A§\n" as UTF-16BE with its byte-order mark, and one character beyond the BMP (U+1D711, 𝜑).
  const std::string pdf = "%PDF-1.5\n1 0 obj\n<< /Producer (cairo 1.16.0 \\(https://cairographics.org\\))\n"
                          "   /Subject <FEFF004100A7000AD835DF11>\n   /Keywords (--width=64 --theme=dark\\051)\n>>\nendobj\n%%EOF\n";
  const auto r = read_recorded_scene(bytes(pdf), "a.pdf");
  EXPECT_EQ(r.format, "PDF");
  EXPECT_EQ(r.scene, "A§\n\xF0\x9D\x9C\x91");
  EXPECT_EQ(r.flags, "--width=64 --theme=dark)");
}

TEST(RecordedScene, PdfSceneIsItsOwnKeyAndTheSubjectIsTheAltText) {
  // Since issue 11 the Subject is the alt text and the scene is /RotvizScene (added by an
  // incremental update, so it comes after the Subject); either order is read right.
  const std::string pdf = "%PDF-1.5\n1 0 obj\n<< /Subject (A rotation by phi = 100\\260)\n"
                          "   /RotvizScene <FEFF0041>\n>>\nendobj\n%%EOF\n";
  EXPECT_EQ(read_recorded_scene(bytes(pdf), "a.pdf").scene, "A");
  const std::string before = "%PDF-1.5\n1 0 obj\n<< /RotvizScene <FEFF0042> /Subject (alt) >>\nendobj\n%%EOF\n";
  EXPECT_EQ(read_recorded_scene(bytes(before), "a.pdf").scene, "B");
}

TEST(RecordedScene, DamagedReferencesAndSurrogatesDoNotThrow) {
  const std::string svg = "<svg><metadata><rotviz flags=\"&#99999999999;\"><scene>&#x41;&#xZZ;&bogus;&#1114112;</scene>"
                          "</rotviz></metadata></svg>";
  const auto r = read_recorded_scene(bytes(svg), "a.svg");
  EXPECT_EQ(r.scene, "A&#xZZ;&bogus;&#1114112;");  // what is no character stays as written
  EXPECT_EQ(r.flags, "&#99999999999;");
  const auto pdf = read_recorded_scene(bytes("%PDF-1.4\n<< /Subject <FEFFD83500410041DC00> >>\n"), "a.pdf");
  EXPECT_EQ(pdf.scene, "\xEF\xBF\xBD" "AA" "\xEF\xBF\xBD");  // lone halves of a pair become U+FFFD
}

TEST(RecordedScene, FilesWithoutASceneAreUsageErrors) {
  EXPECT_THROW(read_recorded_scene(bytes("hello"), "a.txt"), rotviz::app::UsageError);
  EXPECT_THROW(read_recorded_scene(bytes("<svg></svg>"), "a.svg"), rotviz::app::UsageError);
  EXPECT_THROW(read_recorded_scene(bytes("%PDF-1.5\n<< /Title (x) >>\n"), "a.pdf"), rotviz::app::UsageError);
  EXPECT_THROW(read_recorded_scene(rotviz::render::image::encode_png(rotviz::render::image::Image(2, 2)), "a.png"),
               rotviz::app::UsageError);
  try {
    read_recorded_scene(bytes("hello"), "a.txt");
  } catch (const rotviz::app::UsageError& e) {
    EXPECT_STREQ(e.what(), "a.txt: not a PNG, SVG or PDF file (rotviz scene reads the figures rotviz render writes)");
  }
}

}  // namespace
