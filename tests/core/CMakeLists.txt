# SPDX-License-Identifier: MIT
# Core tests: CPU only, label "core" (ctest -L core).
add_executable(rotviz_core_tests
  analysis_test.cpp
  axis_angle_test.cpp
  cayley_test.cpp
  composition_test.cpp
  equations_test.cpp
  errata_test.cpp
  eigen_analysis_test.cpp
  euler_test.cpp
  half_angle_test.cpp
  path_test.cpp
  range_test.cpp
  improper_test.cpp
  quaternion_test.cpp
  rhombus_test.cpp
  so3_test.cpp
  spec_test.cpp
)
target_link_libraries(rotviz_core_tests PRIVATE rotviz_core GTest::gtest GTest::gtest_main rotviz_warnings)
gtest_discover_tests(rotviz_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 30)
