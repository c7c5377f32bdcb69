# activemap track and map on ROS 1 bags: simulator frames and the TUM excerpts written as
# bags, end to end; bad bags exit 2 naming the problem.
activemap_add_test(app_bag_tests
  SOURCES test_bag_cli.cpp
  LIBS activemap_hw nlohmann_json::nlohmann_json)
target_include_directories(app_bag_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_bag_tests activemap)
