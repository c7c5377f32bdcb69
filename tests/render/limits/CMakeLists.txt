# Bounded glTF input (issue 19): counts checked against the buffers before allocating,
# buffers and images only from regular files, node instances and depth limited.
activemap_add_test(render_gltf_limits_tests
  SOURCES test_gltf_limits.cpp
  LIBS activemap_render)
target_include_directories(render_gltf_limits_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
