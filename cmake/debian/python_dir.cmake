# SPDX-License-Identifier: MIT
# CPACK_PRE_BUILD_SCRIPTS (cmake/package_deb.cmake): in the staged python3-rotviz package, the
# module moves from lib/python3.X/dist-packages (where `cmake --install` puts it: Debian's python3
# reads that folder under /usr/local) to lib/python3/dist-packages, the folder of Debian's Python
# policy for packages under /usr.
file(GLOB versioned "${CPACK_TEMPORARY_DIRECTORY}/python/usr/lib/python3.*/dist-packages/rotviz")
foreach(dir IN LISTS versioned)
  set(policy "${CPACK_TEMPORARY_DIRECTORY}/python/usr/lib/python3/dist-packages")
  file(MAKE_DIRECTORY "${policy}")
  file(RENAME "${dir}" "${policy}/rotviz")
  get_filename_component(pyver_dir "${dir}" DIRECTORY)  # …/python3.X/dist-packages
  get_filename_component(pyver_dir "${pyver_dir}" DIRECTORY)
  file(REMOVE_RECURSE "${pyver_dir}")
endforeach()
