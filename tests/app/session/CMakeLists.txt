# activemap session (issue 16): the whole mission on a two-cup desk end to end (exploration,
# sort-cups with the living map, AR videos with the arm), and its bad input.
activemap_add_test(app_session_tests
  SOURCES test_session_cli.cpp
  LIBS activemap_slam activemap_render nlohmann_json::nlohmann_json)
target_include_directories(app_session_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_dependencies(app_session_tests activemap)
