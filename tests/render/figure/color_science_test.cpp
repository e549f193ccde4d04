// SPDX-License-Identifier: MIT
// Colour measures (rotviz/render/figure/color_science.hpp): CIEDE2000 against the 34 test pairs
// of Sharma, Wu & Dalal (2005), Table 1; the Machado et al. (2009) simulations on colours whose
// fate is known; the label ink's contrast; and the figure's palettes measured with them —
// elements that can touch differ by ΔE₀₀ ≥ 20 in both themes, and the colour-blind palette keeps
// them apart under simulated deuteranopia, protanopia and tritanopia.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "rotviz/render/figure/color_science.hpp"
#include "rotviz/render/figure/layout.hpp"
#include "rotviz/render/figure/palette.hpp"

namespace {

using namespace rotviz::render;

struct SharmaPair {
  figure::Lab x, y;
  double delta_e;
};

// Sharma, Wu, Dalal, Color Res. Appl. 30 (2005), Table 1 (L*, a*, b* of each pair; ΔE₀₀ to 4 places).
const SharmaPair kSharma[] = {
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, MatchesSharmaWuDalalTestData) {
  int i = 1;
  for (const SharmaPair& p : kSharma) {
    // The paper gives 4 decimals; the formula is symmetric, so both orders must match.
    EXPECT_NEAR(figure::ciede2000(p.x, p.y), p.delta_e, 5e-5) << "pair " << i;
    EXPECT_NEAR(figure::ciede2000(p.y, p.x), p.delta_e, 5e-5) << "pair " << i << " reversed";
    ++i;
  }
}

TEST(Ciede2000, SrgbToLabOfKnownColours) {
  const figure::Lab white = figure::srgb_to_lab({1, 1, 1}), black = figure::srgb_to_lab({0, 0, 0}), red = figure::srgb_to_lab({1, 0, 0});
  EXPECT_NEAR(white.L, 100.0, 1e-3);
  EXPECT_NEAR(white.a, 0.0, 1e-3);
  EXPECT_NEAR(white.b, 0.0, 1e-3);
  EXPECT_NEAR(black.L, 0.0, 1e-9);
  // sRGB red in CIELAB (D65): (53.24, 80.09, 67.20).
  EXPECT_NEAR(red.L, 53.24, 0.01);
  EXPECT_NEAR(red.a, 80.09, 0.02);
  EXPECT_NEAR(red.b, 67.20, 0.02);
  EXPECT_NEAR(figure::ciede2000(glm::vec3(1, 1, 1), glm::vec3(0, 0, 0)), 100.0, 1e-3);
}

TEST(ColorVision, DichromatsConfuseTheirConfusionPairs) {
  // Red and green, far apart for normal vision, nearly merge for protanopes and deuteranopes and
  // stay apart for tritanopes; blue and green (a tritan pair) get closer only for tritanopes.
  const glm::vec3 red(0.80f, 0.25f, 0.20f), green(0.35f, 0.60f, 0.20f);
  const double normal = figure::ciede2000(red, green);
  const double protan = figure::ciede2000(figure::simulate_color_vision(red, figure::ColorVision::protanopia),
                                  figure::simulate_color_vision(green, figure::ColorVision::protanopia));
  const double deutan = figure::ciede2000(figure::simulate_color_vision(red, figure::ColorVision::deuteranopia),
                                  figure::simulate_color_vision(green, figure::ColorVision::deuteranopia));
  const double tritan = figure::ciede2000(figure::simulate_color_vision(red, figure::ColorVision::tritanopia),
                                  figure::simulate_color_vision(green, figure::ColorVision::tritanopia));
  EXPECT_GT(normal, 30.0);
  EXPECT_LT(protan, 0.5 * normal);
  EXPECT_LT(deutan, 0.5 * normal);
  EXPECT_GT(tritan, 0.6 * normal);
  // Greys are unchanged by every simulation (each matrix row sums to 1).
  for (figure::ColorVision k : {figure::ColorVision::deuteranopia, figure::ColorVision::protanopia, figure::ColorVision::tritanopia}) {
    const glm::vec3 g = figure::simulate_color_vision(glm::vec3(0.5f), k);
    EXPECT_NEAR(g.r, 0.5f, 2e-3f);
    EXPECT_NEAR(g.g, 0.5f, 2e-3f);
    EXPECT_NEAR(g.b, 0.5f, 2e-3f);
  }
}

TEST(ReadableInk, ReachesTheContrastAndKeepsGoodColours) {
  const glm::vec3 white(1.0f), dark(0.10f, 0.11f, 0.13f);
  const glm::vec3 orange(0.95f, 0.55f, 0.05f);  // 2.2:1 on white
  ASSERT_LT(figure::contrast_ratio(orange, white), 4.5);
  const glm::vec3 ink = figure::readable_ink(orange, white, 4.5);
  EXPECT_GE(figure::contrast_ratio(ink, white), 4.5);
  EXPECT_LT(figure::contrast_ratio(ink, white), 4.7);  // just enough, not black
  EXPECT_GT(ink.r, ink.g);                     // still orange: red > green > blue
  EXPECT_GT(ink.g, ink.b);
  const glm::vec3 navy(0.1f, 0.2f, 0.5f);
  EXPECT_EQ(figure::readable_ink(navy, white, 4.5), navy);  // already readable: unchanged
  const glm::vec3 light = figure::readable_ink(navy, dark, 4.5);
  EXPECT_GE(figure::contrast_ratio(light, dark), 4.5);
  EXPECT_GT(light.b, light.r);
}

// ---- the palettes ------------------------------------------------------------------------------

/// The elements that can touch: every line and arrow of notes §1–3 meets another at C, at P₀ or
/// P₁, or crosses it in some view. (The body's faces, its edges and D's fill are areas under
/// them, told apart by the halo and the theme; the path circle is thin grey, the lines' backdrop.)
std::vector<std::pair<const char*, glm::vec3>> touching(const figure::Palette& p) {
  return {{"ink (ω, C)", p.ink}, {"frame", p.frame},     {"v0", p.v0},           {"v1", p.v1},
          {"d_plus", p.d_plus},  {"d_minus", p.d_minus}, {"rhombus", p.rhombus}, {"arc φ", p.arc},
          {"c2", p.c2},          {"c3", p.c3},           {"v0*", p.v0_star},     {"v1*", p.v1_star},
          {"rim of D", p.plane_edge}, {"compare", p.compare}};
}

/// The pairs closer than `threshold` (seen through `vision`, or normally), as text.
std::string close_pairs(const figure::Palette& p, double threshold, const figure::ColorVision* vision) {
  const auto els = touching(p);
  std::string out;
  for (std::size_t i = 0; i < els.size(); ++i)
    for (std::size_t k = i + 1; k < els.size(); ++k) {
      glm::vec3 a = els[i].second, b = els[k].second;
      if (vision) a = figure::simulate_color_vision(a, *vision), b = figure::simulate_color_vision(b, *vision);
      const double d = figure::ciede2000(a, b);
      if (d < threshold) out += std::string(els[i].first) + "/" + els[k].first + " " + std::to_string(d) + "; ";
    }
  return out;
}

// ΔE₀₀ ≥ 20 between the line colours of each shipped scene, in both themes (issue 22: per scene —
// fifteen deep colours for 3:1 on a white page cannot all be 20 apart): tests/app/scene_palette_test.cpp.

TEST(Palette, ColorblindPaletteKeepsElementsApartForDichromats) {
  // Machado et al. (2009) severity 1: full dichromacy, the hardest case. The pairs that share a
  // scene are held to ΔE₀₀ ≥ 20 normally and ≥ 12 simulated per shipped scene
  // (tests/app/scene_palette_test.cpp); colours that never meet in a scene (the triad F and d±)
  // may be alike. Here: the pairs in both themes under each dichromacy.
  for (figure::Theme theme : {figure::Theme::light, figure::Theme::dark}) {
    figure::StyleOptions style;
    style.theme = theme;
    style.colorblind_safe = true;
    const figure::Palette p = figure::make_palette(style);
    for (figure::ColorVision v : {figure::ColorVision::deuteranopia, figure::ColorVision::protanopia, figure::ColorVision::tritanopia}) {
      const auto sim = [&](glm::vec3 c) { return figure::simulate_color_vision(c, v); };
      EXPECT_GE(figure::ciede2000(sim(p.d_plus), sim(p.d_minus)), 12.0) << int(theme) << " " << int(v);  // both mid-grey before
      EXPECT_GE(figure::ciede2000(sim(p.v1_star), sim(p.arc)), 12.0) << int(theme) << " " << int(v);     // 8.8 under tritanopia before
      EXPECT_GE(figure::ciede2000(sim(p.v1), sim(p.arc)), 12.0) << int(theme) << " " << int(v);
    }
  }
  // The case: v₁, v₁* and φ, all orange before.
  figure::StyleOptions style;
  style.colorblind_safe = true;
  const figure::Palette p = figure::make_palette(style);
  const figure::ColorVision deutan = figure::ColorVision::deuteranopia;
  EXPECT_GE(figure::ciede2000(figure::simulate_color_vision(p.v1, deutan), figure::simulate_color_vision(p.arc, deutan)), 10.0);
  EXPECT_GE(figure::ciede2000(figure::simulate_color_vision(p.v1_star, deutan), figure::simulate_color_vision(p.arc, deutan)), 10.0);
}

TEST(Palette, LabelInksReachWcagAaOnTheBackground) {
  for (figure::Theme theme : {figure::Theme::light, figure::Theme::dark})
    for (bool cb : {false, true}) {
      figure::StyleOptions style;
      style.theme = theme;
      style.colorblind_safe = cb;
      const figure::Palette p = figure::make_palette(style);
      for (const auto& [name, c] : touching(p))
        EXPECT_GE(figure::contrast_ratio(figure::readable_ink(c, p.background, 5.0), p.background), 5.0) << name;
    }
}

}  // namespace
