# SPDX-License-Identifier: MIT
# rotviz_figure, rotviz_image, rotviz_gl and the umbrella rotviz_render — core + OSMesa + GLM +
# Dear ImGui + stb (imgui's stb_truetype) + libdeflate, libpng, zlib. Only rotviz_gl talks to GL; app/ never does.
# The GL context's two APIs (rotviz/render/gl/context.hpp), each ON, OFF or AUTO (built when
# found); at least one. Neither library is linked: each is opened (dlopen) when its context is
# made, and GL's entry points come from the context (rotviz/render/gl/gl.hpp), so a command that
# never draws loads no Mesa and no libLLVM. Their headers are needed to build; the sonames
# opened are the libraries' own, read here.
set(ROTVIZ_EGL AUTO CACHE STRING "EGL context (libegl-dev): ON, OFF or AUTO")
set(ROTVIZ_OSMESA AUTO CACHE STRING "OSMesa context (libosmesa6-dev): ON, OFF or AUTO")
foreach(api IN ITEMS EGL OSMESA)
  string(TOLOWER ${api} module)
  if(NOT ROTVIZ_${api} STREQUAL "OFF")
    if(ROTVIZ_${api} STREQUAL "AUTO")
      pkg_check_modules(${api} IMPORTED_TARGET ${module})
    else()
      pkg_check_modules(${api} REQUIRED IMPORTED_TARGET ${module})
    endif()
  endif()
  if(${api}_FOUND)
    find_library(ROTVIZ_${api}_FILE NAMES ${${api}_LIBRARIES} HINTS ${${api}_LIBRARY_DIRS})
    execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${ROTVIZ_${api}_FILE} OUTPUT_VARIABLE dynamic)
    if(NOT dynamic MATCHES "SONAME +([^\n]+)")
      message(FATAL_ERROR "${ROTVIZ_${api}_FILE} (${module}) names no SONAME: rotviz opens it by that name")
    endif()
    set(ROTVIZ_${api}_SONAME ${CMAKE_MATCH_1})
  endif()
endforeach()
if(NOT EGL_FOUND AND NOT OSMESA_FOUND)
  message(FATAL_ERROR "rotviz needs EGL (libegl-dev, libegl-mesa0) or OSMesa (libosmesa6-dev) for its GL context; "
                      "neither was found (ROTVIZ_EGL=${ROTVIZ_EGL}, ROTVIZ_OSMESA=${ROTVIZ_OSMESA})")
endif()
set(gl_found "")
foreach(api IN ITEMS EGL OSMESA)
  if(${api}_FOUND)
    list(APPEND gl_found "${api} (${ROTVIZ_${api}_SONAME})")
  else()
    list(APPEND gl_found "no ${api} (ROTVIZ_${api}=${ROTVIZ_${api}})")
  endif()
endforeach()
list(JOIN gl_found ", " gl_found)
message(STATUS "rotviz GL context: ${gl_found}; each opened when a context is made (auto prefers EGL)")
# The runtime packages of the opened libraries, for the .deb's Depends (cmake/package_deb.cmake):
# dpkg-shlibdeps sees only linked ones. With both, OSMesa is auto's fallback and stays a Depends.
set(gl_debs "")
if(EGL_FOUND)
  list(APPEND gl_debs libegl1 libegl-mesa0)
endif()
if(OSMESA_FOUND)
  list(APPEND gl_debs libosmesa6)
endif()
list(JOIN gl_debs ", " gl_debs)
set(ROTVIZ_GL_DEB_DEPENDS "${gl_debs}" CACHE INTERNAL "the Debian packages of the GL contexts this build opens")
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)  # libfreetype-dev: untrusted label fonts' glyphs (gl/font.cpp)
find_package(glm REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)  # libpng: PNG decoding (rotviz/render/image/png.cpp)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PNG encoding's deflate (rotviz/render/image/png.cpp)

# GLSL embedded at build time (rotviz/render/gl/shaders/embed.cmake): no shader files at run time.
set(ROTVIZ_SHADERS ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/mesh.vert ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/mesh.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/imgui.vert ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/imgui.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/resolve.vert ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/resolve.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/shade.glsl ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/peel.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/outline.frag ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/outline_front.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/composite.frag ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/pixel_rects.vert
    ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/flat.frag)
set(ROTVIZ_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${ROTVIZ_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ROTVIZ_SHADERS_CPP} "-DSOURCES=${ROTVIZ_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/embed.cmake
  DEPENDS ${ROTVIZ_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders/embed.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

# Three libraries, so that the link enforces the rules between the folders (DESIGN.md):
# rotviz_figure knows neither backend, rotviz_image none of them, rotviz_gl is the only one that
# talks to GL. A new backend (render/vector/) links rotviz_figure and rotviz_image, never rotviz_gl.

# figure/: what a picture shows — the Figure of semantic primitives, the panel as content, the
# camera and label placement. CPU only: core + GLM, no GL, no files.
add_library(rotviz_figure STATIC
  figure/camera.cpp figure/palette.cpp figure/eigen_glm.cpp figure/geometry.cpp figure/body.cpp
  figure/figure.cpp figure/labels.cpp figure/panel.cpp figure/caption.cpp figure/layout.cpp figure/color_science.cpp
  figure/visibility.cpp figure/hidden_lines.cpp figure/alt_text.cpp figure/label_text.cpp figure/label_font.cpp
  figure/font_metrics.cpp figure/panel_layout.cpp figure/label_layout.cpp figure/lighting.cpp
  figure/line_contrast.cpp)
target_include_directories(rotviz_figure PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Fontconfig REQUIRED)  # libfontconfig-dev: the label font by name (figure/label_font.cpp)
target_link_libraries(rotviz_figure
  PUBLIC rotviz_core glm::glm  # glm is in the figure's headers (primitives, camera, label anchors)
  PRIVATE rotviz_warnings Fontconfig::Fontconfig PkgConfig::FREETYPE)  # FreeType: glyph advances (figure/font_metrics.cpp)

# image/: images, PNG, comparison, atomic files. Depends on nothing else of rotviz.
add_library(rotviz_image STATIC image/png.cpp image/atomic_file.cpp image/downsample.cpp image/compare.cpp
  image/image_rms.cpp image/outline.cpp image/from_framebuffer.cpp)
target_include_directories(rotviz_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_image PRIVATE rotviz_warnings PkgConfig::LIBDEFLATE ZLIB::ZLIB PNG::PNG)

# gl/: the raster backend — the OSMesa context, tessellation, the passes, resolve, the ImGui overlay.
add_library(rotviz_gl STATIC
  gl/gl.cpp gl/context.cpp $<$<BOOL:${EGL_FOUND}>:gl/context_egl.cpp> $<$<BOOL:${OSMESA_FOUND}>:gl/context_osmesa.cpp>
  gl/gl_objects.cpp ${ROTVIZ_SHADERS_CPP} gl/meshes.cpp gl/tessellate.cpp gl/renderer.cpp
  gl/covered_region.cpp gl/msaa_resolve.cpp gl/translucent_order.cpp gl/outline_visibility.cpp
  gl/font.cpp gl/imgui_backend.cpp gl/overlay.cpp gl/overlay_fonts.cpp gl/label_contrast.cpp gl/drawn_line_contrast.cpp)  # the baked-in ImGui overlay
target_include_directories(rotviz_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_gl
  PUBLIC rotviz_figure rotviz_image
  PRIVATE rotviz_warnings PkgConfig::IMGUI PkgConfig::STB PkgConfig::FREETYPE ${CMAKE_DL_LIBS})
target_include_directories(rotviz_gl PRIVATE ${EGL_INCLUDE_DIRS} ${OSMESA_INCLUDE_DIRS})
# LeakSanitizer (clang 14) crashes at exit scanning the dynamic TLS of a library opened after start
# (libGLdispatch's, libglapi's: its tracer reads a garbage DTV entry). The sanitizer builds link the
# context libraries as well, so their TLS is static; the code still opens them as in release.
option(ROTVIZ_LINK_GL "Also link libEGL/libOSMesa, loaded at start (the sanitizer presets)" OFF)
if(ROTVIZ_LINK_GL)
  target_link_libraries(rotviz_gl PRIVATE $<$<BOOL:${EGL_FOUND}>:PkgConfig::EGL>
                                          $<$<BOOL:${OSMESA_FOUND}>:PkgConfig::OSMESA>)
endif()
target_compile_definitions(rotviz_gl PRIVATE
  $<$<BOOL:${EGL_FOUND}>:ROTVIZ_HAVE_EGL ROTVIZ_EGL_LIBRARY="${ROTVIZ_EGL_SONAME}">
  $<$<BOOL:${OSMESA_FOUND}>:ROTVIZ_HAVE_OSMESA ROTVIZ_OSMESA_LIBRARY="${ROTVIZ_OSMESA_SONAME}">)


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

# rotviz_vector — the vector backend (rotviz/render/vector/): hidden-surface removal and the
# PDF/EPS (cairo) and SVG/LaTeX writers. Reads the Figure; never includes gl/.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ps cairo-ft freetype2)  # libcairo2-dev
add_library(rotviz_vector STATIC
  vector/hidden_surface.cpp vector/from_figure.cpp vector/cairo_writer.cpp vector/svg_writer.cpp vector/latex.cpp vector/tikz_writer.cpp vector/fill_outline.cpp vector/curve_fit.cpp vector/panel.cpp vector/pdf_info.cpp vector/rim.cpp)
target_include_directories(rotviz_vector PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_vector PUBLIC rotviz_figure rotviz_image glm::glm PRIVATE rotviz_warnings PkgConfig::CAIRO)
set_property(SOURCE vector/cairo_writer.cpp APPEND PROPERTY COMPILE_DEFINITIONS ROTVIZ_FONT_SANS="${ROTVIZ_FONT_SANS}"
             ROTVIZ_FONT_MONO="${ROTVIZ_FONT_MONO}")

# rotviz_render: the name the app, tests and benchmarks link — the three rooms and the vector
# backend — and the library's public figure call (draw.hpp: labels and panel included).
add_library(rotviz_render STATIC draw.cpp)
target_include_directories(rotviz_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_render PUBLIC rotviz_gl rotviz_vector rotviz_figure rotviz_image PRIVATE rotviz_warnings)
