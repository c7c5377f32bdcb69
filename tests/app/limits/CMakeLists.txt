# Large and hostile maps at the command line (issue 19): grasp refuses a 1,000-object map
# with the pick session's limit message, ar finishes on it, /dev/zero as a map is refused.
activemap_add_test(app_map_limits_tests
  SOURCES test_large_maps.cpp
  LIBS activemap_slam)
target_include_directories(app_map_limits_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_map_limits_tests activemap)
