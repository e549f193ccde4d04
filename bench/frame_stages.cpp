// SPDX-License-Identifier: MIT
// Per-stage steady-state times of an animation's frames, in one process: the renderer's own
// stages (Renderer::last_times, last_cpu_times) and the PNG encode, frame after frame, as
// `rotviz animate` runs them but serially (no writer thread), so each stage is timed alone. Wall
// and whole-process CPU (llvmpipe's threads included) per stage. A diagnostic, not a timed test:
//   build/release/bench/rotviz_bench_frames [FRAMES] [REPEATS]
// The reference scene (spelled out below), 60 frames, 2 repeats (the first warms up).
// Environment: FRAMES_NOSYNC=1 no glFinish between stages (only the frame total then means
// something); FRAMES_FULL_RESOLVE=1 resolves the whole multisampled framebuffer, not only the
// figure's rectangle; FRAMES_DUMP=DIR writes the kept frames as PNGs (to compare pixels between
// builds); FRAMES_SIZE=WxH another size; FRAMES_SCENE=default the built-in default (translucent
// body and ghost, app::default_scene) instead of the reference scene; FRAMES_NO_PLACE=1 sends
// every outline piece through the hidden-line shader (Renderer::set_place_outlines). Stages in their order: the overlay is drawn after the
// resolve, into the single-sample framebuffer. Instruction counts, steadier than time on a loaded
// machine (LP_NUM_THREADS=0: everything on the calling thread; JIT code needs --smc-check):
//   LP_NUM_THREADS=0 valgrind --tool=callgrind --smc-check=all-non-file build/…/rotviz_bench_frames 3
// then the `summary:` of the callgrind.out.*.1 dump ÷ 3 is instructions per frame.
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // under callgrind, only the kept repeats are counted
#else
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS
#endif

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/core/path.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/app/cli/process_memory.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/render/gl/renderer.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  using namespace rotviz;
  app::tune_process_memory();  // as rotviz's main() does
  const int frames = argc > 1 ? std::atoi(argv[1]) : 60;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 2;
  const bool builtin = std::getenv("FRAMES_SCENE") && std::string(std::getenv("FRAMES_SCENE")) == "default";
  const std::string scene_file = builtin ? "built-in default" : "reference (assets/scenes/reference.toml)";
  // assets/scenes/reference.toml, spelled out (bench/ links render only, not the app's scene reader).
  struct {
    Eigen::Matrix3d rotation;
    Eigen::Vector3d point{1.0, 0.6, 0.3};
    render::figure::FigureOptions figure;
  } scene;
  scene.rotation = core::rotation_from_axis_angle(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 100.0 * M_PI / 180.0);
  scene.figure.body.kind = render::figure::BodyKind::reference_box;
  scene.figure.body.opacity = 1.0f;
  scene.figure.show.ghost = scene.figure.show.frame = scene.figure.show.path = false;
  scene.figure.show.projections = scene.figure.show.right_angle = false;
  scene.figure.camera.azimuth_deg = -140;
  scene.figure.camera.elevation_deg = 50;
  if (builtin) {
    const app::Scene d = app::default_scene();
    scene.rotation = d.rotation;
    scene.point = d.point;
    scene.figure = d.figure;
  }
  scene.figure.output.width = 1280;
  scene.figure.output.height = 720;
  if (const char* s = std::getenv("FRAMES_SIZE")) std::sscanf(s, "%dx%d", &scene.figure.output.width, &scene.figure.output.height);
  const auto analysis = core::analyze(scene.rotation, scene.point);
  const core::GeodesicPath path(scene.rotation);
  render::image::PngEncodeOptions png;
  png.channels = render::image::PngChannels::rgb;

  render::gl::Renderer renderer;
  // Stage by stage (glFinish after each), unless FRAMES_NOSYNC is set: then only the whole
  // frame's time means something, as `rotviz animate` runs it.
  renderer.set_stage_timing(std::getenv("FRAMES_NOSYNC") == nullptr);
  renderer.set_region_resolve(std::getenv("FRAMES_FULL_RESOLVE") == nullptr);
  renderer.set_place_outlines(std::getenv("FRAMES_NO_PLACE") == nullptr);
  render::gl::Overlay overlay;
  render::image::Image image;
  // The renderer's stages in the order a frame runs them, then the PNG encode (no field).
  struct Stage {
    const char* name;
    double render::gl::StageTimes::*field;
  };
  const Stage stages[] = {{"build", &render::gl::StageTimes::build_ms},     {"draw", &render::gl::StageTimes::draw_ms},
                          {"resolve", &render::gl::StageTimes::resolve_ms}, {"overlay", &render::gl::StageTimes::overlay_ms},
                          {"readback", &render::gl::StageTimes::readback_ms}, {"encode", nullptr}};
  constexpr std::size_t kStages = std::size(stages);
  std::vector<double> wall_of[kStages], cpu_of[kStages];
  std::vector<double> total, cpu_total, bytes;
  double loop_wall = 0, loop_cpu = 0;
  for (int r = 0; r < repeats; ++r) {
    const bool keep = r > 0 || repeats == 1;
    if (keep) CALLGRIND_ZERO_STATS;  // under callgrind: count the kept repeats only
    const double w0 = wall_ms(), c0 = cpu_ms();
    for (int k = 0; k < frames; ++k) {
      const double u = frames > 1 ? static_cast<double>(k) / (frames - 1) : 1.0;
      render::figure::PanelExtras extras;
      extras.t = u;
      extras.angle_t_rad = path.angle_at(u);
      extras.frame_index = k;
      extras.frame_count = frames;
      const double fw = wall_ms(), fc = cpu_ms();
      renderer.render_into(image, analysis, scene.figure, path.at(u), overlay.pass(analysis, scene.figure, extras));
      const double ew = wall_ms(), ec = cpu_ms();
      const auto out = render::image::encode_png(image, png);
      const double end = wall_ms(), end_c = cpu_ms();
      if (!keep) continue;
      if (const char* dir = std::getenv("FRAMES_DUMP")) {
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%04d.png", k);
        render::image::save_png(std::string(dir) + name, image, png);
      }
      const auto& t = renderer.last_times();
      const auto& c = renderer.last_cpu_times();
      for (std::size_t i = 0; i < kStages; ++i) {
        const auto field = stages[i].field;
        wall_of[i].push_back(field ? t.*field : end - ew);
        cpu_of[i].push_back(field ? c.*field : end_c - ec);
      }
      total.push_back(end - fw);
      cpu_total.push_back(cpu_ms() - fc);
      bytes.push_back(static_cast<double>(out.size()));
    }
    if (keep) {
      CALLGRIND_DUMP_STATS;
      loop_wall += wall_ms() - w0;
      loop_cpu += cpu_ms() - c0;
    }
  }
  const int kept = repeats > 1 ? repeats - 1 : 1;
  std::printf("%s, %d frames × %d kept repeats, %dx%d, LP_NUM_THREADS=%s\n", scene_file.c_str(), frames, kept,
              scene.figure.output.width, scene.figure.output.height,
              std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "(default)");
  std::printf("median CPU ms/frame:");
  for (std::size_t i = 0; i < kStages; ++i) std::printf(" %s %.2f ", stages[i].name, median(cpu_of[i]));
  std::printf("\nmedian wall ms/frame:");
  for (std::size_t i = 0; i < kStages; ++i) std::printf(" %s %.2f ", stages[i].name, median(wall_of[i]));
  std::printf("| frame %.2f wall, %.2f CPU  | png %.0f KB\n", median(total), median(cpu_total), median(bytes) / 1024);
  std::printf("serial loop: %.2f ms wall, %.2f ms CPU per frame (%.1f frames/s serial)\n",
              loop_wall / (kept * frames), loop_cpu / (kept * frames), 1e3 * kept * frames / loop_wall);
  std::printf("load average: ");
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    char buf[64] = {};
    if (std::fgets(buf, sizeof buf, f)) std::fputs(buf, stdout);
    std::fclose(f);
  }
  return 0;
}
