// SPDX-License-Identifier: MIT
// Label typography on the CPU (rotviz/render/figure/label_text.hpp, label_font.hpp): how a label
// splits into italic letters, upright scripts and words; how set_label places them; which files
// fontconfig gives for the default font, a family, a file, and what a bad font says.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_text.hpp"

namespace rotviz::render::figure {
namespace {

std::string faces(const std::vector<LabelRun>& runs) {
  std::string out;
  for (const LabelRun& r : runs) {
    out += r.face == LabelFace::italic ? "i:" : r.face == LabelFace::bold_italic ? "b:" : "u:";
    out += r.text;
    if (r.script) out += r.rise < 0 ? "_" : "^";
    if (r.arrow) out += "→";
    out += ' ';
  }
  return out;
}

TEST(LabelText, LettersAreItalicScriptsUprightWordsUpright) {
  const auto d = VectorDecoration::plain;
  EXPECT_EQ(faces(label_runs("v₀", d)), "i:v u:0_ ");
  EXPECT_EQ(faces(label_runs("d⁺", d)), "i:d u:+^ ");
  EXPECT_EQ(faces(label_runs("d⁻", d)), "i:d u:\u2212^ ");  // a minus sign, not a hyphen
  EXPECT_EQ(faces(label_runs("v₁*", d)), "i:v u:1_ u:\u2217^ ");
  EXPECT_EQ(faces(label_runs("φ(t)", d)), "i:φ u:( i:t u:) ");
  EXPECT_EQ(faces(label_runs("ω", d)), "i:ω ");
  EXPECT_EQ(faces(label_runs("Cayley", d)), "u:Cayley ");
  EXPECT_EQ(faces(label_runs("c₂", d)), "i:c u:2_ ");
  // The PDF's text keeps the label's own characters.
  EXPECT_EQ(label_runs("v₀*", d)[1].source, "₀");
  EXPECT_EQ(label_runs("v₀*", d)[2].source, "*");
}

TEST(LabelText, DecorationMarksTheVectorsOnly) {
  EXPECT_EQ(faces(label_runs("v₀", VectorDecoration::arrow)), "i:v→ u:0_ ");
  EXPECT_EQ(faces(label_runs("ω", VectorDecoration::arrow)), "i:ω→ ");
  EXPECT_EQ(faces(label_runs("D", VectorDecoration::arrow)), "i:D ");
  EXPECT_EQ(faces(label_runs("φ(t)", VectorDecoration::arrow)), "i:φ u:( i:t u:) ");
  EXPECT_EQ(faces(label_runs("d⁺", VectorDecoration::bold)), "b:d u:+^ ");
  EXPECT_EQ(faces(label_runs("C", VectorDecoration::bold)), "i:C ");
  EXPECT_EQ(faces(label_runs("geodesic", VectorDecoration::bold)), "u:geodesic ");
  EXPECT_EQ(parse_vector_decoration("arrow"), VectorDecoration::arrow);
  EXPECT_FALSE(parse_vector_decoration("Arrow"));
}

TEST(LabelText, ScriptsFollowTheirLetterAndStack) {
  // Every run (one character here) half its size wide: 10 px at full size, 7 at script size; ink 8 px high.
  const MeasureRun m = [](const LabelRun&, float size) { return RunMetrics{size / 2.0f, 8.0f}; };
  const SetLabel s = set_label(label_runs("v₀*", VectorDecoration::plain), 20.0f, 16.0f, 4.0f, m);
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.runs[0].x, 0.0f);
  EXPECT_EQ(s.runs[1].x, 10.0f);                  // the subscript right after the v
  EXPECT_EQ(s.runs[1].size, 14.0f);               // kScriptScale of 20
  EXPECT_LT(s.runs[1].rise_px, 0.0f);             // below the baseline
  EXPECT_GT(s.runs[2].rise_px, 0.0f);             // the star above it
  EXPECT_EQ(s.runs[2].x, 10.0f + 1.0f);           // over the zero, past the v's overhang (0.06 × 20)
  EXPECT_EQ(s.width, 18.0f);  // as wide as the wider script reaches: 11 + 7
  EXPECT_GE(s.above, 16.0f);
  EXPECT_GE(s.below, 4.0f);
  const SetLabel a = set_label(label_runs("v₀", VectorDecoration::arrow), 20.0f, 16.0f, 4.0f, m);
  ASSERT_EQ(a.arrows.size(), 1u);
  EXPECT_GT(a.arrows[0].height, 8.0f);  // clear of the letter's ink
  EXPECT_GT(a.arrows[0].x1, a.arrows[0].x0);
  EXPECT_TRUE(s.arrows.empty());
}

TEST(LabelFont, TheDefaultIsStixGeneralThroughFontconfig) {
  const LabelFont& f = LabelFont::find(kDefaultLabelFont);
  EXPECT_EQ(f.family(), "STIXGeneral");
  EXPECT_NE(f.file(LabelFace::italic).find("STIXGeneral-Italic"), std::string::npos) << f.file(LabelFace::italic);
  EXPECT_NE(f.file(LabelFace::upright).find("STIXGeneral-Regular"), std::string::npos) << f.file(LabelFace::upright);
  EXPECT_NE(f.file(LabelFace::bold_italic).find("STIXGeneral-BoldItalic"), std::string::npos);
  // Its italic has the Greek letters of the labels: no fallback.
  EXPECT_EQ(f.file_for(LabelFace::italic, U'ω'), f.file(LabelFace::italic));
  EXPECT_EQ(f.file_for(LabelFace::italic, U'φ'), f.file(LabelFace::italic));
}

TEST(LabelFont, LatinModernTakesItsLowercaseGreekFromAFallback) {
  const LabelFont& f = LabelFont::find("Latin Modern Roman");
  EXPECT_NE(f.file(LabelFace::italic).find("lmroman10-italic"), std::string::npos) << f.file(LabelFace::italic);
  EXPECT_NE(f.file(LabelFace::upright).find("lmroman10-regular"), std::string::npos) << f.file(LabelFace::upright);
  EXPECT_EQ(f.file_for(LabelFace::italic, U'v'), f.file(LabelFace::italic));
  EXPECT_NE(f.file_for(LabelFace::italic, U'ω'), f.file(LabelFace::italic));  // lmroman has no ω
  const auto pieces = f.pieces(LabelFace::italic, "vω");
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].second, "v");
}

TEST(LabelFont, AFileGetsItsFamilysOtherFaces) {
  const LabelFont& f = LabelFont::find("/usr/share/fonts/opentype/stix/STIXGeneral-Italic.otf");
  EXPECT_EQ(f.family(), "STIXGeneral");
  EXPECT_NE(f.file(LabelFace::upright).find("STIXGeneral-Regular"), std::string::npos);
}

TEST(LabelFont, ABadFontIsOneLineNamingItAndWhereItWasLooked) {
  const auto message = [](const std::string& spec) {
    try {
      LabelFont::find(spec);
    } catch (const LabelFontError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string none = message("No Such Font Family");
  EXPECT_NE(none.find("label font \"No Such Font Family\": fontconfig has no such family (looked in /"), std::string::npos) << none;
  EXPECT_EQ(none.find('\n'), std::string::npos);
  EXPECT_EQ(message("/nonexistent/x.otf"), "label font \"/nonexistent/x.otf\": the file is missing");
  const auto dir = std::filesystem::temp_directory_path() / ("rotviz_label_font_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "empty.otf"); }
  { std::ofstream(dir / "junk.ttf") << "not a font at all, just some words"; }
  EXPECT_EQ(message((dir / "empty.otf").string()), "label font \"" + (dir / "empty.otf").string() + "\": the file is empty");
  EXPECT_NE(message((dir / "junk.ttf").string()).find("is not a font FreeType can read"), std::string::npos);
  EXPECT_NE(message(dir.string() + "/").find("not a regular file"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rotviz::render::figure
