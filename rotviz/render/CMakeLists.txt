# SPDX-License-Identifier: MIT
# rotviz_render — core + OSMesa + GLM + Dear ImGui + stb_image_write + libdeflate, libpng, zlib.
# Only this library talks to GL; app/ never does.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)  # libpng: PNG decoding (rotviz/render/image/png.cpp)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PNG encoding's deflate (rotviz/render/image/png.cpp)

# GLSL embedded at build time (rotviz/render/gl/shaders/embed.cmake): no shader files at run time.
set(ROTVIZ_SHADERS ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/mesh.vert ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/mesh.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/imgui.vert ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/imgui.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/resolve.vert ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/resolve.frag)
set(ROTVIZ_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${ROTVIZ_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ROTVIZ_SHADERS_CPP} "-DSOURCES=${ROTVIZ_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/embed.cmake
  DEPENDS ${ROTVIZ_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/embed.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(rotviz_render STATIC
  # figure/: what a picture shows
  figure/camera.cpp figure/palette.cpp figure/eigen_glm.cpp figure/figure.cpp figure/labels.cpp
  # gl/: the raster backend
  gl/context.cpp gl/gl_objects.cpp ${ROTVIZ_SHADERS_CPP} gl/meshes.cpp gl/renderer.cpp
  gl/covered_region.cpp gl/msaa_resolve.cpp
  gl/font.cpp gl/imgui_backend.cpp gl/overlay.cpp  # the baked-in ImGui overlay
  # image/: images, PNG, comparison, atomic files
  image/png.cpp image/atomic_file.cpp image/downsample.cpp image/compare.cpp image/image_rms.cpp
)
target_include_directories(rotviz_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_render
  PUBLIC rotviz_core glm::glm  # glm is in render's headers (view-projection, label anchors)
  PRIVATE rotviz_warnings PkgConfig::OSMESA PkgConfig::IMGUI PkgConfig::STB PkgConfig::LIBDEFLATE ZLIB::ZLIB PNG::PNG)

# Overlay fonts (rotviz/render/gl/font.cpp): DejaVu from Debian's fonts-dejavu-core, found here, never committed.
find_file(ROTVIZ_FONT_SANS DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
          NO_DEFAULT_PATH DOC "DejaVu Sans (fonts-dejavu-core), the overlay's text font")
find_file(ROTVIZ_FONT_MONO DejaVuSansMono.ttf PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
          NO_DEFAULT_PATH DOC "DejaVu Sans Mono (fonts-dejavu-core), the overlay's number font")
if(NOT ROTVIZ_FONT_SANS OR NOT ROTVIZ_FONT_MONO)
  message(FATAL_ERROR "DejaVuSans.ttf / DejaVuSansMono.ttf not found: install fonts-dejavu-core "
                      "(or set ROTVIZ_FONT_SANS and ROTVIZ_FONT_MONO to the files)")
endif()
set_property(SOURCE gl/font.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ROTVIZ_FONT_SANS="${ROTVIZ_FONT_SANS}" ROTVIZ_FONT_MONO="${ROTVIZ_FONT_MONO}")
