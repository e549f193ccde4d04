# The rotviz executable: subcommands, flags, scene files, exit codes. Never calls GL.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(tinyobjloader REQUIRED)

add_executable(rotviz
  main.cpp
  number_parsing.cpp
  rotation_flags.cpp
  analysis_json.cpp
  analysis_text.cpp
  analyze_command.cpp
  scene_reader.cpp
  scene.cpp
  mesh_file.cpp
  figure_flags.cpp
  render_command.cpp
  diff_command.cpp
  animation.cpp
  frame_pipeline.cpp
  animate_command.cpp
)
target_include_directories(rotviz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz PRIVATE rotviz_core rotviz_render rotviz_version rotviz_warnings
  CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader)
