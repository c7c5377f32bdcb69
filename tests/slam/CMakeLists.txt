activemap_add_test(test_slam_geometry
  SOURCES test_pose.cpp test_footprint.cpp test_init_views.cpp
  LIBS activemap_slam)
activemap_add_test(test_slam_io
  SOURCES test_atomic_file.cpp test_regular_file.cpp test_image_header.cpp test_map_json_limits.cpp
  LIBS activemap_slam)
target_include_directories(test_slam_io PRIVATE ${CMAKE_SOURCE_DIR}/tests)
