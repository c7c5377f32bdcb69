# activemap explore / bench: the strategies (determinism, the coverage sweep, random within
# the candidates) and the command end to end on a small scene, with its bad input.
activemap_add_test(app_explore_tests
  SOURCES test_strategies.cpp test_explore_cli.cpp
  LIBS activemap_slam nlohmann_json::nlohmann_json)
target_include_directories(app_explore_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_explore_tests activemap)
