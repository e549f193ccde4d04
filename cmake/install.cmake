# SPDX-License-Identifier: MIT
# `cmake --install`: rotviz in bin/ (and rotviz-draw, the program of the drawing commands, in
# lib/rotviz/), the libraries and their headers under include/rotviz/..., the CMake package
# (find_package(rotviz CONFIG): rotviz::core, rotviz::render) with its version file, the
# pkg-config files rotviz-core.pc and rotviz-render.pc, the man pages, the bash, zsh and fish completions, the
# scenes of assets/ and the documents. A ROTVIZ_CORE_ONLY build installs the core alone.
# Three install components, the three packages of cmake/package_deb.cmake: `rotviz` (the
# programs, man page, completion, scenes, documents), `dev` (headers, static libraries, the CMake
# package, the .pc files) and `python` (python/CMakeLists.txt).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(ROTVIZ_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rotviz)

set(rotviz_libraries rotviz_core)
set_target_properties(rotviz_core PROPERTIES EXPORT_NAME core)
add_library(rotviz::core ALIAS rotviz_core)
if(NOT ROTVIZ_CORE_ONLY)
  # rotviz::render is the umbrella of render's three rooms (rotviz/render/CMakeLists.txt), each
  # installed as its own target: rotviz::figure, rotviz::image, rotviz::gl; rotviz::vector is the
  # vector backend (PDF, SVG, EPS through cairo), whose headers are installed with the others.
  foreach(room IN ITEMS figure image gl vector render)
    list(APPEND rotviz_libraries rotviz_${room})
    set_target_properties(rotviz_${room} PROPERTIES EXPORT_NAME ${room})
    add_library(rotviz::${room} ALIAS rotviz_${room})
  endforeach()
endif()
# The libraries include the source tree (rooted includes); installed, they include
# include/, where the same paths are. The warnings target is for the project's own code only.
foreach(lib IN LISTS rotviz_libraries)
  set_property(TARGET ${lib} PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  get_target_property(links ${lib} INTERFACE_LINK_LIBRARIES)
  list(REMOVE_ITEM links "$<LINK_ONLY:rotviz_warnings>")
  set_property(TARGET ${lib} PROPERTY INTERFACE_LINK_LIBRARIES "${links}")
endforeach()

install(TARGETS ${rotviz_libraries} EXPORT rotvizTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/rotviz/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotviz COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/rotviz/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotviz COMPONENT dev)
install(EXPORT rotvizTargets NAMESPACE rotviz:: DESTINATION ${ROTVIZ_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(cmake/rotvizConfig.cmake.in ${PROJECT_BINARY_DIR}/rotvizConfig.cmake
                              INSTALL_DESTINATION ${ROTVIZ_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotvizConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotvizConfig.cmake ${PROJECT_BINARY_DIR}/rotvizConfigVersion.cmake
        DESTINATION ${ROTVIZ_CMAKE_DIR} COMPONENT dev)
if(NOT ROTVIZ_CORE_ONLY)  # rotviz_add_golden_test(), included by rotvizConfig.cmake
  install(FILES cmake/RotvizGolden.cmake DESTINATION ${ROTVIZ_CMAKE_DIR} COMPONENT dev)
  # The golden tests alone, for projects without a compiler (cmake/rotvizGoldenConfig.cmake.in),
  # in the rotviz package: golden-image CI needs the program, not the libraries.
  set(ROTVIZ_GOLDEN_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/rotviz/cmake)
  configure_package_config_file(cmake/rotvizGoldenConfig.cmake.in ${PROJECT_BINARY_DIR}/golden/rotvizConfig.cmake
                                INSTALL_DESTINATION ${ROTVIZ_GOLDEN_CMAKE_DIR})
  install(FILES ${PROJECT_BINARY_DIR}/golden/rotvizConfig.cmake ${PROJECT_BINARY_DIR}/rotvizConfigVersion.cmake
                cmake/RotvizGolden.cmake DESTINATION ${ROTVIZ_GOLDEN_CMAKE_DIR} COMPONENT rotviz)
endif()

# pkg-config files find the prefix from their own folder, so an installed tree can move.
file(RELATIVE_PATH ROTVIZ_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
set(rotviz_pc rotviz-core)
if(NOT ROTVIZ_CORE_ONLY)
  list(APPEND rotviz_pc rotviz-render)
endif()
foreach(pc IN LISTS rotviz_pc)
  configure_file(cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
endforeach()

install(FILES README.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT rotviz)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT rotviz)
if(ROTVIZ_CORE_ONLY)
  return()
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/rotviz/render DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotviz COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp" PATTERN shaders EXCLUDE)
# A program of the user's own against the installed library (tests/package/deb_test.sh builds it).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/consumer DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT dev)
install(TARGETS rotviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT rotviz)
install(TARGETS rotviz_draw RUNTIME DESTINATION ${ROTVIZ_DRAW_DIR} COMPONENT rotviz)

# The man pages and the completions, made from the CLI definition by the built program
# (rotviz/app/cli/reference.hpp), so that they cannot drift from it: rotviz(1) and a page per
# subcommand, rotviz-COMMAND(1); tests/package/cli_reference_test.sh checks that this list is
# the program's list of subcommands.
set(ROTVIZ_COMMANDS analyze diff render animate scene golden explore help completion)
set(ROTVIZ_MAN_DIR ${PROJECT_BINARY_DIR}/share/man/man1)
set(ROTVIZ_MAN ${ROTVIZ_MAN_DIR}/rotviz.1.gz)
set(ROTVIZ_MAN_PAGES ${ROTVIZ_MAN})
add_custom_command(OUTPUT ${ROTVIZ_MAN}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ROTVIZ_MAN_DIR}
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:rotviz_draw> -DARGS=manpage -DOUT=${ROTVIZ_MAN} -DGZIP=ON
          -P ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
  DEPENDS rotviz_draw ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
  COMMENT "Generating the man page rotviz(1)" VERBATIM)
foreach(command IN LISTS ROTVIZ_COMMANDS)
  set(page ${ROTVIZ_MAN_DIR}/rotviz-${command}.1.gz)
  list(APPEND ROTVIZ_MAN_PAGES ${page})
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ROTVIZ_MAN_DIR}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:rotviz_draw> "-DARGS=manpage;${command}" -DOUT=${page} -DGZIP=ON
            -P ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
    DEPENDS rotviz_draw ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
    COMMENT "Generating the man page rotviz-${command}(1)" VERBATIM)
endforeach()
# Each shell's file where its vendor completions are looked up on Debian.
set(ROTVIZ_COMPLETION ${PROJECT_BINARY_DIR}/share/bash-completion/completions/rotviz)
set(ROTVIZ_ZSH_COMPLETION ${PROJECT_BINARY_DIR}/share/zsh/vendor-completions/_rotviz)
set(ROTVIZ_FISH_COMPLETION ${PROJECT_BINARY_DIR}/share/fish/vendor_completions.d/rotviz.fish)
foreach(shell IN ITEMS bash zsh fish)
  if(shell STREQUAL bash)
    set(script ${ROTVIZ_COMPLETION})
  else()
    string(TOUPPER ${shell} SHELL)
    set(script ${ROTVIZ_${SHELL}_COMPLETION})
  endif()
  get_filename_component(folder ${script} DIRECTORY)
  add_custom_command(OUTPUT ${script}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${folder}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:rotviz_draw> "-DARGS=completion;${shell}" -DOUT=${script}
            -P ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
    DEPENDS rotviz_draw ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
    COMMENT "Generating the ${shell} completion of rotviz" VERBATIM)
endforeach()
add_custom_target(rotviz_docs ALL
  DEPENDS ${ROTVIZ_MAN_PAGES} ${ROTVIZ_COMPLETION} ${ROTVIZ_ZSH_COMPLETION} ${ROTVIZ_FISH_COMPLETION})
install(FILES ${ROTVIZ_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT rotviz)
install(FILES ${ROTVIZ_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT rotviz)
install(FILES ${ROTVIZ_ZSH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions COMPONENT rotviz)
install(FILES ${ROTVIZ_FISH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d COMPONENT rotviz)

# The scenes the README's examples use (cp -r PREFIX/share/rotviz/assets .), and the Slurm script.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets DESTINATION ${CMAKE_INSTALL_DATADIR}/rotviz COMPONENT rotviz)
install(FILES examples/slurm_animate.sbatch DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT rotviz)
