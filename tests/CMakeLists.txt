# SPDX-License-Identifier: MIT
include(GoogleTest)
add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(app)   # the fuzz harnesses replayed over their seed corpora (fuzz/)
add_subdirectory(explorer)  # `rotviz explore` over HTTP and in headless Chromium
