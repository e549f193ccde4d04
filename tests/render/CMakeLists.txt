# Render tests: need OSMesa (llvmpipe), labelled "render" (ctest -L render).

add_executable(gl_context_test gl_context_test.cpp)
target_link_libraries(gl_context_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(gl_context_test PROPERTIES LABELS render)
