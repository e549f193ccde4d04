// SPDX-License-Identifier: MIT
// Translucency's two methods side by side in one process (issue 19): the BSP tree's
// back-to-front order (rotviz/render/gl/translucent_order.hpp) against depth peeling, and an
// opaque frame of the same scene, frame after frame interleaved, as `rotviz animate` draws them
// (no glFinish between stages, the overlay on). Then translucent user meshes of growing size
// (the BSP budget's measurement): the tree alone on the CPU, and whole frames by each method.
// A diagnostic, not a timed test:
//   build/release/bench/rotviz_bench_translucency [FRAMES]
// Median whole-process CPU ms per frame (llvmpipe's threads included) and wall ms.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/core/path.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "rotviz/render/gl/translucent_order.hpp"

namespace {

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// A closed UV sphere of about `triangles` triangles, radius 0.8, outward counter-clockwise.
rotviz::render::figure::BodyMesh sphere(int triangles) {
  const int rings = std::max(3, static_cast<int>(std::sqrt(triangles / 2.0))), segments = 2 * rings;
  rotviz::render::figure::BodyMesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      m.positions.push_back(static_cast<float>(0.8 * std::sin(th) * std::cos(ph)));
      m.positions.push_back(static_cast<float>(0.8 * std::sin(th) * std::sin(ph)));
      m.positions.push_back(static_cast<float>(0.8 * std::cos(th)));
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + 1 < rings) m.indices.insert(m.indices.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  return m;
}

struct Mode {
  const char* name;
  rotviz::render::figure::FigureOptions figure;
  std::size_t budget;
  std::vector<double> cpu, wall;
};

/// `frames` frames along the geodesic path, each drawn by every mode in turn.
void run(rotviz::render::gl::Renderer& renderer, const rotviz::core::RotationAnalysis& analysis,
         const rotviz::core::GeodesicPath& path, std::vector<Mode>& modes, int frames) {
  rotviz::render::gl::Overlay overlay;
  rotviz::render::image::Image image;
  for (int k = -1; k < frames; ++k) {  // frame −1 warms up
    const double u = frames > 1 ? std::max(0, k) / static_cast<double>(frames - 1) : 1.0;
    for (Mode& m : modes) {
      renderer.set_bsp_budget(m.budget);
      rotviz::render::figure::PanelExtras extras;
      extras.t = u;
      extras.frame_index = std::max(0, k);
      extras.frame_count = frames;
      const double w0 = wall_ms(), c0 = cpu_ms();
      renderer.render_into(image, analysis, m.figure, path.at(u), overlay.pass(analysis, m.figure, extras));
      if (k >= 0) m.cpu.push_back(cpu_ms() - c0), m.wall.push_back(wall_ms() - w0);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rotviz;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 30;
  const app::Scene scene = app::default_scene();
  const auto analysis = core::analyze(scene.rotation, scene.point);
  const core::GeodesicPath path(scene.rotation);
  render::gl::Renderer renderer;
  const std::size_t never = 0, always = static_cast<std::size_t>(-1);

  render::figure::FigureOptions base = scene.figure;
  base.output.width = 1280;
  base.output.height = 720;
  render::figure::FigureOptions opaque = base;
  opaque.body.opacity = opaque.body.ghost_opacity = 1.0f;
  std::vector<Mode> modes{{"opaque", opaque, always, {}, {}},
                          {"bsp", base, always, {}, {}},
                          {"peeling", base, never, {}, {}}};
  run(renderer, analysis, path, modes, frames);
  std::printf("built-in default scene, 1280x720, %d frames each, interleaved (median ms/frame)\n", frames);
  std::printf("%-10s %9s %9s %9s\n", "method", "CPU", "wall", "CPU/opaque");
  for (const Mode& m : modes)
    std::printf("%-10s %9.2f %9.2f %9.2f\n", m.name, median(m.cpu), median(m.wall), median(m.cpu) / median(modes[0].cpu));

  std::printf("\ntranslucent user mesh as the body (tree in: its triangles and D's), 1280x720, %d frames each (median ms)\n", std::max(3, frames / 5));
  std::printf("%9s %9s %9s %11s %11s %11s\n", "mesh", "tree in", "tree out", "tree CPU", "bsp frame", "peel frame");
  for (int n : {1000, 3000, 10000, 30000, 100000}) {
    const bool tree_too = n <= 30000;  // beyond, a tree takes minutes (quadratic for a convex mesh)
    render::figure::FigureOptions mesh = base;
    mesh.body.kind = render::figure::BodyKind::mesh;
    mesh.body.mesh = sphere(n);
    mesh.body.edges = false;
    // The tree alone on this figure's translucent triangles (tessellation excluded).
    const render::figure::Figure fig = renderer.build(render::figure::figure_input(analysis, path.at(0.5)), mesh);
    const render::gl::RasterMeshes meshes = render::gl::tessellate(fig);
    const render::gl::TranslucentPart parts[] = {{&meshes.translucent, meshes.back_alpha}, {&meshes.plane_disc, 1.0f}};
    std::vector<double> tree;
    render::gl::TranslucentOrderStats stats;
    for (int r = 0; r < (tree_too ? 3 : 0); ++r) {
      const double c0 = cpu_ms();
      const render::gl::TriangleMesh sorted = render::gl::back_to_front(parts, fig.camera, &stats);
      tree.push_back(cpu_ms() - c0);
    }
    std::vector<Mode> m{{"peeling", mesh, never, {}, {}}};
    if (tree_too) m.push_back({"bsp", mesh, always, {}, {}});
    run(renderer, analysis, path, m, std::max(3, frames / 5));
    if (tree_too)
      std::printf("%9zu %9zu %9zu %11.2f %11.2f %11.2f\n", mesh.body.mesh.indices.size() / 3, stats.triangles_in,
                  stats.triangles_out, median(tree), median(m[1].cpu), median(m[0].cpu));
    else
      std::printf("%9zu %9s %9s %11s %11s %11.2f\n", mesh.body.mesh.indices.size() / 3, "-", "-", "-", "-", median(m[0].cpu));
  }
  std::printf("load average: ");
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    char buf[64] = {};
    if (std::fgets(buf, sizeof buf, f)) std::fputs(buf, stdout);
    std::fclose(f);
  }
  return 0;
}
