# SPDX-License-Identifier: MIT
# rotviz_scene (rotviz::scene, installed): the library's scene-file API — parse, load, validate,
# write — over the programs' scene code, whose static libraries (rotviz_app_scene,
# rotviz_app_base) it links and the package installs, without their headers.
add_library(rotviz_scene STATIC scene_file.cpp)
target_include_directories(rotviz_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_scene PUBLIC rotviz_figure Eigen3::Eigen
                      PRIVATE rotviz_app_scene rotviz_app_base rotviz_parsers rotviz_warnings)
