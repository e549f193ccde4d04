# SPDX-License-Identifier: MIT
# The Python module (python/), tested with pytest under the python3 it was built for, against the
# built rotviz binary: the same JSON, the same pixels, the same messages.
if(NOT TARGET rotviz_python_ext)
  return()
endif()
execute_process(COMMAND ${ROTVIZ_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE ROTVIZ_NO_PYTEST OUTPUT_QUIET ERROR_QUIET)
if(ROTVIZ_NO_PYTEST)
  message(STATUS "rotviz: pytest not found for ${ROTVIZ_PYTHON_EXECUTABLE}; tests/python not run (Debian: python3-pytest)")
  return()
endif()
add_test(NAME Python.rotviz
         COMMAND ${ROTVIZ_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(Python.rotviz PROPERTIES LABELS render TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROTVIZ_BINARY=$<TARGET_FILE:rotviz>;ROTVIZ_SCENES_DIR=${PROJECT_SOURCE_DIR}/assets/scenes;PYTHONDONTWRITEBYTECODE=1")

# Importable from an install, too: the python component into a fresh prefix, imported from there
# (not from the build tree) with nothing but PYTHONPATH pointing at the installed folder.
set(ROTVIZ_PY_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/install-prefix)
add_test(NAME Python.installed
         COMMAND sh -c "rm -rf '${ROTVIZ_PY_PREFIX}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${ROTVIZ_PY_PREFIX}' --component python >/dev/null && cd / && PYTHONPATH='${ROTVIZ_PY_PREFIX}/${ROTVIZ_PYTHON_INSTALL_DIR}' '${ROTVIZ_PYTHON_EXECUTABLE}' -c \"import rotviz; assert rotviz.__file__.startswith('${ROTVIZ_PY_PREFIX}/'), rotviz.__file__; a = rotviz.analyze(axis=[0, 0, 1], angle_deg=90); assert abs(a['angle_deg'] - 90) < 1e-9; f = rotviz.render(width=64, height=48); assert f.shape == (48, 64, 3) and f.any(); print(a['angle_deg'], f.shape)\"")
set_tests_properties(Python.installed PROPERTIES LABELS "render;e2e" TIMEOUT 120)  # an install: release pass only
