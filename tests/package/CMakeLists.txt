# SPDX-License-Identifier: MIT
# The package as a user meets it (label "package"): install and find_package, the .deb, the man
# page and completion, the flag reference of docs/, a rotviz without GL, the README's examples. Shell scripts, each with its
# own temporary folder; they need the release build's programs and docs.
set(pkg ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME package.install_full COMMAND bash ${pkg}/install_test.sh full ${PROJECT_BINARY_DIR})
add_test(NAME package.install_core_only COMMAND bash ${pkg}/install_test.sh core-only ${PROJECT_SOURCE_DIR})
add_test(NAME package.deb COMMAND bash ${pkg}/deb_test.sh ${PROJECT_BINARY_DIR})
add_test(NAME package.cli_reference COMMAND bash ${pkg}/cli_reference_test.sh $<TARGET_FILE:rotviz> ${ROTVIZ_MAN_DIR}
         ${ROTVIZ_COMPLETION} ${ROTVIZ_ZSH_COMPLETION} ${ROTVIZ_FISH_COMPLETION})
add_test(NAME package.no_gl COMMAND bash ${pkg}/no_gl_test.sh $<TARGET_FILE:rotviz> $<TARGET_FILE:rotviz_draw>)
add_test(NAME package.flag_reference COMMAND bash ${pkg}/flag_reference_test.sh $<TARGET_FILE:rotviz>
         ${PROJECT_SOURCE_DIR}/docs/reference/flags.md)
if(TARGET rotviz_python_ext)  # the wheel packages this build's extension
  add_test(NAME package.python_wheel COMMAND bash ${pkg}/wheel_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${ROTVIZ_PYTHON_EXECUTABLE})
  set_tests_properties(package.python_wheel PROPERTIES LABELS package TIMEOUT 900)
endif()
add_test(NAME package.readme_examples COMMAND bash ${pkg}/readme_examples_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package.install_full package.install_core_only package.deb package.cli_reference
                     package.no_gl package.flag_reference package.readme_examples PROPERTIES LABELS package TIMEOUT 900)
# Installs share a build folder's install manifest; cpack runs its own install.
set_tests_properties(package.install_full package.deb package.readme_examples PROPERTIES RESOURCE_LOCK rotviz_install)
