// SPDX-License-Identifier: MIT
// The installed scene-file API (rotviz/scene/scene_file.hpp) through its own header alone: what
// it parses is what the program parses, write() reads back to the same scene, and bad input is
// one SceneError line naming the key.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <filesystem>
#include <fstream>
#include <string>

#include "rotviz/scene/scene_file.hpp"

namespace {

namespace fs = std::filesystem;
using rotviz::scene::Scene;
using rotviz::scene::SceneError;

std::string error_of(const std::string& text) {
  try {
    rotviz::scene::parse(text, "fig.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SceneApi, ADefaultSceneIsTheEmptyScenesFigure) {
  const Scene made;
  const Scene parsed = rotviz::scene::parse("# nothing\n");
  EXPECT_EQ(made.rotation, parsed.rotation);
  EXPECT_EQ(made.point, parsed.point);
  EXPECT_NEAR(made.rotation.determinant(), 1.0, 1e-12);
  EXPECT_EQ(parsed.figure.output.width, 1280);
}

TEST(SceneApi, EveryShippedSceneIsWrittenAsTextThatReadsBackTheSame) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(ROTVIZ_SCENES_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    SCOPED_TRACE(entry.path().string());
    const Scene s = rotviz::scene::load(entry.path());
    EXPECT_EQ(s.name, entry.path().stem().string());
    const std::string text = rotviz::scene::write(s);
    const Scene back = rotviz::scene::parse(text, s.name + ".toml", s.folder);
    EXPECT_EQ(back.rotation, s.rotation);  // bit for bit
    EXPECT_EQ(back.point, s.point);
    EXPECT_EQ(back.figure.show.ghost, s.figure.show.ghost);
    EXPECT_EQ(back.figure.overlay.rows, s.figure.overlay.rows);
    EXPECT_EQ(back.figure.overlay.euler.has_value(), s.figure.overlay.euler.has_value());
    EXPECT_EQ(back.figure.camera.azimuth_deg, s.figure.camera.azimuth_deg);
    EXPECT_EQ(rotviz::scene::write(back), text);  // nothing left to change
  }
  EXPECT_GE(scenes, 9);
}

TEST(SceneApi, WriteKeepsAnUnchangedRotationsFormAndTheKeysItDoesNotHold) {
  const Scene s = rotviz::scene::load(fs::path(ROTVIZ_SCENES_DIR) / "euler_steps.toml");
  const std::string text = rotviz::scene::write(s);
  EXPECT_NE(text.find("order = \"ZYX\""), std::string::npos) << text;  // the panel's euler section stays
  EXPECT_NE(text.find("euler_steps = true"), std::string::npos) << text;  // [animation] is kept
  EXPECT_NE(text.find("title = "), std::string::npos) << text;
}

TEST(SceneApi, ChangedValuesAreWrittenAndReadBack) {
  Scene s = rotviz::scene::parse("[rotation]\naxis = [0, 0, 1]\nangle = 90\n", "quarter.toml");
  EXPECT_EQ(s.name, "quarter");
  s.rotation = s.rotation * s.rotation;  // a half turn, no longer the source's axis and angle
  s.point = {0.1, 0.2, 0.3};
  s.figure.style.theme = rotviz::render::figure::Theme::dark;
  s.figure.style.line_width_px = 2.5f;
  s.figure.camera.azimuth_deg = 12.5;
  s.figure.camera.distance = 9.0;
  s.figure.overlay.corner = rotviz::render::figure::Corner::bottom_right;
  s.figure.overlay.rows = {rotviz::render::figure::PanelSection::gibbs, rotviz::render::figure::PanelSection::matrix};
  s.figure.body.kind = rotviz::render::figure::BodyKind::reference_box;
  s.figure.show.eigenbasis = true;
  s.figure.output.width = 640;
  const std::string text = rotviz::scene::write(s);
  EXPECT_EQ(text.find("angle = 90"), std::string::npos) << text;  // the old form is gone
  EXPECT_NE(text.find("matrix = "), std::string::npos) << text;
  const Scene back = rotviz::scene::parse(text);
  EXPECT_EQ(back.rotation, s.rotation);
  EXPECT_EQ(back.point, s.point);
  EXPECT_EQ(back.figure.style.theme, rotviz::render::figure::Theme::dark);
  EXPECT_EQ(back.figure.style.line_width_px, 2.5f);
  EXPECT_EQ(back.figure.camera.azimuth_deg, 12.5);
  EXPECT_EQ(back.figure.camera.distance, 9.0);
  EXPECT_EQ(back.figure.overlay.corner, rotviz::render::figure::Corner::bottom_right);
  EXPECT_EQ(back.figure.overlay.rows, s.figure.overlay.rows);
  EXPECT_EQ(back.figure.body.kind, rotviz::render::figure::BodyKind::reference_box);
  EXPECT_TRUE(back.figure.show.eigenbasis);
  EXPECT_EQ(back.figure.output.width, 640);
  EXPECT_EQ(back.figure.output.height, 720);
}

TEST(SceneApi, BadInputIsOneLineNamingTheFileLineAndKey) {
  const std::string reflection = "[rotation]\nmatrix = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]\n";
  const std::string message = error_of(reflection);
  EXPECT_EQ(message.rfind("fig.toml:2: rotation.matrix: not a rotation", 0), 0u) << message;
  EXPECT_NE(message.find("reflection"), std::string::npos) << message;
  EXPECT_EQ(rotviz::scene::validate(reflection, "fig.toml"), message);
  EXPECT_EQ(error_of("[camera]\nazimth = 3\n").rfind("fig.toml:2: unknown key \"azimth\" in [camera]", 0), 0u);
  EXPECT_EQ(rotviz::scene::validate("[camera]\nazimuth = 3\n"), std::nullopt);
  EXPECT_THROW(rotviz::scene::load("no/such/scene.toml"), SceneError);
}

TEST(SceneApi, WriteRefusesAnInvalidSceneNamingTheKey) {
  Scene s;
  s.figure.output.width = 0;
  try {
    rotviz::scene::write(s);
    FAIL() << "a width of 0 was written";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("output.width"), std::string::npos) << e.what();
  }
  Scene r;
  r.rotation(2, 2) = -r.rotation(2, 2);
  EXPECT_THROW(rotviz::scene::write(r), SceneError);
  Scene m;  // a mesh body made in code has no file to name
  m.figure.body.kind = rotviz::render::figure::BodyKind::mesh;
  EXPECT_THROW(rotviz::scene::write(m), SceneError);
}

}  // namespace
