// SPDX-License-Identifier: MIT
/// figure_dump OUT: writes the raw RGBA bytes of the reference figure and the default figure
/// (both 1280×720) to OUT, for the LP_NUM_THREADS determinism test (one process per setting).

#include <cstdio>
#include <fstream>

#include "rotviz/render/gl/renderer.hpp"
#include "tests/render/figure_fixtures.hpp"

int main(int argc, char** argv) {
  using namespace rotviz::render;
  if (argc != 2) return 2;
  gl::Renderer r;
  const auto analysis = testing::reference_analysis();
  std::ofstream out(argv[1], std::ios::binary);
  for (const figure::FigureOptions& o : {testing::reference_options(), figure::FigureOptions{}}) {
    const image::Image img = r.render(analysis, o, testing::reference_matrix());
    out.write(reinterpret_cast<const char*>(img.rgba.data()), static_cast<std::streamsize>(img.rgba.size()));
  }
  return out ? 0 : 1;
}
