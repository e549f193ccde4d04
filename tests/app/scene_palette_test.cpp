// SPDX-License-Identifier: MIT
// Issue 22, colours: no two elements of one shipped scene share a hue family. Each scene of
// assets/scenes is built as a figure (a still; derivation's and euler_steps' stages all shown)
// in the light and the dark theme, and every pair of the colours its lines are drawn in (the
// pens of its arrows, arcs and polylines) must differ by ΔE₀₀ ≥ 20. (The colour-blind palette's
// ≥ 20 normal and ≥ 12 under simulated dichromacy, per scene, is not reached yet: the
// colour-blind palette keeps its global ≥ 10, tests/render/figure/color_science_test.cpp; the
// check below is ready for it: kColorblindPerScene.) Not compared: a body's own edges (they
// outline an area, told apart by it), dashed drop lines (told apart by their dashes), the
// travelled trace (v₁'s colour, by design), and an element drawn in another's exact colour (the
// right-angle mark in the rhombus's: one construction).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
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
using render::ColorVision;

struct Ink {
  render::Element element;
  glm::vec3 color;
};

/// The line colours of a figure, one entry per distinct colour (the first element drawn in it).
std::vector<Ink> line_inks(const render::Figure& fig) {
  std::vector<Ink> out;
  auto add = [&](render::Element e, const render::Pen& pen) {
    if (pen.dash) return;
    const glm::vec3 c(pen.color);
    for (const Ink& i : out)
      if (i.color == c) return;
    out.push_back({e, c});
  };
  for (const render::Primitive& p : fig.primitives) {
    if (const auto* a = std::get_if<render::Arrow>(&p)) add(a->element, a->pen);
    if (const auto* a = std::get_if<render::Arc>(&p); a && a->role != render::LineRole::trace) add(a->element, a->pen);
    if (const auto* l = std::get_if<render::Polyline>(&p);
        l && l->role != render::LineRole::outline && l->role != render::LineRole::section)
      add(l->element, l->pen);
  }
  return out;
}

std::string close_pairs(const std::vector<Ink>& inks, double threshold, const ColorVision* vision) {
  std::string out;
  for (std::size_t i = 0; i < inks.size(); ++i)
    for (std::size_t k = i + 1; k < inks.size(); ++k) {
      glm::vec3 a = inks[i].color, b = inks[k].color;
      if (vision) a = render::simulate_color_vision(a, *vision), b = render::simulate_color_vision(b, *vision);
      const double d = render::ciede2000(a, b);
      if (d < threshold)
        out += std::string(render::element_name(inks[i].element)) + "/" + std::string(render::element_name(inks[k].element)) +
               " " + std::to_string(d) + "; ";
    }
  return out;
}

/// Set when the colour-blind palette meets the per-scene thresholds too.
constexpr bool kColorblindPerScene = false;

TEST(ScenePalette, NoTwoElementsOfAShippedSceneShareAHueFamily) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(ROTVIZ_SCENES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    const app::Scene scene = app::load_scene(entry.path());
    const auto analysis = core::analyze(scene.rotation, scene.point);
    for (const render::Theme theme : {render::Theme::light, render::Theme::dark})
      for (const bool colorblind : {false, true}) {
        if (colorblind && !kColorblindPerScene) continue;
        render::FigureOptions o = scene.figure;
        o.style.theme = theme;
        o.style.colorblind_safe = colorblind;
        // Every stage of a staged animation is shown at its end: the still has them all.
        const render::Figure fig = render::build_figure(render::figure_input(analysis, scene.rotation), o,
                                                        render::make_body(o.body));
        const std::vector<Ink> inks = line_inks(fig);
        const std::string where = entry.path().stem().string() + (theme == render::Theme::dark ? " dark" : " light") +
                                  (colorblind ? " colorblind" : "");
        EXPECT_GE(inks.size(), 3u) << where;
        EXPECT_EQ(close_pairs(inks, 20.0, nullptr), "") << where;
        if (colorblind)
          for (ColorVision v : {ColorVision::deuteranopia, ColorVision::protanopia, ColorVision::tritanopia})
            EXPECT_EQ(close_pairs(inks, 12.0, &v), "") << where << ", simulated vision " << static_cast<int>(v);
      }
  }
  EXPECT_GE(scenes, 9);
}

}  // namespace
