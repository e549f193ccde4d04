# SPDX-License-Identifier: MIT
# Benchmarks of rotviz_core (Google Benchmark). Meaningful only in the release preset:
#   cmake --preset release && cmake --build --preset release --target rotviz_bench_core
#   ./build/release/bench/rotviz_bench_core
add_executable(rotviz_bench_core core_bench.cpp)
target_link_libraries(rotviz_bench_core PRIVATE rotviz_core benchmark::benchmark rotviz_warnings)
if(ROTVIZ_CORE_ONLY)
  return()
endif()
add_executable(rotviz_bench_png png_bench.cpp)  # rotviz/render/image/png against stb_image_write's defaults
target_link_libraries(rotviz_bench_png PRIVATE rotviz_render benchmark::benchmark rotviz_warnings)
add_executable(rotviz_bench_frames frame_stages.cpp)  # per-stage frame times of an animation (a diagnostic)
target_link_libraries(rotviz_bench_frames PRIVATE rotviz_render rotviz_app_lib rotviz_warnings)

# gl2ps against rotviz's BSP + cairo on one scene (the README's library choice). Only when
# Debian's libgl2ps-dev is installed: a measurement, not a dependency.
find_library(ROTVIZ_GL2PS gl2ps)
if(ROTVIZ_GL2PS)
  add_executable(rotviz_gl2ps_probe gl2ps_probe.cpp)
  target_link_libraries(rotviz_gl2ps_probe PRIVATE rotviz_vector rotviz_app_lib ${ROTVIZ_GL2PS} rotviz_warnings)
endif()
add_executable(rotviz_bench_translucency translucency_bench.cpp)  # BSP order against depth peeling (issue 19)
target_link_libraries(rotviz_bench_translucency PRIVATE rotviz_render rotviz_app_lib rotviz_warnings)
