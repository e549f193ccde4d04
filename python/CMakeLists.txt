# SPDX-License-Identifier: MIT
# The Python module for notebooks (import rotviz): pybind11 over app's figures/ (animate), output/ and analyze/ libraries, so that analyze(),
# render() and animate() share the CLI's code, checks and messages. Built when pybind11 is found.
# In the build tree the package is build/<preset>/python/rotviz (PYTHONPATH=build/<preset>/python).
# A sanitizer build's objects need the sanitizer runtime loaded first, which python3 is not.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "rotviz: the Python module is not built with sanitizers (python3 does not load their runtime)")
  return()
endif()

# Debian's python3 first: pybind11-dev and python3-numpy are installed for it (another python3 on
# PATH, such as a pyenv shim, has neither); -DPython3_EXECUTABLE=… chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "rotviz: pybind11 or Python 3 not found, the Python module is not built (Debian: pybind11-dev python3-dev)")
  return()
endif()

find_package(nlohmann_json 3.11 REQUIRED)

set(ROTVIZ_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the python3 the module is built for (tests/python)")
set(ROTVIZ_PYTHON_VERSION "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}" CACHE INTERNAL "its version (python3-rotviz's Depends)")

# Static libraries linked into a shared extension must be position-independent.
set_target_properties(rotviz_core rotviz_figure rotviz_image rotviz_gl rotviz_vector rotviz_render
  rotviz_app_base rotviz_app_cli rotviz_app_scene rotviz_app_flags rotviz_app_output rotviz_app_analyze rotviz_app_golden
  rotviz_app_figures
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(ROTVIZ_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rotviz)
pybind11_add_module(rotviz_python_ext module.cpp)
set_target_properties(rotviz_python_ext PROPERTIES OUTPUT_NAME _rotviz LIBRARY_OUTPUT_DIRECTORY ${ROTVIZ_PYTHON_PACKAGE_DIR})
target_link_libraries(rotviz_python_ext PRIVATE rotviz_app_figures rotviz_app_output rotviz_app_analyze rotviz_app_golden
  rotviz_version rotviz_warnings nlohmann_json::nlohmann_json)

# The pure-Python part of the package, copied beside the extension (configure_file: rewritten only when it changes).
foreach(file IN ITEMS __init__.py __init__.pyi py.typed)
  configure_file(rotviz/${file} ${ROTVIZ_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# Debian's python3 reads lib/python3.X/dist-packages under both /usr and /usr/local (and
# /usr/lib/python3/dist-packages); the extension is built for this X, so the versioned folder.
set(ROTVIZ_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
    "where `cmake --install` puts the rotviz Python package, relative to the prefix")
install(TARGETS rotviz_python_ext LIBRARY DESTINATION ${ROTVIZ_PYTHON_INSTALL_DIR}/rotviz COMPONENT python)
install(FILES rotviz/__init__.py rotviz/__init__.pyi rotviz/py.typed DESTINATION ${ROTVIZ_PYTHON_INSTALL_DIR}/rotviz COMPONENT python)

# The wheel (python/pyproject.toml, setup.py) packages this build's extension:
#   ROTVIZ_CMAKE_BUILD_DIR=build/release python3 -m build --wheel --no-isolation python
