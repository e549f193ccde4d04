// SPDX-License-Identifier: MIT
// A scene file read with rotviz::scene and drawn with the library's one figure call:
// NAME.png (raster, OSMesa) and NAME.svg (vector), both with the labels and the analysis panel,
// NAME being the scene file's stem. A scene rotviz would refuse is refused here with the same
// one-line message, naming the file, line and key.
#include <cstdio>
#include <fstream>
#include <string>

#include <rotviz/core/analysis.hpp>
#include <rotviz/render/draw.hpp>
#include <rotviz/render/image/png.hpp>
#include <rotviz/scene/scene_file.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: figure SCENE.toml   (writes NAME.png and NAME.svg)\n");
    return 2;
  }
  rotviz::scene::Scene scene;
  try {
    scene = rotviz::scene::load(argv[1]);
  } catch (const rotviz::scene::SceneError& e) {
    std::fprintf(stderr, "figure: %s\n", e.what());
    return 2;
  }
  scene.figure.output.width = 960;  // any option can be changed before drawing
  scene.figure.output.height = 540;

  const rotviz::core::RotationAnalysis analysis = rotviz::core::analyze(scene.rotation, scene.point);
  const rotviz::render::Image image = rotviz::render::draw(analysis, scene.figure);
  rotviz::render::save_png(scene.name + ".png", image);

  rotviz::render::vector::DocumentInfo info;  // what the file says about itself
  info.title = scene.name;
  const auto svg =
      rotviz::render::draw_vector(analysis, scene.figure, rotviz::render::vector::VectorFormat::svg, info);
  std::ofstream(scene.name + ".svg", std::ios::binary)
      .write(reinterpret_cast<const char*>(svg.data()), static_cast<std::streamsize>(svg.size()));
  std::printf("%s.png %dx%d, %s.svg %zu bytes\n", scene.name.c_str(), image.width, image.height, scene.name.c_str(),
              svg.size());
  return 0;
}
