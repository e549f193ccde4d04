// SPDX-License-Identifier: MIT
// A quarter turn about (1, 1, 1)/√3, analysed and drawn with the library's one figure call:
// NAME.png (raster, OSMesa) and NAME.svg (vector), both with the labels and the analysis panel.
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include <rotviz/core/analysis.hpp>
#include <rotviz/core/axis_angle.hpp>
#include <rotviz/render/draw.hpp>
#include <rotviz/render/image/png.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: figure NAME   (writes NAME.png and NAME.svg)\n");
    return 2;
  }
  const std::string name = argv[1];
  const Eigen::Matrix3d a =
      rotviz::core::rotation_from_axis_angle(Eigen::Vector3d(1, 1, 1).normalized(), std::numbers::pi / 2);
  const rotviz::core::RotationAnalysis analysis = rotviz::core::analyze(a, Eigen::Vector3d(1.0, 0.2, 0.0));

  rotviz::render::FigureOptions options;  // the CLI's defaults: labels, panel, light theme
  options.output.width = 960;
  options.output.height = 540;

  const rotviz::render::Image image = rotviz::render::draw(analysis, options);
  rotviz::render::save_png(name + ".png", image);

  rotviz::render::vector::DocumentInfo info;  // what the file says about itself
  info.title = name;
  info.description = "a quarter turn about (1, 1, 1)";
  const auto svg = rotviz::render::draw_vector(analysis, options, rotviz::render::vector::VectorFormat::svg, info);
  std::ofstream(name + ".svg", std::ios::binary).write(reinterpret_cast<const char*>(svg.data()),
                                                     static_cast<std::streamsize>(svg.size()));
  std::printf("%s.png %dx%d, %s.svg %zu bytes\n", name.c_str(), image.width, image.height, name.c_str(), svg.size());
  return 0;
}
