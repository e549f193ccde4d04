// SPDX-License-Identifier: MIT
// Uses the installed rotviz::render: draws the figure of a rotation off-screen and saves a PNG.
#include <cstdio>
#include <numbers>
#include <rotviz/core/analysis.hpp>
#include <rotviz/core/axis_angle.hpp>
#include <rotviz/render/gl/renderer.hpp>
#include <rotviz/render/image/png.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const Eigen::Matrix3d a = rotviz::core::rotation_from_axis_angle(Eigen::Vector3d(0, 0, 1), std::numbers::pi / 3);
  const auto analysis = rotviz::core::analyze(a, Eigen::Vector3d(1.0, 0.6, 0.3));
  rotviz::render::figure::FigureOptions options;
  options.output.width = 160;
  options.output.height = 90;
  rotviz::render::gl::Renderer renderer;
  const rotviz::render::image::Image image = renderer.render(analysis, options, a);
  rotviz::render::image::save_png(argv[1], image);
  std::printf("%dx%d\n", image.width, image.height);
  return image.width == 160 && image.height == 90 ? 0 : 1;
}
