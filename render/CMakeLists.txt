# rotviz_render — core + OSMesa + GLM + Dear ImGui + stb_image_write + libdeflate, libpng, zlib.
# Only this library talks to GL; app/ never does.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)  # libpng: PNG decoding (render/png.cpp)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PNG encoding's deflate (render/png.cpp)

# GLSL embedded at build time (render/shaders/embed.cmake): no shader files at run time.
set(ROTVIZ_SHADERS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/mesh.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/mesh.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/imgui.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/imgui.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/shaders/resolve.vert ${CMAKE_CURRENT_SOURCE_DIR}/shaders/resolve.frag)
set(ROTVIZ_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${ROTVIZ_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ROTVIZ_SHADERS_CPP} "-DSOURCES=${ROTVIZ_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/shaders/embed.cmake
  DEPENDS ${ROTVIZ_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/embed.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(rotviz_render STATIC
  context.cpp
  gl_objects.cpp
  ${ROTVIZ_SHADERS_CPP}
  meshes.cpp camera.cpp palette.cpp eigen_glm.cpp figure.cpp renderer.cpp covered_region.cpp msaa_resolve.cpp
  png.cpp atomic_file.cpp downsample.cpp compare.cpp process_memory.cpp
  font.cpp labels.cpp imgui_backend.cpp overlay.cpp  # the baked-in ImGui overlay
)
target_include_directories(rotviz_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_render
  PUBLIC rotviz_core glm::glm  # glm is in render's headers (view-projection, label anchors)
  PRIVATE rotviz_warnings PkgConfig::OSMESA PkgConfig::IMGUI PkgConfig::STB PkgConfig::LIBDEFLATE ZLIB::ZLIB PNG::PNG)

# Overlay fonts (render/font.cpp): DejaVu from Debian's fonts-dejavu-core, found here, never committed.
find_file(ROTVIZ_FONT_SANS DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
          NO_DEFAULT_PATH DOC "DejaVu Sans (fonts-dejavu-core), the overlay's text font")
find_file(ROTVIZ_FONT_MONO DejaVuSansMono.ttf PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
          NO_DEFAULT_PATH DOC "DejaVu Sans Mono (fonts-dejavu-core), the overlay's number font")
if(NOT ROTVIZ_FONT_SANS OR NOT ROTVIZ_FONT_MONO)
  message(FATAL_ERROR "DejaVuSans.ttf / DejaVuSansMono.ttf not found: install fonts-dejavu-core "
                      "(or set ROTVIZ_FONT_SANS and ROTVIZ_FONT_MONO to the files)")
endif()
set_property(SOURCE font.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ROTVIZ_FONT_SANS="${ROTVIZ_FONT_SANS}" ROTVIZ_FONT_MONO="${ROTVIZ_FONT_MONO}")
