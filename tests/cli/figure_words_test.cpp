// SPDX-License-Identifier: MIT
// Figures in words and the quiet cases that get words (issue 11): the alt text every PNG, SVG and
// PDF carries and `--alt-text` prints; `--nearest-rotation` for render and animate; the warning
// for a point far outside the body.
#include <gtest/gtest.h>

#include <filesystem>

#include "rotviz/render/image/png.hpp"
#include "tests/cli/run_binary.hpp"
#include "tests/cli/shell_tools.hpp"
#include "tests/cli/test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::test::q;
using rotviz::test::run_rotviz;
using rotviz::test::sh;
using rotviz::test::slurp;

class FigureWords : public rotviz::test::TestFolder {};

const rotviz::render::image::PngText* chunk(const std::vector<rotviz::render::image::PngText>& t, const char* key) {
  return rotviz::render::image::find_png_text(t, key);
}

/// The raw type of the first chunk holding `key` ("tEXt", "iTXt"), read off the file.
std::string chunk_type(const std::string& png, const std::string& key) {
  const auto at = png.find(key + std::string(1, '\0'));
  return at == std::string::npos || at < 4 ? "" : png.substr(at - 4, 4);
}

TEST_F(FigureWords, APngCarriesItsAltTextAndAltTextPrintsTheSame) {
  const fs::path fig = dir_ / "fig.png";
  const std::string scene = std::string(ROTVIZ_SCENES_DIR) + "/cayley_rhombus.toml";
  const auto r = run_rotviz({"render", scene, "-o", fig.string(), "--width", "320", "--height", "180", "--alt-text"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto bytes = rotviz::render::image::read_file_bytes(fig);
  const auto text = rotviz::render::image::read_png_text(bytes);
  const auto* d = chunk(text, "Description");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(chunk_type(slurp(fig), "Description"), "iTXt");  // UTF-8 ("°")
  EXPECT_EQ(r.out, d->value + "\n");  // --alt-text prints what the figure carries
  for (const char* part : {"A rotation by phi = 100° about the axis omega = (0.301, 0.501, 0.812)", "v0 = (1, 0.6, 0.3)",
                           "the rhombus with sides v0 and v1", "which are perpendicular", "B d+ = d- = ("})
    EXPECT_NE(d->value.find(part), std::string::npos) << part << " not in: " << d->value;
  // This scene shows no plane: the text does not say it does.
  EXPECT_EQ(d->value.find("invariant plane"), std::string::npos) << d->value;
  // The alt text follows the flags: another rotation, another text.
  ASSERT_EQ(run_rotviz({"render", scene, "-o", fig.string(), "--width", "320", "--height", "180", "-q", "--axis", "0,0,1",
                        "--angle", "30"}).exit_code, 0);
  const auto again = rotviz::render::image::read_png_text(rotviz::render::image::read_file_bytes(fig));
  EXPECT_NE(chunk(again, "Description")->value.find("phi = 30° about the axis omega = (0, 0, 1)"), std::string::npos)
      << chunk(again, "Description")->value;
}

TEST_F(FigureWords, SvgGetsTitleAndDescAndPdfItsSubjectAndTheSceneStaysRemakeable) {
  const std::string scene = std::string(ROTVIZ_SCENES_DIR) + "/rodrigues.toml";
  const fs::path svg = dir_ / "fig.svg", pdf = dir_ / "fig.pdf";
  const auto s = run_rotviz({"render", scene, "-o", svg.string(), "--alt-text"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string text = slurp(svg);
  EXPECT_NE(text.find("role=\"img\" aria-labelledby=\"title\" aria-describedby=\"desc\""), std::string::npos);
  EXPECT_NE(text.find("<title id=\"title\">rodrigues</title>"), std::string::npos);
  const auto desc = text.find("<desc id=\"desc\">");
  ASSERT_NE(desc, std::string::npos);
  EXPECT_NE(text.find("tan(phi/2) = |v1* - v0*| / |v1* + v0*|", desc), std::string::npos);
  EXPECT_NE(s.out.find("tan(phi/2) = |v1* - v0*| / |v1* + v0*|"), std::string::npos) << s.out;

  ASSERT_EQ(run_rotviz({"render", scene, "-o", pdf.string(), "-q"}).exit_code, 0);
  require_tool("pdfinfo", "poppler-utils");
  const std::string info = sh("pdfinfo " + q(pdf)).out;
  EXPECT_NE(info.find("Subject:         A rotation by phi = 100°"), std::string::npos) << info;
  // The scene is in its own key of the document information: `rotviz scene` finds it, and the
  // incremental update that adds it leaves a PDF that checks clean.
  const auto remade = run_rotviz({"scene", pdf.string()});
  ASSERT_EQ(remade.exit_code, 0) << remade.err;
  EXPECT_EQ(remade.out, slurp(scene));
  if (rotviz::test::have("qpdf")) EXPECT_EQ(sh("qpdf --check " + q(pdf) + " >/dev/null 2>&1; echo $?").out, "0\n");
}

TEST_F(FigureWords, AnimationFramesCarryTheirOwnAltTextAndAltTextPrintsTheWhole) {
  const fs::path out = dir_ / "frames";
  const auto r = run_rotviz({"animate", "-o", out.string(), "--frames-count", "3", "--width", "160", "--height", "90",
                             "--alt-text", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("An animation of 3 frames at 30 frames per second: the body turns from its initial pose to A "
                        "along the geodesic path.", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("The last frame: A rotation by phi = 100°"), std::string::npos) << r.out;
  const auto first = rotviz::render::image::read_png_text(rotviz::render::image::read_file_bytes(out / "frame_0000.png"));
  const auto last = rotviz::render::image::read_png_text(rotviz::render::image::read_file_bytes(out / "frame_0002.png"));
  ASSERT_NE(chunk(first, "Description"), nullptr);
  EXPECT_EQ(chunk(first, "Description")->value.rfind("Frame 1 of 3 of an animation, t = 0: the body has turned by "
                                                      "phi(t) = 0° of 100°", 0), 0u) << chunk(first, "Description")->value;
  EXPECT_EQ(chunk(last, "Description")->value.rfind("Frame 3 of 3 of an animation, t = 1: the body has turned by "
                                                     "phi(t) = 100° of 100°", 0), 0u) << chunk(last, "Description")->value;
  EXPECT_NE(chunk(last, "rotviz:frame"), nullptr);  // the frame's own chunk stays
}

TEST_F(FigureWords, AltTextCannotShareStandardOutputWithThePng) {
  const auto r = run_rotviz({"render", "-o", "-", "--alt-text", "--width", "32", "--height", "18"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--alt-text: prints on standard output, where -o - writes the figure"), std::string::npos) << r.err;
}

TEST_F(FigureWords, NearestRotationLetsRenderAndAnimateDrawANearlyOrthogonalMatrix) {
  const std::string m = "1.001,0.002,0; -0.002,1,0; 0,0,0.999";
  const fs::path fig = dir_ / "fig.png";
  const auto refused = run_rotviz({"render", "--matrix", m, "-o", fig.string(), "--width", "64", "--height", "36"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--matrix: not a rotation"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--nearest-rotation projects it"), std::string::npos) << refused.err;  // the flag, not the scene key
  EXPECT_FALSE(fs::exists(fig));
  const auto drawn = run_rotviz({"render", "--matrix", m, "--nearest-rotation", "-o", fig.string(), "--width", "64",
                                 "--height", "36", "-q"});
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  // The same rotation analyze --nearest-rotation finds: its angle in the alt text.
  const auto analyzed = run_rotviz({"analyze", "--matrix", m, "--nearest-rotation", "--json"});
  ASSERT_EQ(analyzed.exit_code, 0) << analyzed.err;
  const auto text = rotviz::render::image::read_png_text(rotviz::render::image::read_file_bytes(fig));
  EXPECT_NE(chunk(text, "Description")->value.find("phi = 0.115°"), std::string::npos) << chunk(text, "Description")->value;
  const auto animated = run_rotviz({"animate", "--matrix", m, "--nearest-rotation", "-o", (dir_ / "f").string(),
                                    "--frames-count", "2", "--width", "64", "--height", "36", "-q"});
  EXPECT_EQ(animated.exit_code, 0) << animated.err;
  // Not unique (det < 0 with σ₂ = σ₃: a mirror): exit 2 naming the flag, as analyze does.
  const auto singular = run_rotviz({"render", "--matrix", "1,0,0; 0,1,0; 0,0,-1", "--nearest-rotation", "-o",
                                    (dir_ / "s.png").string()});
  EXPECT_EQ(singular.exit_code, 2);
  EXPECT_NE(singular.err.find("--nearest-rotation: the nearest rotation is not unique"), std::string::npos) << singular.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
  // Without a rotation flag there is nothing to project.
  const auto alone = run_rotviz({"render", "--nearest-rotation", "-o", (dir_ / "a.png").string()});
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("--nearest-rotation: needs a rotation flag"), std::string::npos) << alone.err;
}

TEST_F(FigureWords, AFarPointIsWarnedAboutWithTheScaleThatFits) {
  const fs::path fig = dir_ / "fig.png";
  // No panel: at 64×36 it does not fit with 11 px text, which is a warning of its own.
  const auto far = run_rotviz({"render", "--point", "50,30,20", "-o", fig.string(), "--width", "64", "--height", "36", "--no-overlay"});
  ASSERT_EQ(far.exit_code, 0) << far.err;  // a warning, not an error: the figure is drawn
  EXPECT_NE(far.err.find("rotviz: warning: --point: v₀ = (50, 30, 20) is 61.6 from C, 51× the body's radius (1.2)"),
            std::string::npos) << far.err;
  EXPECT_NE(far.err.find("set [body] scale = 51.2"), std::string::npos) << far.err;
  EXPECT_TRUE(fs::exists(fig));
  // A point near the body, or --quiet: no warning.
  const auto near = run_rotviz({"render", "--point", "3,2,1", "-o", fig.string(), "--width", "64", "--height", "36", "--no-overlay"});
  EXPECT_EQ(near.err.find("warning"), std::string::npos) << near.err;
  const auto quiet = run_rotviz({"render", "--point", "50,30,20", "-o", fig.string(), "--width", "64", "--height", "36", "--no-overlay", "-q"});
  EXPECT_EQ(quiet.err, "");
  // A scene's own point is named by the scene, and the scaled body silences it.
  const auto scene = write("far.toml", "point = [50, 30, 20]\n[body]\nscale = 40\n[output]\nwidth = 64\nheight = 36\n[overlay]\nenabled = false\n");
  const auto scaled = run_rotviz({"render", scene.string(), "-o", fig.string()});
  EXPECT_EQ(scaled.err.find("warning"), std::string::npos) << scaled.err;
  const auto unscaled = write("far2.toml", "point = [50, 30, 20]\n[output]\nwidth = 64\nheight = 36\n[overlay]\nenabled = false\n");
  const auto named = run_rotviz({"render", unscaled.string(), "-o", fig.string()});
  EXPECT_NE(named.err.find("rotviz: warning: far2: point: v₀ = (50, 30, 20)"), std::string::npos) << named.err;
  // animate warns too.
  const auto animated = run_rotviz({"animate", "--point", "50,30,20", "-o", (dir_ / "f").string(), "--frames-count", "1",
                                    "--width", "64", "--height", "36", "--no-overlay"});
  EXPECT_NE(animated.err.find("rotviz: warning: --point:"), std::string::npos) << animated.err;
}

}  // namespace
