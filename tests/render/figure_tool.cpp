// SPDX-License-Identifier: MIT
/// figure_tool OUT_DIR [--repeat N]: renders the reference and a gallery of default-figure
/// variants to PNGs in OUT_DIR and prints the per-stage times of each (ms). Not a test: a tool
/// to look at the figures and to time the renderer (`--repeat` renders the reference N times
/// with one context and prints each run's stages).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <string>

#include "rotviz/render/image/png.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/figure_fixtures.hpp"

using namespace rotviz;
using namespace rotviz::render;

namespace {
void print_times(const char* name, const gl::StageTimes& t) {
  std::printf("%-22s build %6.2f  draw %6.2f  overlay %5.2f  resolve %5.2f  readback %5.2f  downsample %6.2f  total %7.2f ms\n",
              name, t.build_ms, t.draw_ms, t.overlay_ms, t.resolve_ms, t.readback_ms, t.downsample_ms, t.total_ms());
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: figure_tool OUT_DIR [--repeat N]\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  int repeat = 0;
  if (argc >= 4 && std::string(argv[2]) == "--repeat") repeat = std::atoi(argv[3]);

  gl::Renderer r;
  r.set_stage_timing(true);  // the times it prints are stage by stage
  std::printf("context %.2f ms: %s | %s\n", r.last_times().context_ms, r.context_info().version.c_str(),
              r.context_info().renderer.c_str());
  const core::RotationAnalysis ref = testing::reference_analysis();
  const Eigen::Matrix3d A = testing::reference_matrix();

  auto shoot = [&](const char* name, const figure::FigureOptions& o, const Eigen::Matrix3d& pose) {
    const image::Image img = r.render(ref, o, pose);
    print_times(name, r.last_times());
    const gl::RasterMeshes fig = gl::tessellate(r.build(figure::figure_input(ref, pose), o));
    std::printf("%-22s triangles: opaque %zu + two-sided %zu, translucent %zu + disc %zu\n", "",
                fig.opaque.triangle_count(), fig.opaque_two_sided.triangle_count(), fig.translucent.triangle_count(),
                fig.plane_disc.triangle_count());
    image::PngEncodeOptions png;
    png.channels = o.style.transparent_background ? image::PngChannels::rgba : image::PngChannels::rgb;
    image::save_png(out / (std::string(name) + ".png"), img, png);
  };
  if (argc >= 5 && std::string(argv[2]) == "--view") {  // figure_tool OUT --view AZ EL: default figure only
    figure::FigureOptions v;
    v.camera.azimuth_deg = std::atof(argv[3]);
    v.camera.elevation_deg = std::atof(argv[4]);
    shoot("view", v, A);
    return 0;
  }
  if (argc >= 5 && std::string(argv[2]) == "--zoom") {  // figure_tool OUT --zoom X Y: 2× crop of the default
    const image::Image img = r.render(ref, figure::FigureOptions{}, A);
    const int x0 = std::atoi(argv[3]), y0 = std::atoi(argv[4]);
    image::Image z(1280, 720);
    for (int y = 0; y < 720; ++y)
      for (int x = 0; x < 1280; ++x) {
        const int sx = std::clamp(x0 + x / 2, 0, img.width - 1), sy = std::clamp(y0 + y / 2, 0, img.height - 1);
        std::copy_n(img.pixel(sx, sy), 4, z.pixel(x, y));
      }
    image::save_png(out / "zoom.png", z);
    return 0;
  }
  if (repeat > 0) {
    for (int i = 0; i < repeat; ++i) {
      r.render(ref, testing::reference_options(), A);
      print_times("reference 1280x720", r.last_times());
    }
    return 0;
  }
  shoot("reference", testing::reference_options(), A);
  figure::FigureOptions d;
  shoot("default", d, A);
  figure::FigureOptions dark = d;
  dark.style.theme = figure::Theme::dark;
  shoot("dark", dark, A);
  figure::FigureOptions cb = d;
  cb.style.colorblind_safe = true;
  cb.show.eigenbasis = true;
  shoot("colorblind_eigen", cb, A);
  figure::FigureOptions persp = d;
  persp.camera.projection = figure::Projection::perspective;
  persp.camera.azimuth_deg = -50;
  persp.camera.elevation_deg = 25;
  shoot("perspective", persp, A);
  figure::FigureOptions tr = d;
  tr.style.transparent_background = true;
  shoot("transparent", tr, A);
  figure::FigureOptions ss = d;
  ss.output.supersample = 2;
  shoot("supersample2", ss, A);
  figure::FigureOptions small = d;
  small.output.width = 480;
  small.output.height = 270;
  shoot("small_480", small, A);
  figure::FigureOptions big = d;
  big.output.width = 3840;
  big.output.height = 2160;
  shoot("uhd_3840", big, A);
  figure::FigureOptions half = d;
  shoot("frame_half_turn", half, core::rotation_from_axis_angle(*ref.axis, 0.5 * *ref.angle_rad));
  return 0;
}
