# SPDX-License-Identifier: MIT
# `cpack -G DEB` (in the build folder): rotviz_VERSION_amd64.deb of everything `cmake --install`
# puts under /usr. Its Depends are computed by dpkg-shlibdeps from the two programs (libosmesa6,
# libpng16-16, libtomlplusplus3, …) plus what rotviz reads at run time: the DejaVu fonts of the
# overlay, whose paths are compiled in. ffmpeg (animate --video) is recommended, Eigen's headers
# (to build against rotviz::core) suggested.
if(ROTVIZ_CORE_ONLY)
  return()  # a library without its program: install it with cmake --install
endif()
set(CPACK_PACKAGE_NAME rotviz)
set(CPACK_PACKAGE_VENDOR "rotviz")
set(CPACK_PACKAGE_CONTACT "rotviz maintainers <rotviz@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "rotviz analyses 3D rotations after the ME 115(a) notes (Cayley's formula, \
Euler's axis and angle, the Gibbs vector, Rodrigues' formula) and draws lecture figures and \
animations off-screen, with no GPU and no display (OSMesa/llvmpipe). It also installs its C++ \
libraries, headers, CMake package and pkg-config files.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # rotviz_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, bash-completion")
set(CPACK_GENERATOR DEB)
include(CPack)
