# SPDX-License-Identifier: MIT
# rotviz_core — the mathematics of the notes. Eigen only: no GL, no files, no I/O.
add_library(rotviz_core STATIC
  analysis.cpp
  axis_angle.cpp
  cayley.cpp
  composition.cpp
  eigen_analysis.cpp
  euler.cpp
  exact_trig.cpp
  improper.cpp
  path.cpp
  quaternion.cpp
  rhombus.cpp
  so3.cpp
  spec.cpp
)
# Rooted includes: #include "rotviz/core/cayley.hpp".
target_include_directories(rotviz_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rotviz_core PUBLIC cxx_std_20)
target_link_libraries(rotviz_core PUBLIC Eigen3::Eigen PRIVATE rotviz_warnings)
