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
