# SPDX-License-Identifier: MIT
# `cpack -G DEB` (in the build folder): three packages, one per install component
# (cmake/install.cmake), for a minimal Debian 12:
#   rotviz          the programs, man page, completion, scenes and documents;
#   librotviz-dev   headers, static libraries, the CMake package and the .pc files, depending on
#                   the -dev packages their consumers compile and link against;
#   python3-rotviz  the Python module (when it is built), depending on python3 and python3-numpy.
# Shared-library Depends come from dpkg-shlibdeps; what is read or opened at run time is added by
# hand: the GL context's libraries (opened when a figure is drawn, rotviz/render/CMakeLists.txt),
# the overlay's DejaVu (paths compiled in) and STIX General, the default label font. Each package
# carries the DEP-5 copyright (cmake/debian/copyright) and a changelog made from the version.
if(ROTVIZ_CORE_ONLY)
  return()  # a library without its program: install it with cmake --install
endif()
set(ROTVIZ_MAINTAINER "rotviz maintainers <maintainers@users.noreply.rotviz.example>" CACHE STRING
    "The Maintainer of the .deb packages (and of their changelog): \"Name <address>\"")

set(CPACK_PACKAGE_NAME rotviz)
set(CPACK_PACKAGE_VENDOR "rotviz")
set(CPACK_PACKAGE_CONTACT "${ROTVIZ_MAINTAINER}")
# Each package's synopsis is the first line of its component's description: CPackDeb prepends
# CPACK_PACKAGE_DESCRIPTION_SUMMARY to it unless that is CPack's default, so it is left at that.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # rotviz_0.1.0_amd64.deb, librotviz-dev_0.1.0_amd64.deb, …
set(CPACK_DEBIAN_PACKAGE_SOURCE rotviz)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)  # no shared library of our own
set(CPACK_COMPONENTS_ALL rotviz dev)
if(TARGET rotviz_python_ext)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()

# Lines of at most 80 characters; a lone "." is an empty line of the description.
set(rotviz_about "rotviz analyses 3D rotations after the ME 115(a) notes (Cayley's formula,
Euler's axis and angle, the Gibbs vector, Rodrigues' formula) and draws
lecture figures and animations off-screen, with no GPU and no display
(EGL or OSMesa, llvmpipe), as PNG, PDF, SVG or EPS.")

set(CPACK_DEBIAN_ROTVIZ_PACKAGE_NAME rotviz)
set(CPACK_DEBIAN_ROTVIZ_PACKAGE_SECTION science)
set(CPACK_DEBIAN_ROTVIZ_PACKAGE_DEPENDS "${ROTVIZ_GL_DEB_DEPENDS}, fonts-dejavu-core, fonts-stix")
set(CPACK_DEBIAN_ROTVIZ_PACKAGE_RECOMMENDS "ffmpeg")
set(CPACK_DEBIAN_ROTVIZ_PACKAGE_SUGGESTS "bash-completion, fonts-lmodern")
set(CPACK_COMPONENT_ROTVIZ_DESCRIPTION "${PROJECT_DESCRIPTION}\n${rotviz_about}\n.\nThis package holds the \
rotviz program, its man page, bash completion and\nexample scenes.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME librotviz-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# What the static libraries and their headers need (rotviz/render/CMakeLists.txt, rotvizConfig.cmake):
# rotviz (= version) for rotviz::rotviz and rotviz_add_golden_test().
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "rotviz (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), libglm-dev, \
libosmesa6-dev, libegl-dev, libfreetype-dev, libimgui-dev, libstb-dev, libdeflate-dev, libpng-dev, zlib1g-dev, libfontconfig-dev, \
libcairo2-dev, libtomlplusplus-dev, libtinyobjloader-dev, pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS "cmake (>= 3.25), g++")
set(CPACK_COMPONENT_DEV_DESCRIPTION "3D rotation figures (rotviz) - C++ development files\n${rotviz_about}\n.\nThis package \
holds the static libraries rotviz::core, rotviz::render,\nrotviz::vector and rotviz::scene, their headers, the CMake \
package\n(find_package(rotviz)), the pkg-config files and an example consumer.")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-rotviz)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
if(ROTVIZ_PYTHON_VERSION)  # python/CMakeLists.txt: the extension is built for one Python version (its ABI tag)
  string(REPLACE "." ";" rotviz_py ${ROTVIZ_PYTHON_VERSION})
  list(GET rotviz_py 0 rotviz_py_major)
  list(GET rotviz_py 1 rotviz_py_minor)
  math(EXPR rotviz_py_next "${rotviz_py_minor} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3 (>= ${ROTVIZ_PYTHON_VERSION}), python3 (<< ${rotviz_py_major}.${rotviz_py_next}), \
python3-numpy, ${ROTVIZ_GL_DEB_DEPENDS}, fonts-dejavu-core, fonts-stix")
endif()
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "3D rotation figures (rotviz) - Python 3 module\n${rotviz_about}\n.\nThis package \
holds the Python 3 module rotviz: analyze(), render() and\nanimate() for notebooks, with figures as numpy arrays.")

# Per package: /usr/share/doc/<package>/copyright (DEP-5) and changelog.gz (a native package's
# Debian changelog; the project's own history is CHANGELOG.md).
string(TIMESTAMP rotviz_changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)  # honours SOURCE_DATE_EPOCH
foreach(component IN LISTS CPACK_COMPONENTS_ALL)
  string(TOUPPER ${component} upper)
  set(package ${CPACK_DEBIAN_${upper}_PACKAGE_NAME})
  set(ROTVIZ_DEB_PACKAGE ${package})
  set(ROTVIZ_DEB_DATE "${rotviz_changelog_date}")
  set(doc ${PROJECT_BINARY_DIR}/debian/${package})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/changelog.in ${doc}/changelog @ONLY)
  add_custom_command(OUTPUT ${doc}/changelog.gz
    COMMAND gzip -9nkf ${doc}/changelog
    DEPENDS ${doc}/changelog COMMENT "Compressing the changelog of ${package}" VERBATIM)
  add_custom_target(rotviz_deb_changelog_${component} ALL DEPENDS ${doc}/changelog.gz)
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/copyright ${doc}/changelog.gz
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package} COMPONENT ${component} EXCLUDE_FROM_ALL)
endforeach()
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/cmake/debian/python_dir.cmake)
include(CPack)
