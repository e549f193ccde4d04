# SPDX-License-Identifier: MIT
# Issue 16, the golden-image workflow for users' CI: folder and hash modes of `rotviz diff`,
# `rotviz golden`, the report and JUnit file (read back with python3), the CMake helper in an
# external project, and the CI examples' commands run as a script.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_executable(rotviz_golden_workflow_tests golden_workflow_test.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_binary.cpp)
target_include_directories(rotviz_golden_workflow_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_golden_workflow_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(rotviz_golden_workflow_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_CHECK_REPORT="${CMAKE_CURRENT_SOURCE_DIR}/check_report.py")
add_dependencies(rotviz_golden_workflow_tests rotviz)
gtest_discover_tests(rotviz_golden_workflow_tests PROPERTIES LABELS golden)

add_test(NAME GoldenWorkflow.CMakeHelperInAnExternalProject
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_helper_test.sh $<TARGET_FILE:rotviz> ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND})
add_test(NAME GoldenWorkflow.CiExampleCommands
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci_example_test.sh $<TARGET_FILE:rotviz> ${PROJECT_SOURCE_DIR})
set_tests_properties(GoldenWorkflow.CMakeHelperInAnExternalProject GoldenWorkflow.CiExampleCommands
  PROPERTIES LABELS "golden;e2e" TIMEOUT 300)  # a nested CMake build and a CI script: release pass only
