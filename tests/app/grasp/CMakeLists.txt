# activemap grasp: the command end to end on a hand-made map of paper scene 1, and its bad input.
activemap_add_test(app_grasp_tests
  SOURCES test_grasp_cli.cpp
  LIBS activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_grasp_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_grasp_tests activemap)
