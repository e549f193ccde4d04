// SPDX-License-Identifier: MIT
// Issue 22, colours: no two elements of one shipped scene share a hue family. Each scene of
// assets/scenes is built as a figure (a still; derivation's and euler_steps' stages all shown)
// in the light and the dark theme, and every pair of the colours its lines are drawn in (the
// pens of its arrows, arcs and polylines) must differ by ΔE₀₀ ≥ 20; in the colour-blind palette
// also by ≥ 12 under each simulated dichromacy, except the one pair of kShortOfTwelve (the
// search found no palette that meets 12 for it too and keeps every line at 3:1), which must still
// keep ≥ 10.5 and is named with its measure. Not compared: a body's own edges (they
// outline an area, told apart by it), dashed drop lines (told apart by their dashes), the
// travelled trace (v₁'s colour, by design), and an element drawn in another's exact colour (the
// right-angle mark in the rhombus's: one construction).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/color_science.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/figure.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rotviz;
using render::figure::ColorVision;

struct Ink {
  render::figure::Element element;
  glm::vec3 color;
};

/// The line colours of a figure, one entry per distinct colour (the first element drawn in it).
std::vector<Ink> line_inks(const render::figure::Figure& fig) {
  std::vector<Ink> out;
  auto add = [&](render::figure::Element e, const render::figure::Pen& pen) {
    if (pen.dash) return;
    const glm::vec3 c(pen.color);
    for (const Ink& i : out)
      if (i.color == c) return;
    out.push_back({e, c});
  };
  for (const render::figure::Primitive& p : fig.primitives) {
    if (const auto* a = std::get_if<render::figure::Arrow>(&p)) add(a->element, a->pen);
    if (const auto* a = std::get_if<render::figure::Arc>(&p); a && a->role != render::figure::LineRole::trace) add(a->element, a->pen);
    if (const auto* l = std::get_if<render::figure::Polyline>(&p);
        l && l->role != render::figure::LineRole::outline && l->role != render::figure::LineRole::section)
      add(l->element, l->pen);
  }
  return out;
}

/// The pair of the colour-blind palette below 12 under one simulation (measured: docs/guide/render.md
/// "Colours"): in the dark theme under tritanopia P's path and v₁ (11.8).
struct ShortPair {
  const char* a;
  const char* b;
  ColorVision vision;
  render::figure::Theme theme;
};
constexpr ShortPair kShortOfTwelve[] = {
    {"path", "v1", ColorVision::tritanopia, render::figure::Theme::dark},
};
constexpr double kShortFloor = 10.5;

bool short_of_twelve(std::string_view a, std::string_view b, ColorVision v, render::figure::Theme t) {
  for (const ShortPair& s : kShortOfTwelve)
    if (s.vision == v && s.theme == t && ((a == s.a && b == s.b) || (a == s.b && b == s.a))) return true;
  return false;
}

/// The pairs closer than `threshold` (under `vision`, or normally); under a simulation the pairs
/// of kShortOfTwelve for `theme` are held to kShortFloor instead.
std::string close_pairs(const std::vector<Ink>& inks, double threshold, const ColorVision* vision,
                        render::figure::Theme theme = render::figure::Theme::light) {
  std::string out;
  for (std::size_t i = 0; i < inks.size(); ++i)
    for (std::size_t k = i + 1; k < inks.size(); ++k) {
      glm::vec3 a = inks[i].color, b = inks[k].color;
      if (vision) a = render::figure::simulate_color_vision(a, *vision), b = render::figure::simulate_color_vision(b, *vision);
      const double d = render::figure::ciede2000(a, b);
      const bool short_pair = vision && short_of_twelve(render::figure::element_name(inks[i].element),
                                                        render::figure::element_name(inks[k].element), *vision, theme);
      if (d < (short_pair ? kShortFloor : threshold))
        out += std::string(render::figure::element_name(inks[i].element)) + "/" + std::string(render::figure::element_name(inks[k].element)) +
               " " + std::to_string(d) + "; ";
    }
  return out;
}


TEST(ScenePalette, NoTwoElementsOfAShippedSceneShareAHueFamily) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(ROTVIZ_SCENES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    const app::Scene scene = app::load_scene(entry.path());
    const auto analysis = core::analyze(scene.rotation, scene.point);
    for (const render::figure::Theme theme : {render::figure::Theme::light, render::figure::Theme::dark})
      for (const bool colorblind : {false, true}) {
        render::figure::FigureOptions o = scene.figure;
        o.style.theme = theme;
        o.style.colorblind_safe = colorblind;
        // Every stage of a staged animation is shown at its end: the still has them all.
        const render::figure::Figure fig = render::figure::build_figure(render::figure::figure_input(analysis, scene.rotation), o,
                                                        render::figure::make_body(o.body));
        const std::vector<Ink> inks = line_inks(fig);
        const std::string where = entry.path().stem().string() + (theme == render::figure::Theme::dark ? " dark" : " light") +
                                  (colorblind ? " colorblind" : "");
        EXPECT_GE(inks.size(), 3u) << where;
        EXPECT_EQ(close_pairs(inks, 20.0, nullptr), "") << where;
        if (colorblind)
          for (ColorVision v : {ColorVision::deuteranopia, ColorVision::protanopia, ColorVision::tritanopia})
            EXPECT_EQ(close_pairs(inks, 12.0, &v, theme), "") << where << ", simulated vision " << static_cast<int>(v);
      }
  }
  EXPECT_GE(scenes, 9);
}

}  // namespace
