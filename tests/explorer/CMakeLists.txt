# SPDX-License-Identifier: MIT
# `rotviz explore` over HTTP (server_test.py: endpoints, the newest-state-wins queue, malformed
# requests) and in a real browser (browser_test.py: Debian's headless Chromium over the DevTools
# protocol, python3-websocket). Both start their own server on 127.0.0.1 and a free port.
find_program(ROTVIZ_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's, with python3-websocket
add_test(NAME Explorer.server COMMAND ${ROTVIZ_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/server_test.py $<TARGET_FILE:rotviz>)
add_test(NAME Explorer.browser COMMAND ${ROTVIZ_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py $<TARGET_FILE:rotviz>)
set_tests_properties(Explorer.server PROPERTIES LABELS render TIMEOUT 300)
# The browser test drives Chromium: an end-to-end test, run in the release pass only (label e2e).
set_tests_properties(Explorer.browser PROPERTIES LABELS "render;e2e" TIMEOUT 300)
