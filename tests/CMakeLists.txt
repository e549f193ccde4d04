# SPDX-License-Identifier: MIT
include(GoogleTest)
add_subdirectory(core)
if(ROTVIZ_CORE_ONLY)
  return()
endif()
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(app)   # the fuzz harnesses replayed over their seed corpora (fuzz/)
add_subdirectory(python) # the Python module (pytest), when it is built
if(ROTVIZ_PACKAGE_TESTS)
  add_subdirectory(package)  # install, find_package, pkg-config, man page, completion, README examples
endif()
add_subdirectory(golden_workflow)  # issue 16: golden-image workflow for users' CI
add_subdirectory(explorer)  # `rotviz explore` over HTTP and in headless Chromium
